// The reconstruction filter, applied by importance sampling it (pbrt-v4's approach): each
// camera sample lands at an offset drawn from the filter, with weight 1, in its own
// pixel only. Pixels then never share samples, which keeps them independent: tiles need
// no locks, and adaptive sampling, shards and thread counts cannot change an image.
#pragma once

#include <array>

#include "raytrace/math.h"

namespace walk::rt {

class GaussianFilter {
 public:
  explicit GaussianFilter(float radius = 1.5f, float sigma = 0.5f);
  Vec2f sample(const Vec2f& u) const;  // offset from the pixel centre, in pixels
  float radius() const { return radius_; }
  // The offset one axis takes for a uniform u: the filter's inverse CDF.
  float offset(float u) const;

 private:
  static constexpr int kEntries = 256;
  float radius_;
  // The inverse CDF at u = k / kEntries, interpolated linearly between entries: a sample
  // costs one lookup, with no search. (With weight-1 samples the filter is whatever
  // density this draws, so the interpolation is the filter, not an approximation of it
  // that would need correcting.)
  std::array<float, kEntries + 1> inverse_cdf_{};
};

}  // namespace walk::rt
