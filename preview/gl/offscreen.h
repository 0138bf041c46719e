// A multisampled framebuffer object: the picture is drawn here (smooth edges without a
// multisampled window, which Xvfb may not offer), then shown in the window or read back.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace preview {

class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height, int samples);  // throws std::runtime_error
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  void bind() const;                           // draw into it
  void show_in_window() const;                 // copy to the window's back buffer
  std::vector<std::uint8_t> read_rgb() const;  // top row first
  // The same into `rgb`, resized to fit: a film reads every frame into one buffer (a
  // fresh 2.7 MB a frame at 1280x720 cost its page faults each time).
  void read_rgb(std::vector<std::uint8_t>& rgb) const;

 private:
  int width_, height_, samples_;
  unsigned draw_fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0;
  unsigned resolve_fbo_ = 0, resolve_rb_ = 0;
};

// The window's picture: drawn through a multisampled target when samples > 1, straight
// into the back buffer otherwise (one full-window copy less, which llvmpipe feels).
class WindowFrame {
 public:
  void begin(int width, int height, int samples);  // then draw
  void end() const;                                // then swap
  int samples() const { return target_ ? target_->samples() : 1; }

 private:
  std::unique_ptr<OffscreenTarget> target_;
};

}  // namespace preview
