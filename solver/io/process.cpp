#include "solver/io/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include "solver/base/input_error.h"

namespace walk {

namespace {

int exit_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// posix_spawn's file actions, destroyed however start() leaves.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

}  // namespace

ChildProcess ChildProcess::start(const std::vector<std::string>& argv, const ProcessOutput& output,
                                 ProcessInput input) {
  if (argv.empty() || argv.front().empty())
    throw InputError("cannot start a program without a name");
  const std::string& program = argv.front();
  FileActions actions;
  // Both ends close-on-exec: the child gets the read end as fd 0 (dup2 clears the flag),
  // and no other child we start inherits the write end (which would hide its EOF).
  std::array<int, 2> pipe_ends{-1, -1};
  if (input == ProcessInput::Pipe) {
    if (::pipe2(pipe_ends.data(), O_CLOEXEC) != 0) {
      throw InputError("cannot start " + program +
                       ": cannot make its input pipe: " + std::strerror(errno));
    }
    posix_spawn_file_actions_adddup2(actions.get(), pipe_ends[0], STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  const auto close_pipe = [&] {
    for (int& end : pipe_ends) {
      if (end >= 0) ::close(std::exchange(end, -1));
    }
  };
  // The log is opened here, not in the child, so its failure is told apart from the
  // program's; the child gets it as fds 1 and 2 (dup2 clears close-on-exec).
  int log = -1;
  if (!output.log.empty()) {
    log = ::open(output.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOCTTY, 0644);
    if (log < 0) {
      close_pipe();
      throw InputError("cannot start " + program + ": cannot open its log '" + output.log +
                       "': " + std::strerror(errno));
    }
    posix_spawn_file_actions_adddup2(actions.get(), log, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(actions.get(), log, STDERR_FILENO);
  }
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int error =
      posix_spawnp(&pid, program.c_str(), actions.get(), nullptr, args.data(), environ);
  if (log >= 0) ::close(log);
  if (pipe_ends[0] >= 0) ::close(std::exchange(pipe_ends[0], -1));
  if (error != 0) {
    close_pipe();
    throw InputError("cannot start " + program + ": " + std::strerror(error));
  }
  return ChildProcess(pid, pipe_ends[1]);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, 0)),
      input_(std::exchange(other.input_, -1)),
      status_(other.status_) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  close_input();
  pid_ = std::exchange(other.pid_, 0);
  input_ = std::exchange(other.input_, -1);
  status_ = other.status_;
  return *this;
}

ChildProcess::~ChildProcess() {
  close_input();
}

void ChildProcess::close_input() {
  if (input_ >= 0) ::close(std::exchange(input_, -1));
}

std::optional<int> ChildProcess::poll() {
  if (pid_ <= 0) return status_;
  int status = 0;
  pid_t done;
  do {
    done = ::waitpid(pid_, &status, WNOHANG);
  } while (done < 0 && errno == EINTR);
  if (done == 0) return std::nullopt;
  pid_ = 0;
  status_ = done < 0 ? -1 : exit_status(status);
  return status_;
}

int ChildProcess::wait() {
  close_input();
  if (pid_ <= 0) return status_;
  int status = 0;
  pid_t done;
  do {
    done = ::waitpid(pid_, &status, 0);
  } while (done < 0 && errno == EINTR);
  pid_ = 0;
  status_ = done < 0 ? -1 : exit_status(status);
  return status_;
}

int run_process(const std::vector<std::string>& argv, const ProcessOutput& output) {
  return ChildProcess::start(argv, output).wait();
}

bool program_exists(const std::string& program) {
  if (program.empty()) return false;
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

ProcessLog::ProcessLog(const std::string& name) {
  std::error_code ec;
  std::filesystem::path folder = std::filesystem::temp_directory_path(ec);
  if (ec) folder = "/tmp";
  std::string file = (folder / (name + "-XXXXXX")).string();
  const int fd = ::mkstemp(file.data());
  if (fd >= 0) ::close(fd), path_ = file;
}

ProcessLog::~ProcessLog() {
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove(path_, ec);
}

std::string ProcessLog::text() const {
  std::ifstream in(path_);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string ProcessLog::last_line() const {
  std::istringstream in(text());
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last.size() > 200 ? last.substr(0, 200) + "..." : last;
}

}  // namespace walk
