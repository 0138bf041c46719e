// Waiting for a child process to be ready for a signal, for tests that interrupt a render.
// Sending SIGINT after a fixed sleep is flaky on a loaded machine: the child may still be
// starting, and a SIGINT before its handler exists kills it instead of interrupting it.
#pragma once

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

namespace walk::test {

// Whether the process `pid` has a handler for `signal` (the SigCgt mask of
// /proc/PID/status, one bit a signal, bit 0 for signal 1).
inline bool catches_signal(pid_t pid, int signal) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return ((mask >> (signal - 1)) & 1ULL) != 0;
    }
  }
  return false;
}

// Waits until `pid` catches `signal`, at most `timeout`; false if it never did.
inline bool wait_until_catching(pid_t pid, int signal, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (catches_signal(pid, signal)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// Starts `render` on a still that takes far longer than a test (320x180, 100000 spp, no
// adaptive stop) into `out`, interrupts it with Ctrl-C once its handler is in place and a
// second later (so a pass or more is done whatever the machine's load), and returns its
// exit code, or -1 if it did not exit. Its standard error goes to `err` when one is named.
inline int interrupted_long_still(const std::string& render, const std::string& out,
                                  const std::string& err = "") {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (!err.empty() && std::freopen(err.c_str(), "w", stderr) == nullptr) _exit(98);
    execl(render.c_str(), render.c_str(), "still", "--size", "320x180", "--spp", "100000",
          "--noise", "0", "--steps", "1", "-q", "-o", out.c_str(), static_cast<char*>(nullptr));
    _exit(99);
  }
  const bool ready = wait_until_catching(pid, SIGINT, std::chrono::seconds(120));
  if (ready) sleep(1);
  kill(pid, ready ? SIGINT : SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return ready && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace walk::test
