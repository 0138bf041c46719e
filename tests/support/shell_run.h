// Running a program under test through the shell, in a scratch folder of its own, for the
// tests that drive the programs as a user would (walk-preview's snapshots and videos).
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/text_file.h"

namespace walk::testing {

struct ShellRun {
  int status = -1;  // the exit status, or -1 when killed by a signal
  std::string out, err;
};

// A fresh, empty folder `name` under the test binary's own folder `prefix-PID` in /tmp, so
// outputs of two tests (or two runs) never mix.
inline std::filesystem::path scratch_folder(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Whether `program` is on PATH (a test of a tool it needs warns and skips without it).
inline bool have_command(const std::string& program) {
  return std::system(("command -v '" + program + "' >/dev/null").c_str()) == 0;
}

// `command` run by sh in `dir`, its stdout and stderr kept in dir/stdout.txt, dir/stderr.txt.
inline ShellRun run_in(const std::filesystem::path& dir, const std::string& command) {
  const std::string full = "cd '" + dir.string() + "' && " + command + " >stdout.txt 2>stderr.txt";
  const int raw = std::system(full.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(dir / "stdout.txt"),
          read_text(dir / "stderr.txt")};
}

// The largest resident set (KB) of any process of `command` run in `dir` (wait4's rusage
// covers the child and every descendant it waited for), or -1 if it failed.
inline long max_rss_kb(const std::filesystem::path& dir, const std::string& command) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    const std::string full = command + " >stdout.txt 2>stderr.txt";
    execl("/bin/sh", "sh", "-c", full.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    return -1;
  }
  return usage.ru_maxrss;
}

}  // namespace walk::testing
