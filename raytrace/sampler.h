// The sampler: every number a path draws is a hash of (seed, pixel, sample index,
// dimension). No state crosses pixels, so an image is bit-identical for any tiling,
// thread count, or split into passes, shards and resumed runs.
#pragma once

#include <cstdint>

#include "math.h"

namespace walk::rt {

// SplitMix64's finaliser: a cheap, well-mixed 64-bit hash.
constexpr uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

class Sampler {
 public:
  Sampler(uint32_t seed, uint64_t pixel, uint32_t sample_index)
      : key_(mix64(mix64(mix64(seed + 0x9e3779b97f4a7c15ull) ^ pixel) ^ sample_index)) {}

  float next_1d() {
    const uint64_t bits = mix64(key_ + 0x632be59bd9b4e019ull * ++dimension_);
    return static_cast<float>(bits >> 40) * 0x1p-24f;  // 24 bits: exactly representable, < 1
  }
  Vec2f next_2d() {
    const float x = next_1d();
    return {x, next_1d()};
  }

 private:
  uint64_t key_;
  uint64_t dimension_ = 0;
};

}  // namespace walk::rt
