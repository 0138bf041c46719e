#include "preview/stipple.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace preview {

Stipple stipple_of(const std::vector<double>& dash) {
  const double period = std::accumulate(dash.begin(), dash.end(), 0.0);
  if (dash.empty() || period <= 0) return {};
  // One period in the 16 bits, each bit `factor` pixels: a bit is on where the dash is.
  const int factor = std::max(1, static_cast<int>(std::ceil(period / 16.0)));
  const double scale = 16.0 * factor / period;  // the period stretched to fill the 16 bits
  std::uint16_t pattern = 0;
  for (int bit = 0; bit < 16; ++bit) {
    const double at = (bit + 0.5) * factor / scale;  // the bit's middle, in dash pixels
    double end = 0;
    for (size_t i = 0; i < dash.size(); ++i) {
      end += dash[i];
      if (at < end) {
        if (i % 2 == 0) pattern = static_cast<std::uint16_t>(pattern | (1u << bit));
        break;
      }
    }
  }
  return {pattern, factor};
}

}  // namespace preview
