#include "preview/onion.h"

#include <algorithm>
#include <charconv>

#include "solver/base/input_error.h"

namespace preview {

OnionSkin parse_onion(const std::string& text) {
  if (text == "states") return {true, 0};
  int every = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, every);
  if (text.empty() || error != std::errc() || stop != end || every < 1 || every > 1000) {
    throw walk::InputError("--onion " + walk::quoted_text(text) +
                           " is not allowed; allowed 'states' or a number of frames in [1, 1000]");
  }
  return {true, every};
}

std::string onion_name(const OnionSkin& onion) {
  if (onion.every == 0) return "states";
  return "every " + std::to_string(onion.every) + (onion.every == 1 ? " frame" : " frames");
}

std::vector<int> onion_frames(const walk::Timeline& tl, int current, const OnionSkin& onion) {
  std::vector<int> frames;
  if (!onion.on || tl.frames.empty()) return frames;
  current = std::clamp(current, 0, static_cast<int>(tl.frames.size()) - 1);
  const int step = tl.frames[static_cast<size_t>(current)].step;
  int first = current, last = current;  // the step's frames
  for (const walk::StateSpan& span : tl.spans) {
    if (span.step != step) continue;
    first = std::min(first, span.first);
    last = std::max(last, span.last);
    if (onion.every == 0) frames.push_back(span.last);
  }
  if (onion.every > 0) {
    for (int f = first; f <= last; f += onion.every) frames.push_back(f);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  frames.erase(std::remove(frames.begin(), frames.end(), current), frames.end());
  return frames;
}

}  // namespace preview
