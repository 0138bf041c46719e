// Starting other programs (ffmpeg for videos, walk-render from the class view, a browser
// for the handout's PDF): one runner, so every caller gets the same argument passing (no
// shell), the same log redirection and the same exit-status reading.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace walk {

// What a child's stdout and stderr go to: inherited from us (""), or the file `log`
// (created or truncated; "/dev/null" throws them away).
struct ProcessOutput {
  std::string log;
};

// What a child's stdin is: /dev/null (ffmpeg would otherwise read keys from the terminal),
// or a pipe the caller writes into (walk-preview's frames to ffmpeg) through input().
enum class ProcessInput { Null, Pipe };

// A started program. argv[0] is looked up on PATH when it has no '/'; the arguments are
// passed as they are (no shell: spaces and quotes need no escaping).
class ChildProcess {
 public:
  // Throws InputError naming the program when it cannot be started (not found, not
  // executable, the log cannot be opened).
  static ChildProcess start(const std::vector<std::string>& argv, const ProcessOutput& output = {},
                            ProcessInput input = ProcessInput::Null);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  // Neither kills nor waits: a render the class view started may outlive the window.
  // Closes the input pipe, if any, so a child reading it sees its end.
  ~ChildProcess();

  // The write end of the child's stdin with ProcessInput::Pipe (close-on-exec), else -1.
  int input() const { return input_; }
  // Closes it: the child reads end-of-file. wait() does it first, so it cannot hang.
  void close_input();

  // Its exit status once it has finished (without blocking), else nothing. A program
  // killed by signal N reports 128 + N, as the shell does.
  std::optional<int> poll();
  // Blocks until it has finished; its exit status as poll() gives it.
  int wait();
  bool running() const { return pid_ > 0; }

 private:
  ChildProcess(int pid, int input) : pid_(pid), input_(input) {}
  int pid_ = 0;  // 0 once it has been waited for
  int input_ = -1;
  int status_ = 0;
};

// Runs a program to its end: start(argv, output).wait().
int run_process(const std::vector<std::string>& argv, const ProcessOutput& output = {});

// Whether `program` would be found: an executable file at that path (with a '/'), or in
// one of PATH's folders.
bool program_exists(const std::string& program);

// A temporary file in TMPDIR for a child's stderr (never on the disk its output fills),
// removed with this object: what the child said becomes one line of ours.
class ProcessLog {
 public:
  explicit ProcessLog(const std::string& name);  // the file is TMPDIR/NAME-XXXXXX
  ~ProcessLog();
  ProcessLog(const ProcessLog&) = delete;
  ProcessLog& operator=(const ProcessLog&) = delete;

  const std::string& path() const { return path_; }  // empty if none could be made
  std::string text() const;
  // Its last non-empty line, cut at 200 bytes: the reason in a one-line message.
  std::string last_line() const;

 private:
  std::string path_;
};

}  // namespace walk
