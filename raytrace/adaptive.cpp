#include "raytrace/adaptive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace walk::rt {

double relative_squared_error(const HalfBuffers& h, double image_mean, double floor) {
  // The error as the display sees it: sRGB encodes about the square root of the radiance,
  // so an error dL at a pixel of luminance L shows as about dL/√L; dividing by √M more
  // makes it relative, and exactly the relative error at the image's mean brightness.
  const double scale_squared = std::max(h.mean(), floor * image_mean) * image_mean;
  return scale_squared > 0.0 ? h.squared_standard_error() / scale_squared : 0.0;
}

double image_mean_luminance(std::span<const HalfBuffers> pixels) {
  double sum = 0.0;
  for (const HalfBuffers& h : pixels) sum += h.mean();
  return pixels.empty() ? 0.0 : sum / static_cast<double>(pixels.size());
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
      for (int i = std::max(0, x - radius); i <= std::min(width - 1, x + radius); ++i)
        sum += row[i];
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

double projected_error(std::span<const HalfBuffers> pixels, std::span<const double> relative_errors,
                       std::span<const unsigned char> converged, int cap) {
  double sum = 0.0;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const double falls = converged[i] ? 1.0 : std::min(1.0, pixels[i].samples() / double(cap));
    sum += relative_errors[i] * falls;
  }
  return pixels.empty() ? 0.0 : sum / static_cast<double>(pixels.size());
}

size_t update_converged(std::span<const HalfBuffers> pixels, int width, int height,
                        const StoppingRule& rule, std::span<double> relative_errors,
                        std::span<double> window, std::span<unsigned char> converged) {
  const double image_mean = image_mean_luminance(pixels);
  for (size_t i = 0; i < pixels.size(); ++i) {
    relative_errors[i] = relative_squared_error(pixels[i], image_mean, rule.floor);
  }
  window_mean(relative_errors, width, height, rule.radius, window);
  double target_squared = rule.target * rule.target;
  if (rule.cap > 0 && rule.cap_share > 0.0) {
    const double projected = projected_error(pixels, relative_errors, converged, rule.cap);
    if (std::isfinite(projected))
      target_squared = std::max(target_squared, rule.cap_share * projected);
  }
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
