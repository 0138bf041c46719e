// Starting other programs (ffmpeg for videos, walk-render from the class view, a browser
// for the handout's PDF): one runner, so every caller gets the same argument passing (no
// shell), the same log redirection and the same exit-status reading.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace walk {

// What a child's stdout and stderr go to: inherited from us (""), or the file `log`
// (created or truncated; "/dev/null" throws them away). Its stdin is always /dev/null:
// none of the programs run here reads input, and ffmpeg would otherwise read keys from
// the terminal.
struct ProcessOutput {
  std::string log;
};

// A started program. argv[0] is looked up on PATH when it has no '/'; the arguments are
// passed as they are (no shell: spaces and quotes need no escaping).
class ChildProcess {
 public:
  // Throws InputError naming the program when it cannot be started (not found, not
  // executable, the log cannot be opened).
  static ChildProcess start(const std::vector<std::string>& argv, const ProcessOutput& output = {});

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  // Neither kills nor waits: a render the class view started may outlive the window.
  ~ChildProcess() = default;

  // Its exit status once it has finished (without blocking), else nothing. A program
  // killed by signal N reports 128 + N, as the shell does.
  std::optional<int> poll();
  // Blocks until it has finished; its exit status as poll() gives it.
  int wait();
  bool running() const { return pid_ > 0; }

 private:
  explicit ChildProcess(int pid) : pid_(pid) {}
  int pid_ = 0;  // 0 once it has been waited for
  int status_ = 0;
};

// Runs a program to its end: start(argv, output).wait().
int run_process(const std::vector<std::string>& argv, const ProcessOutput& output = {});

// Whether `program` would be found: an executable file at that path (with a '/'), or in
// one of PATH's folders.
bool program_exists(const std::string& program);

}  // namespace walk
