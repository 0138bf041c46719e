// A progress bar with an ETA on a terminal, and silence when stderr is piped or --quiet
// (so logs and CI output stay clean).
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace walk {

class ProgressBar {
 public:
  ProgressBar(int images, bool quiet);
  ~ProgressBar();
  // `image` of `images` (from 0) is `fraction` done; safe from any thread.
  void update(int image, double fraction, const std::string& label);
  void finish();

 private:
  int images_;
  bool enabled_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

}  // namespace walk
