#include "raytrace/sampler.h"

namespace walk::rt {

// One loop, built twice on x86-64: for the baseline every Debian machine has, and for
// AVX2, whose 8-lane integer multiplies and byte shuffles run eight scrambles at once. The
// program picks one at load time; both give the same bits (integer arithmetic only).
// Elsewhere the compiler's own vectorisation for the target is all there is.
#if defined(__x86_64__)
#define WALK_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WALK_SIMD_CLONES
#endif

WALK_SIMD_CLONES void points_2d(std::span<const Draw2D> draws, SampleSequence sequence,
                                std::span<Vec2f> points) {
  if (sequence == SampleSequence::Independent) {
    for (size_t i = 0; i < draws.size(); ++i) points[i] = independent_point(draws[i]);
    return;
  }
  for (size_t i = 0; i < draws.size(); ++i) points[i] = scrambled_point(draws[i]);
}

}  // namespace walk::rt
