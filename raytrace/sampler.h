// The sampler: Owen-scrambled Sobol' points, padded (Burley 2020, "Practical Hash-based
// Owen Scrambling"). Each draw of a path (the pixel offset, the lens, a light sample, a
// BSDF sample…) is its own dimension; a 2-D draw takes the first two Sobol' dimensions,
// which form a (0,2)-sequence: any 2^k consecutive samples of a pixel put exactly one
// point in each of 2^k equal boxes of the square. A hash of (seed, pixel, dimension)
// shuffles the sample order and scrambles the digits, so dimensions and pixels are
// independent of one another, and the error is noise rather than structure.
//
// Every number is a function of (seed, pixel, sample index, dimension) alone: no state
// crosses pixels, so an image is bit-identical for any tiling, thread count, or split into
// passes, shards and resumed runs.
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

constexpr uint32_t reverse_bits(uint32_t x) {
  x = __builtin_bswap32(x);  // the bytes in one instruction, then the bits within them
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  return x;
}

// Both halves of x reversed at once (reverse_bits(lo) in the high half, reverse_bits(hi)
// in the low): a 2-D draw reverses its two coordinates for the price of one.
constexpr uint64_t reverse_bits_pair(uint64_t x) {
  x = __builtin_bswap64(x);
  x = ((x & 0x0f0f0f0f0f0f0f0full) << 4) | ((x & 0xf0f0f0f0f0f0f0f0ull) >> 4);
  x = ((x & 0x3333333333333333ull) << 2) | ((x & 0xccccccccccccccccull) >> 2);
  x = ((x & 0x5555555555555555ull) << 1) | ((x & 0xaaaaaaaaaaaaaaaaull) >> 1);
  return x;
}

// A hash in which every bit depends only on the bits below it (even multipliers and
// additions carry upward only): applied to bit-reversed digits it is an Owen scramble,
// a random permutation of each digit that depends on the digits above it.
constexpr uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

constexpr uint32_t owen_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// Sobol' dimension 0 is the van der Corput sequence, the index's bits reversed.
// Dimension 1's direction numbers come from the primitive polynomial x + 1:
// v₀ = 2³¹, v_k = v_{k−1} ⊕ (v_{k−1} >> 1); point = ⊕ of v_k over the index's set bits k.
// Both are kept bit-reversed (the Owen scramble works on reversed digits anyway), and
// dimension 1 is summed a byte at a time from tables of the XORs.
struct SobolTables {
  uint32_t byte[4][256] = {};
  constexpr SobolTables() {
    uint32_t v[32] = {};
    v[0] = 0x80000000u;
    for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
    for (int b = 0; b < 4; ++b) {
      for (uint32_t x = 0; x < 256; ++x) {
        uint32_t sum = 0;
        for (int bit = 0; bit < 8; ++bit) {
          if (x & (1u << bit)) sum ^= reverse_bits(v[8 * b + bit]);
        }
        byte[b][x] = sum;
      }
    }
  }
};
inline constexpr SobolTables kSobolTables;

// reverse_bits(Sobol' dimension 1 of `index`).
constexpr uint32_t sobol_dimension1_reversed(uint32_t index) {
  const auto& t = kSobolTables.byte;
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^
         t[3][index >> 24];
}

// The same of reverse_bits(y), from bytes of y itself: a shuffled index is born
// bit-reversed (shuffled_index_reversed), and this saves reversing it back for dimension 1.
// Byte b of reverse(y) is byte 3 − b of y reversed, so each table is one of the above with
// its entries permuted.
struct SobolTablesOfReversed {
  uint32_t byte[4][256] = {};
  constexpr SobolTablesOfReversed() {
    for (int b = 0; b < 4; ++b) {
      for (uint32_t x = 0; x < 256; ++x) {
        byte[b][x] = kSobolTables.byte[3 - b][reverse_bits(x) >> 24];
      }
    }
  }
};
inline constexpr SobolTablesOfReversed kSobolTablesOfReversed;

// sobol_dimension1_reversed(reverse_bits(y)).
constexpr uint32_t sobol_dimension1_of_reversed(uint32_t y) {
  const auto& t = kSobolTablesOfReversed.byte;
  return t[0][y & 0xffu] ^ t[1][(y >> 8) & 0xffu] ^ t[2][(y >> 16) & 0xffu] ^ t[3][y >> 24];
}

// The scrambled points themselves, in [0,1) as 32-bit fractions:
// owen_scramble(sobol_dimension0(i)) = reverse(LK(reverse(reverse(i)))) = reverse(LK(i)).
constexpr uint32_t scrambled_sobol0(uint32_t index, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(index, seed));
}
constexpr uint32_t scrambled_sobol1(uint32_t index, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(sobol_dimension1_reversed(index), seed));
}

constexpr float to_unit_float(uint32_t bits) {
  return static_cast<float>(bits >> 8) * 0x1p-24f;  // 24 bits: exactly representable, < 1
}

// Sobol' is the default; independent uniforms (a hash of everything) are there to show,
// and to test, what the low-discrepancy points buy: plain Monte Carlo's 1/√n.
enum class SampleSequence { Sobol, Independent };

class Sampler {
 public:
  Sampler(uint32_t seed, uint64_t pixel, uint32_t sample_index,
          SampleSequence sequence = SampleSequence::Sobol)
      : key_(mix64(mix64(seed + 0x9e3779b97f4a7c15ull) ^ pixel)),
        reversed_index_(reverse_bits(sample_index)),
        sequence_(sequence) {
    if (sequence_ == SampleSequence::Independent) key_ = mix64(key_ ^ sample_index);
  }

  float next_1d() {
    const uint64_t h = next_hash();
    if (sequence_ == SampleSequence::Independent) return to_unit_float(static_cast<uint32_t>(h));
    return to_unit_float(scrambled_sobol0(shuffled_index(h), static_cast<uint32_t>(h >> 32)));
  }
  Vec2f next_2d() {
    const uint64_t h = next_hash();
    if (sequence_ == SampleSequence::Independent) {
      return {to_unit_float(static_cast<uint32_t>(h)),
              to_unit_float(static_cast<uint32_t>(h >> 32))};
    }
    // Three 32-bit seeds from one hash: its halves, and the top half of its product with
    // an odd constant (every bit of h reaches it), rather than hashing h again.
    // Dimension 1 reads the shuffled index in the bit-reversed form it is made in.
    const uint32_t reversed_index = shuffled_index_reversed(h);
    const uint32_t index = reverse_bits(reversed_index);
    // scrambled_sobol0(index, ·) and the scrambled dimension 1, sharing the final reversal.
    const uint64_t scrambled =
        reverse_bits_pair((uint64_t(laine_karras_permutation(
                               sobol_dimension1_of_reversed(reversed_index),
                               static_cast<uint32_t>((h * 0xd1342543de82ef95ull) >> 32)))
                           << 32) |
                          laine_karras_permutation(index, static_cast<uint32_t>(h >> 32)));
    return {to_unit_float(static_cast<uint32_t>(scrambled >> 32)),
            to_unit_float(static_cast<uint32_t>(scrambled))};
  }

 private:
  uint64_t next_hash() { return mix64(key_ + 0x632be59bd9b4e019ull * ++dimension_); }
  // Each dimension visits the pixel's samples in its own Owen-scrambled order, so no two
  // dimensions are correlated.
  uint32_t shuffled_index(uint64_t h) const { return reverse_bits(shuffled_index_reversed(h)); }
  uint32_t shuffled_index_reversed(uint64_t h) const {
    return laine_karras_permutation(reversed_index_, static_cast<uint32_t>(h));
  }

  uint64_t key_;
  uint32_t reversed_index_;
  SampleSequence sequence_;
  uint64_t dimension_ = 0;
};

}  // namespace walk::rt
