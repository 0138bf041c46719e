// Waiting for a child process to be ready for a signal, for tests that interrupt a render.
// Sending SIGINT after a fixed sleep is flaky on a loaded machine: the child may still be
// starting, and a SIGINT before its handler exists kills it instead of interrupting it.
#pragma once

#include <sys/types.h>

#include <chrono>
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

}  // namespace walk::test
