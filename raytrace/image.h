// A rendered image: linear radiance plus the first-hit layers a denoiser or compositor
// wants (albedo, normal, depth) and how many samples each pixel took.
#pragma once

#include "raytrace/huge_page_allocator.h"
#include "raytrace/math.h"

namespace walk::rt {

struct Image {
  int width = 0, height = 0;
  // Per-pixel buffers on huge pages (huge_page_allocator.h): a 1280x720 image's layers
  // are 40 MB, faulted in anew for every frame.
  PixelBuffer<Color> color, albedo;
  PixelBuffer<Vec3f> normal;
  PixelBuffer<float> depth;
  PixelBuffer<int> samples;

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
