// The reconstruction filter, applied by importance sampling it (pbrt-v4's approach): each
// camera sample lands at an offset drawn from the filter, with weight 1, in its own
// pixel only. Pixels then never share samples, which keeps them independent: tiles need
// no locks, and adaptive sampling, shards and thread counts cannot change an image.
#pragma once

#include "distribution.h"
#include "math.h"

namespace walk::rt {

class GaussianFilter {
 public:
  explicit GaussianFilter(float radius = 1.5f, float sigma = 0.5f);
  Vec2f sample(const Vec2f& u) const;  // offset from the pixel centre, in pixels
  float radius() const { return radius_; }

 private:
  float radius_;
  Distribution1D distribution_;  // over [−radius, radius], one axis (the filter is separable)
};

}  // namespace walk::rt
