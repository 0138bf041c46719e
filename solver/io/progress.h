// Progress: on a terminal, a bar with an ETA redrawn in place; into a pipe or a file (a
// log such as the class view's `r` writes), a plain line every 10 % or 5 s ("frame 38
// (3/40), 42 %, 0:12 elapsed, ETA 0:17"), which a log keeps and `tail -f` shows; nothing
// with --quiet.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace walk {

enum class ProgressStyle { Bar, Lines, Silent };

class ProgressBar {
 public:
  // Bar when stderr is a terminal, Lines when it is not, Silent when `quiet`. `program`
  // starts each line ("walk-render: frame 38 (3/40), …").
  ProgressBar(std::string program, int images, bool quiet);
  ProgressBar(std::string program, int images, ProgressStyle style, std::FILE* out);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  // `image` of `images` (from 0) is `fraction` done; safe from any thread.
  void update(int image, double fraction, const std::string& label);
  void finish();

 private:
  std::string program_;
  int images_;
  ProgressStyle style_;
  std::FILE* out_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
  int next_tenth_ = 1;  // Lines: the next 10 % mark that prints a line
};

// "m:ss" (whole seconds, rounded).
std::string minutes_seconds(double seconds);

}  // namespace walk
