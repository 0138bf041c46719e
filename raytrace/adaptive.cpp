#include "raytrace/adaptive.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace walk::rt {

double squared_standard_error(const HalfBuffers& h) {
  // Unknown until each half has a sample: infinite, so no window around it can stop.
  if (h.even == 0 || h.odd == 0) return std::numeric_limits<double>::infinity();
  const double difference = h.even_sum / h.even - h.odd_sum / h.odd;
  // σ² ≈ (A − B)² / (1/n_A + 1/n_B), over n.
  const double inverse_counts = 1.0 / h.even + 1.0 / h.odd;
  return difference * difference / inverse_counts / h.samples();
}

double relative_squared_error(const HalfBuffers& h, double floor) {
  const double scale = std::max(h.mean(), floor);
  return squared_standard_error(h) / (scale * scale);
}

void window_mean(std::span<const double> values, int width, int height, int radius,
                 std::span<double> out) {
  // Separable: the window's rows summed first, then the row sums down the columns; the
  // clipped window is a rectangle, so its count is the product of its two extents.
  std::vector<double> rows(values.size());
  for (int y = 0; y < height; ++y) {
    const double* row = values.data() + size_t(y) * width;
    for (int x = 0; x < width; ++x) {
      double sum = 0.0;
      for (int i = std::max(0, x - radius); i <= std::min(width - 1, x + radius); ++i) sum += row[i];
      rows[size_t(y) * width + x] = sum;
    }
  }
  for (int y = 0; y < height; ++y) {
    const int y0 = std::max(0, y - radius), y1 = std::min(height - 1, y + radius);
    for (int x = 0; x < width; ++x) {
      const int x0 = std::max(0, x - radius), x1 = std::min(width - 1, x + radius);
      double sum = 0.0;
      for (int j = y0; j <= y1; ++j) sum += rows[size_t(j) * width + x];
      out[size_t(y) * width + x] = sum / ((x1 - x0 + 1) * (y1 - y0 + 1));
    }
  }
}

size_t update_converged(std::span<const HalfBuffers> pixels, int width, int height,
                      const StoppingRule& rule, std::span<double> relative_errors,
                      std::span<double> window, std::span<unsigned char> converged) {
  for (size_t i = 0; i < pixels.size(); ++i) {
    relative_errors[i] = relative_squared_error(pixels[i], rule.floor);
  }
  window_mean(relative_errors, width, height, rule.radius, window);
  const double target_squared = rule.target * rule.target;
  size_t count = 0;
  for (size_t i = 0; i < pixels.size(); ++i) {
    if (!converged[i] && pixels[i].samples() >= rule.min_samples && window[i] < target_squared) {
      converged[i] = 1;
    }
    count += converged[i];
  }
  return count;
}

}  // namespace walk::rt
