// The sampler: Owen-scrambled Sobol' points, padded (Burley 2020, "Practical Hash-based
// Owen Scrambling"). Each draw of a path (the pixel offset, the lens, a light sample, a
// BSDF sample…) is its own dimension; a 2-D draw takes the first two Sobol' dimensions,
// which form a (0,2)-sequence: any 2^k consecutive samples of a pixel put exactly one
// point in each of 2^k equal boxes of the square. A hash of (seed, pixel, dimension)
// shuffles the sample order and scrambles the digits, so dimensions and pixels are
// independent of one another, and the error is noise rather than structure. Where two draws
// gain from being stratified together (the film offset and the sun's disc at the first
// vertex; a BSDF's direction and its lobe choice), the second takes the first's shuffle and
// Sobol' dimensions 2 (and 3), so the pair is one 3- or 4-D Sobol' point (the *_with_previous
// draws).
//
// Every number is a function of (seed, pixel, sample index, dimension) alone: no state
// crosses pixels, so an image is bit-identical for any tiling, thread count, or split into
// passes, shards and resumed runs.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>

#include "raytrace/math.h"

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
// Both are kept bit-reversed, as the Owen scramble wants them.
//
// Bit m of v_k, counted from the top, is C(k, m) mod 2 (the rows of Pascal's triangle),
// which by Lucas' theorem is 1 exactly when m's set bits are among k's. So bit m of the
// reversed point is the XOR of the index's bits k ⊇ m: a superset-XOR transform over the
// five bits of a bit position, one shift-and-XOR per bit (no tables, no loop over bits).
constexpr uint32_t sobol_dimension1_reversed(uint32_t index) {
  uint32_t r = index;
  r ^= (r >> 1) & 0x55555555u;   // positions m with bit 0 clear take in m + 1
  r ^= (r >> 2) & 0x33333333u;   // … bit 1 clear, m + 2
  r ^= (r >> 4) & 0x0f0f0f0fu;   // … bit 2 clear, m + 4
  r ^= (r >> 8) & 0x00ff00ffu;   // … bit 3 clear, m + 8
  r ^= (r >> 16) & 0x0000ffffu;  // … bit 4 clear, m + 16
  return r;
}

// The scrambled points themselves, in [0,1) as 32-bit fractions:
// owen_scramble(sobol_dimension0(i)) = reverse(LK(reverse(reverse(i)))) = reverse(LK(i)).
constexpr uint32_t scrambled_sobol0(uint32_t index, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(index, seed));
}
constexpr uint32_t scrambled_sobol1(uint32_t index, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(sobol_dimension1_reversed(index), seed));
}

// Sobol' dimensions 2 and 3 (Joe and Kuo's direction numbers: x² + x + 1 with m = 1, 3, and
// x³ + x + 1 with m = 1, 3, 1), for the draws stratified together with dimensions 0 and 1:
// the four dimensions of one index are a 4-D net (t = 2 or 3 to 1,024 points), where two
// independently shuffled 2-D draws are only two 2-D nets. v_k as 32-bit fractions, by the
// recurrence v_k = v_{k−s} ⊕ (v_{k−s} >> s) ⊕ a_j v_{k−j} over the polynomial's inner terms.
struct SobolMatrix {
  uint32_t v[32];
};
constexpr SobolMatrix sobol_matrix(int degree, uint32_t inner, std::initializer_list<uint32_t> m) {
  SobolMatrix matrix{};
  int k = 0;
  for (const uint32_t mk : m) {
    matrix.v[k] = mk << (31 - k);
    ++k;
  }
  for (; k < 32; ++k) {
    uint32_t v = matrix.v[k - degree] ^ (matrix.v[k - degree] >> degree);
    for (int j = 1; j < degree; ++j) {
      if ((inner >> (degree - 1 - j)) & 1u) v ^= matrix.v[k - j];
    }
    matrix.v[k] = v;
  }
  return matrix;
}
// The point of an index is the XOR of the columns of its set bits. The shuffled index has all
// 32 bits random, so a loop over them would take 32 steps and as many mispredicted branches;
// instead a table per byte of the index holds the XOR for each of its 256 values.
struct SobolTables {
  uint32_t byte[4][256];
};
constexpr SobolTables sobol_tables(const SobolMatrix& matrix) {
  SobolTables tables{};
  for (int b = 0; b < 4; ++b) {
    for (uint32_t value = 0; value < 256; ++value) {
      uint32_t x = 0;
      for (int k = 0; k < 8; ++k) {
        if ((value >> k) & 1u) x ^= matrix.v[8 * b + k];
      }
      tables.byte[b][value] = x;
    }
  }
  return tables;
}
inline constexpr SobolTables kSobolDimension2 = sobol_tables(sobol_matrix(2, 1, {1, 3}));
inline constexpr SobolTables kSobolDimension3 = sobol_tables(sobol_matrix(3, 1, {1, 3, 1}));

constexpr uint32_t sobol_point(const SobolTables& tables, uint32_t index) {
  return tables.byte[0][index & 0xffu] ^ tables.byte[1][(index >> 8) & 0xffu] ^
         tables.byte[2][(index >> 16) & 0xffu] ^ tables.byte[3][index >> 24];
}

constexpr float to_unit_float(uint32_t bits) {
  // 24 bits: exactly representable, < 1 (and a signed int, which SIMD converts directly).
  return static_cast<float>(static_cast<int32_t>(bits >> 8)) * 0x1p-24f;
}

// Sobol' is the default; independent uniforms (a hash of everything) are there to show,
// and to test, what the low-discrepancy points buy: plain Monte Carlo's 1/√n.
enum class SampleSequence { Sobol, Independent };

// A 2-D draw taken from a sampler but not yet made a point: the draw's hash, and the
// sample's index, bit-reversed. Paths traced together take their draws one by one (each
// from its own sampler, in its own order), then make all the points at once (points_2d),
// which runs several draws at a time in SIMD registers.
struct Draw2D {
  uint64_t hash;
  uint32_t reversed_index;
};

// Owen-scrambled Sobol' dimensions 0 and 1 at the draw's shuffled index. Three 32-bit
// seeds come from one hash: its halves (the shuffle, dimension 0) and the top half of its
// product with an odd constant (dimension 1; every bit of the hash reaches it).
inline Vec2f scrambled_point(const Draw2D& d) {
  // Each dimension visits the pixel's samples in its own Owen-scrambled order, so no two
  // dimensions are correlated. The shuffled index is born bit-reversed.
  const uint32_t index =
      reverse_bits(laine_karras_permutation(d.reversed_index, static_cast<uint32_t>(d.hash)));
  return {to_unit_float(scrambled_sobol0(index, static_cast<uint32_t>(d.hash >> 32))),
          to_unit_float(scrambled_sobol1(
              index, static_cast<uint32_t>((d.hash * 0xd1342543de82ef95ull) >> 32)))};
}

// Owen-scrambled Sobol' dimensions 2 and 3 at the draw's shuffled index, shuffled as
// scrambled_point shuffles: a draw that shares another's shuffle (its hash's low half, see
// Sampler::draw_2d_with_previous) takes the same index, so the two points are one 4-D point.
inline Vec2f scrambled_point_dimensions23(const Draw2D& d) {
  const uint32_t index =
      reverse_bits(laine_karras_permutation(d.reversed_index, static_cast<uint32_t>(d.hash)));
  return {
      to_unit_float(
          owen_scramble(sobol_point(kSobolDimension2, index), static_cast<uint32_t>(d.hash >> 32))),
      to_unit_float(owen_scramble(sobol_point(kSobolDimension3, index),
                                  static_cast<uint32_t>((d.hash * 0xd1342543de82ef95ull) >> 32)))};
}

// Plain Monte Carlo: the hash's halves (it already depends on the sample index).
inline Vec2f independent_point(const Draw2D& d) {
  return {to_unit_float(static_cast<uint32_t>(d.hash)),
          to_unit_float(static_cast<uint32_t>(d.hash >> 32))};
}

// points[i] = the point of draws[i]: scrambled_point or independent_point, the same bits,
// several at a time (an AVX2 build of the loop is chosen at run time where the CPU has it).
void points_2d(std::span<const Draw2D> draws, SampleSequence sequence, std::span<Vec2f> points);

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
  // The next 2-D draw, to make a point of later (points_2d), or now (next_2d).
  Draw2D draw_2d() {
    const uint64_t h = next_hash();
    previous_shuffle_ = static_cast<uint32_t>(h);
    return {h, reversed_index_};
  }
  Vec2f next_2d() {
    const Draw2D d = draw_2d();
    return sequence_ == SampleSequence::Independent ? independent_point(d) : scrambled_point(d);
  }
  // A 2-D draw stratified jointly with the previous 2-D draw (the sun's at the first vertex,
  // with the camera's film offset or lens point): it takes that draw's shuffle, so
  // scrambled_point_dimensions23 of it and scrambled_point of the previous draw are one 4-D Sobol'
  // point. It takes its own dimension all the same, so the draws after it are those of a plain
  // draw_2d. (Independent: a plain draw.)
  Draw2D draw_2d_with_previous() {
    const uint64_t h = next_hash();
    if (sequence_ == SampleSequence::Independent) return {h, reversed_index_};
    return {(h & ~0xffffffffull) | previous_shuffle_, reversed_index_};
  }
  // A 1-D draw stratified jointly with the previous 2-D draw: Sobol' dimension 2 at that
  // draw's shuffled index, so (previous point, this) is one 3-D Sobol' point. (A BSDF's lobe
  // choice: the directions of either lobe are then still spread over the square, where an
  // independent choice keeps a random subset of the net.)
  float next_1d_with_previous() {
    const uint64_t h = next_hash();
    if (sequence_ == SampleSequence::Independent) return to_unit_float(static_cast<uint32_t>(h));
    const uint32_t index =
        reverse_bits(laine_karras_permutation(reversed_index_, previous_shuffle_));
    return to_unit_float(
        owen_scramble(sobol_point(kSobolDimension2, index), static_cast<uint32_t>(h >> 32)));
  }
  Vec2f next_2d_with_previous() {
    const Draw2D d = draw_2d_with_previous();
    return sequence_ == SampleSequence::Independent ? independent_point(d)
                                                    : scrambled_point_dimensions23(d);
  }
  SampleSequence sequence() const { return sequence_; }

 private:
  uint64_t next_hash() { return mix64(key_ + 0x632be59bd9b4e019ull * ++dimension_); }
  // The 1-D draws' order, shuffled as scrambled_point shuffles the 2-D draws'.
  uint32_t shuffled_index(uint64_t h) const {
    return reverse_bits(laine_karras_permutation(reversed_index_, static_cast<uint32_t>(h)));
  }

  uint64_t key_;
  uint32_t reversed_index_;
  SampleSequence sequence_;
  uint64_t dimension_ = 0;
  uint32_t previous_shuffle_ = 0;  // the shuffle of the last draw_2d
};

}  // namespace walk::rt
