// A rendered image: linear radiance plus the first-hit layers a denoiser or compositor
// wants (albedo, normal, depth) and how many samples each pixel took.
#pragma once

#include <vector>

#include "raytrace/math.h"

namespace walk::rt {

struct Image {
  int width = 0, height = 0;
  std::vector<Color> color, albedo;
  std::vector<Vec3f> normal;
  std::vector<float> depth;
  std::vector<int> samples;

  Image() = default;
  Image(int w, int h)
      : width(w),
        height(h),
        color(size_t(w) * h, Color(0.0f)),
        albedo(size_t(w) * h, Color(0.0f)),
        normal(size_t(w) * h, Vec3f(0.0f)),
        depth(size_t(w) * h, 0.0f),
        samples(size_t(w) * h, 0) {}
  size_t index(int x, int y) const { return size_t(y) * width + x; }
};

}  // namespace walk::rt
