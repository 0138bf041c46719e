#include "solver/io/progress.h"

#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <utility>

namespace walk {

namespace {
// Lines: at most this long without one, so a slow frame still shows it is alive.
constexpr auto kLineInterval = std::chrono::seconds(5);
}  // namespace

std::string minutes_seconds(double seconds) {
  const int whole = static_cast<int>(std::max(seconds, 0.0) + 0.5);
  return fmt::format("{}:{:02}", whole / 60, whole % 60);
}

ProgressBar::ProgressBar(std::string program, int images, bool quiet)
    : ProgressBar(std::move(program), images,
                  quiet                   ? ProgressStyle::Silent
                  : isatty(STDERR_FILENO) ? ProgressStyle::Bar
                                          : ProgressStyle::Lines,
                  stderr) {}

ProgressBar::ProgressBar(std::string program, int images, ProgressStyle style, std::FILE* out)
    : program_(std::move(program)),
      images_(std::max(images, 1)),
      style_(style),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(int image, double fraction, const std::string& label) {
  if (style_ == ProgressStyle::Silent) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const double overall = std::clamp((image + fraction) / images_, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string eta =
      overall > 0.01 ? minutes_seconds(elapsed / overall - elapsed) : std::string("--:--");
  const int percent = static_cast<int>(overall * 100.0 + 1e-9);
  if (style_ == ProgressStyle::Lines) {
    // A line at each 10 % mark passed, or when the last is 5 s old; one for 100 %.
    const int tenth = static_cast<int>(overall * 10.0 + 1e-9);
    if (tenth < next_tenth_ && now - last_draw_ < kLineInterval) return;
    next_tenth_ = std::max(next_tenth_, tenth + 1);
    last_draw_ = now;
    fmt::print(out_, "{}: {} ({}/{}), {} %, {} elapsed, ETA {}\n", program_, label, image + 1,
               images_, percent, minutes_seconds(elapsed), eta);
    std::fflush(out_);
    return;
  }
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
  last_draw_ = now;
  drawn_ = true;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(overall * kWidth);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(kWidth, '.');
  fmt::print(out_, "\r[{}] {:3}%  {}  {}/{}  ETA {}   ", bar, percent, label, image + 1, images_,
             eta);
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (style_ != ProgressStyle::Bar || !drawn_) return;
  std::fprintf(out_, "\n");
  drawn_ = false;
}

}  // namespace walk
