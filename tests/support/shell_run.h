// Running a program under test through the shell and capturing what it says, for the tests
// that drive the programs as a user would: its exit status, standard output and error, and
// whether a refusal is the one line the programs promise.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

// Whether `program` is on PATH (a test of a tool it needs goes through tool_check.h).
inline bool have_command(const std::string& program) {
  return std::system(("command -v '" + program + "' >/dev/null").c_str()) == 0;
}

// The exit status std::system's `raw` result stands for, or -1 when killed by a signal.
inline int exit_status_of(int raw) {
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// `command` run by sh in `dir`, its stdout and stderr kept in dir/stdout.txt, dir/stderr.txt.
inline ShellRun run_in(const std::filesystem::path& dir, const std::string& command) {
  const std::string full = "cd '" + dir.string() + "' && " + command + " >stdout.txt 2>stderr.txt";
  const int raw = std::system(full.c_str());
  return {exit_status_of(raw), read_text(dir / "stdout.txt"), read_text(dir / "stderr.txt")};
}

// `command` run by sh where the test runs (relative paths mean what they mean to the test),
// its stdout and stderr captured through two files of a folder of its own, removed after.
inline ShellRun run_command(const std::string& command) {
  std::string folder = (std::filesystem::temp_directory_path() / "walk-test-run-XXXXXX").string();
  if (mkdtemp(folder.data()) == nullptr) return {};
  const std::filesystem::path dir = folder;
  const std::string full = "( " + command + "\n) >'" + (dir / "stdout.txt").string() + "' 2>'" +
                           (dir / "stderr.txt").string() + "'";
  const int raw = std::system(full.c_str());
  ShellRun run{exit_status_of(raw), read_text(dir / "stdout.txt"), read_text(dir / "stderr.txt")};
  std::filesystem::remove_all(dir);
  return run;
}

// Whether `text` is one line: a single newline, at its end (a refusal's message, as every
// program promises: a second line, or none, is not one).
inline bool is_one_line(const std::string& text) {
  return !text.empty() && text.back() == '\n' && std::count(text.begin(), text.end(), '\n') == 1;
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
