// Text that must be read whole: words wrapped to a width, and a scrolled window over the
// lines when they do not all fit. Nothing here cuts text: every character of the input
// is on some line (a word wider than the line is broken, not dropped).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace preview {

// The width `utf8` takes when drawn (the font's, in pixels; tests count code points).
using Measure = std::function<double(std::string_view utf8)>;

// Lines no wider than `width`: words joined by one space, a '\n' starts a new line, a word
// wider than `width` is split between code points.
std::vector<std::string> wrap_words(std::string_view text, double width, const Measure& measure);

// Which of `total` lines are shown when `fits` lines fit and the view is scrolled by
// `offset` lines (clamped, so scrolling past an end stops at it).
struct ScrollWindow {
  int first = 0, shown = 0, total = 0;

  bool more_above() const { return first > 0; }
  bool more_below() const { return first + shown < total; }
  int last_offset() const { return total > shown ? total - shown : 0; }
};
ScrollWindow scroll_window(int total, int fits, int offset);

}  // namespace preview
