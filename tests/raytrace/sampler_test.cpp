// The sampler's promises, checked from their definitions: Sobol' dimension 1 as the
// direction numbers of x + 1 define it; the (0,2)-sequence property (2^k consecutive
// samples of a pixel put one point in every elementary box of area 2^-k) surviving the
// scramble and the shuffle; independent dimensions; and the resulting integration error
// well below plain Monte Carlo's on a smooth integrand.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <vector>

#include "raytrace/sampler.h"

using namespace walk::rt;

namespace {

// Sobol' dimension 1 by its definition, one bit at a time.
uint32_t sobol1_by_definition(uint32_t index) {
  uint32_t result = 0, v = 0x80000000u;
  for (; index != 0; index >>= 1, v ^= v >> 1) {
    if (index & 1u) result ^= v;
  }
  return result;
}

// The 2^k points a pixel's first 2^k samples draw at its `dimension`-th 2-D draw.
std::vector<Vec2f> points_2d(uint32_t seed, uint64_t pixel, int dimension, int count) {
  std::vector<Vec2f> points;
  for (int i = 0; i < count; ++i) {
    Sampler s(seed, pixel, static_cast<uint32_t>(i));
    for (int d = 0; d < dimension; ++d) s.next_2d();
    points.push_back(s.next_2d());
  }
  return points;
}

}  // namespace

TEST_CASE("Sobol' dimension 1 by the superset-XOR transform equals its definition") {
  uint64_t state = 1;
  for (int i = 0; i < 10000; ++i) {
    const auto index = static_cast<uint32_t>(mix64(++state));
    REQUIRE(reverse_bits(sobol_dimension1_reversed(index)) == sobol1_by_definition(index));
  }
  for (uint32_t index = 0; index < 4096; ++index) {
    REQUIRE(reverse_bits(sobol_dimension1_reversed(index)) == sobol1_by_definition(index));
  }
  // Its first points: 0, 1/2, 3/4, 1/4 (the Pascal matrix's columns).
  CHECK(sobol1_by_definition(1) == 0x80000000u);
  CHECK(sobol1_by_definition(2) == 0xc0000000u);
  CHECK(sobol1_by_definition(3) == 0x40000000u);
}

TEST_CASE("2^k samples of a pixel fill every elementary box of area 2^-k exactly once") {
  for (int k : {4, 6, 8}) {
    const int n = 1 << k;
    for (uint64_t pixel : {0ull, 17ull, 123456ull}) {
      for (int dimension : {0, 1, 5}) {
        const std::vector<Vec2f> p = points_2d(3, pixel, dimension, n);
        for (int a = 0; a <= k; ++a) {  // boxes 2^-a wide and 2^-(k-a) tall
          std::set<int> boxes;
          for (const Vec2f& q : p) {
            REQUIRE(q.x >= 0.0f);
            REQUIRE(q.x < 1.0f);
            REQUIRE(q.y >= 0.0f);
            REQUIRE(q.y < 1.0f);
            const int bx = static_cast<int>(q.x * float(1 << a));
            const int by = static_cast<int>(q.y * float(1 << (k - a)));
            boxes.insert(by * (1 << a) + bx);
          }
          INFO("k " << k << " pixel " << pixel << " dimension " << dimension << " a " << a);
          CHECK(static_cast<int>(boxes.size()) == n);
        }
      }
    }
  }
}

TEST_CASE("1-D draws put one of 2^k samples in each interval of width 2^-k") {
  const int n = 64;
  std::set<int> cells;
  for (int i = 0; i < n; ++i) {
    Sampler s(9, 42, static_cast<uint32_t>(i));
    s.next_2d();
    cells.insert(static_cast<int>(s.next_1d() * n));
  }
  CHECK(static_cast<int>(cells.size()) == n);
}

TEST_CASE("dimensions and pixels are uncorrelated") {
  const int n = 4096;
  auto correlation = [](const std::vector<float>& a, const std::vector<float>& b) {
    double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
    for (int i = 0; i < n; ++i) {
      sa += a[i], sb += b[i], sab += a[i] * b[i], saa += a[i] * a[i], sbb += b[i] * b[i];
    }
    const double cov = sab / n - sa / n * sb / n;
    return cov / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
  };
  std::vector<float> first(n), second(n), other_pixel(n);
  for (int i = 0; i < n; ++i) {
    Sampler s(1, 5, static_cast<uint32_t>(i)), t(1, 6, static_cast<uint32_t>(i));
    first[i] = s.next_2d().x;
    second[i] = s.next_2d().x;
    other_pixel[i] = t.next_2d().x;
  }
  // Independent uniforms: |r| ~ 1/√n ≈ 0.016.
  CHECK(std::abs(correlation(first, second)) < 0.06);
  CHECK(std::abs(correlation(first, other_pixel)) < 0.06);
}

TEST_CASE("a smooth integrand converges far faster than plain Monte Carlo") {
  // ∫∫ exp(x) cos(y) dx dy over the unit square = (e − 1) sin 1.
  const double exact = (std::exp(1.0) - 1.0) * std::sin(1.0);
  const int n = 1024, pixels = 32;
  double squared = 0.0, mc_squared = 0.0;
  for (int p = 0; p < pixels; ++p) {
    double sum = 0.0, mc = 0.0;
    for (int i = 0; i < n; ++i) {
      Sampler s(11, static_cast<uint64_t>(p), static_cast<uint32_t>(i));
      const Vec2f u = s.next_2d();
      sum += std::exp(u.x) * std::cos(u.y);
      // Plain Monte Carlo from independent hashed numbers, for comparison.
      const uint64_t h =
          mix64(mix64(static_cast<uint64_t>(p) * 1000003u + static_cast<uint64_t>(i)));
      const double x = static_cast<double>(h >> 40) * 0x1p-24,
                   y = static_cast<double>(h & 0xffffff) * 0x1p-24;
      mc += std::exp(x) * std::cos(y);
    }
    squared += std::pow(sum / n - exact, 2);
    mc_squared += std::pow(mc / n - exact, 2);
  }
  const double rmse = std::sqrt(squared / pixels), mc_rmse = std::sqrt(mc_squared / pixels);
  INFO("scrambled Sobol' RMSE " << rmse << ", plain MC " << mc_rmse);
  // MC: σ/√n with σ ≈ 0.33, about 0.01. Owen-scrambled Sobol': ~n^-1.5, orders below.
  CHECK(mc_rmse > 0.004);
  CHECK(rmse < mc_rmse / 20.0);
}

TEST_CASE("points made in a batch equal the sampler's own next_2d, for both sequences") {
  for (const SampleSequence sequence : {SampleSequence::Sobol, SampleSequence::Independent}) {
    std::vector<Draw2D> draws;
    std::vector<Vec2f> expected;
    for (uint32_t i = 0; i < 1000; ++i) {
      Sampler a(7u, i % 37, i, sequence), b(7u, i % 37, i, sequence);
      for (uint32_t d = 0; d < i % 5; ++d) a.next_2d(), b.next_2d();
      draws.push_back(a.draw_2d());
      expected.push_back(b.next_2d());
    }
    std::vector<Vec2f> points(draws.size());
    points_2d(draws, sequence, points);
    int same = 0;
    for (size_t i = 0; i < points.size(); ++i) same += points[i] == expected[i];
    CHECK(same == 1000);
  }
}

namespace {

// How many of the 2^k elementary boxes of area 2^-k (all shapes) hold one of the points
// of samples [first, first + 2^k) of a pixel's `dimension`-th 2-D draw, fewest over shapes.
int fewest_boxes_filled(int first, int k, int dimension, uint64_t pixel) {
  std::vector<Vec2f> p;
  for (int i = first; i < first + (1 << k); ++i) {
    Sampler s(3, pixel, static_cast<uint32_t>(i));
    for (int d = 0; d < dimension; ++d) s.next_2d();
    p.push_back(s.next_2d());
  }
  int fewest = 1 << k;
  for (int a = 0; a <= k; ++a) {
    std::set<int> boxes;
    for (const Vec2f& q : p) {
      boxes.insert(static_cast<int>(q.y * float(1 << (k - a))) * (1 << a) +
                   static_cast<int>(q.x * float(1 << a)));
    }
    fewest = std::min(fewest, static_cast<int>(boxes.size()));
  }
  return fewest;
}

}  // namespace

// Adaptive sampling's half-buffers (adaptive.h) compare the first and the second half of a
// pixel's first 2^k samples, which must each be as stratified as 2^(k-1) samples can be:
// Sobol' points [j·2^m, (j+1)·2^m) are a (0, m, 2)-net, and the shuffle (a nested
// scramble of the index) maps aligned blocks of indices onto aligned blocks.
TEST_CASE("the first and the second half of 2^k samples are each a (0, k-1, 2)-net") {
  for (int k : {4, 6, 8}) {
    const int half = 1 << (k - 1);
    for (uint64_t pixel : {0ull, 99ull, 7654321ull}) {
      for (int dimension : {0, 2, 7}) {
        INFO("k " << k << " pixel " << pixel << " dimension " << dimension);
        CHECK(fewest_boxes_filled(0, k - 1, dimension, pixel) == half);
        CHECK(fewest_boxes_filled(half, k - 1, dimension, pixel) == half);
      }
    }
  }
}

TEST_CASE("the even samples are not a net: the half-buffers must not split by parity") {
  // 2^(k-1) even-numbered samples of the 2^k: a random half of the net, so some box of
  // area 2^-(k-1) gets two points and another none (for nearly every pixel; here most).
  int not_nets = 0;
  for (uint64_t pixel = 0; pixel < 20; ++pixel) {
    std::vector<Vec2f> p;
    for (int i = 0; i < 64; i += 2) {
      Sampler s(3, pixel, static_cast<uint32_t>(i));
      p.push_back(s.next_2d());
    }
    std::set<int> boxes;  // 32 boxes of 1/8 × 1/4
    for (const Vec2f& q : p) {
      boxes.insert(static_cast<int>(q.y * 4.0f) * 8 + static_cast<int>(q.x * 8.0f));
    }
    not_nets += boxes.size() < 32;
  }
  CHECK(not_nets >= 15);
}

namespace {

// Sobol' dimensions 2 and 3 by their definition (Joe and Kuo: x² + x + 1 with m = 1, 3;
// x³ + x + 1 with m = 1, 3, 1), m_k = 2 a₁ m_{k−1} ⊕ … ⊕ 2^s m_{k−s} ⊕ m_{k−s}, one bit of
// the index at a time, v_k = m_k / 2^k.
uint32_t sobol_by_definition(int degree, uint32_t inner, std::vector<uint32_t> m, uint32_t index) {
  for (int k = degree; k < 32; ++k) {
    uint32_t mk = m[k - degree] ^ (m[k - degree] << degree);
    for (int j = 1; j < degree; ++j) {
      if ((inner >> (degree - 1 - j)) & 1u) mk ^= m[k - j] << j;
    }
    m.push_back(mk);
  }
  uint32_t result = 0;
  for (int k = 0; index != 0; ++k, index >>= 1) {
    if (index & 1u) result ^= m[k] << (31 - k);
  }
  return result;
}

// Whether `points` (each in [0,1)^d) is a (t, k, d)-net in base 2: every elementary box of
// volume 2^(t−k) holds exactly 2^t of the 2^k points.
bool is_net(const std::vector<std::vector<float>>& points, int k, int t) {
  const int d = static_cast<int>(points.front().size());
  std::vector<int> split(d, 0);  // bits of each axis; they sum to k − t
  const int q = k - t;
  bool all = true;
  std::function<void(int, int)> visit = [&](int axis, int left) {
    if (axis == d - 1) {
      split[axis] = left;
      std::map<uint64_t, int> boxes;
      for (const std::vector<float>& p : points) {
        uint64_t key = 0;
        for (int a = 0; a < d; ++a) {
          key = (key << split[a]) | static_cast<uint64_t>(p[a] * float(1 << split[a]));
        }
        ++boxes[key];
      }
      all = all && boxes.size() == (1ull << q);
      for (const auto& [box, count] : boxes) all = all && count == (1 << t);
      return;
    }
    for (int bits = 0; bits <= left; ++bits) {
      split[axis] = bits;
      visit(axis + 1, left - bits);
    }
  };
  visit(0, q);
  return all;
}

}  // namespace

TEST_CASE("Sobol' dimensions 2 and 3 equal their definition") {
  uint64_t state = 3;
  for (int i = 0; i < 10000; ++i) {  // the shuffled indices have all 32 bits set at random
    const auto index = static_cast<uint32_t>(mix64(++state));
    REQUIRE(sobol_point(kSobolDimension2, index) == sobol_by_definition(2, 1, {1, 3}, index));
    REQUIRE(sobol_point(kSobolDimension3, index) == sobol_by_definition(3, 1, {1, 3, 1}, index));
  }
  for (uint32_t index = 0; index < 4096; ++index) {
    REQUIRE(sobol_point(kSobolDimension2, index) == sobol_by_definition(2, 1, {1, 3}, index));
    REQUIRE(sobol_point(kSobolDimension3, index) == sobol_by_definition(3, 1, {1, 3, 1}, index));
  }
  // The first points, from the m's: dimension 2 goes 0, 1/2, 3/4 (m₂ = 3), 1/4; dimension 3
  // takes 1/8 at index 4 (m₃ = 1).
  CHECK(sobol_point(kSobolDimension2, 1) == 0x80000000u);
  CHECK(sobol_point(kSobolDimension2, 2) == 0xc0000000u);
  CHECK(sobol_point(kSobolDimension2, 3) == 0x40000000u);
  CHECK(sobol_point(kSobolDimension3, 4) == 0x20000000u);
}

TEST_CASE("a draw taken with the previous one makes a 4-D net with it, two plain draws do not") {
  // Sobol's t-value over its first s dimensions is at most Σ (degree − 1) of their
  // polynomials: x, x + 1, x² + x + 1, x³ + x + 1 give t ≤ 0 + 0 + 1 + 2 = 3. The scramble
  // and the shared shuffle keep nets nets.
  for (int k : {4, 6, 8}) {
    const int n = 1 << k;
    for (uint64_t pixel : {0ull, 99ull}) {
      std::vector<std::vector<float>> paired, plain, lobe;
      for (int i = 0; i < n; ++i) {
        Sampler s(5, pixel, static_cast<uint32_t>(i));
        const Vec2f film = s.next_2d();
        const Vec2f sun = s.next_2d_with_previous();
        paired.push_back({film.x, film.y, sun.x, sun.y});
        const Vec2f direction = s.next_2d();
        lobe.push_back({direction.x, direction.y, s.next_1d_with_previous()});
        Sampler t(5, pixel, static_cast<uint32_t>(i));
        const Vec2f a = t.next_2d(), b = t.next_2d();
        plain.push_back({a.x, a.y, b.x, b.y});
      }
      INFO("k " << k << " pixel " << pixel);
      CHECK(is_net(paired, k, 3));
      // (At 16 points every box of volume ½ splits one axis, which each draw stratifies alone.)
      if (k > 4) CHECK(!is_net(plain, k, 3));
      // Dimensions 0, 1, 2: t ≤ 0 + 0 + 1.
      CHECK(is_net(lobe, k, 1));
      // The sun's own square is still a net (dimensions 2, 3: t ≤ 1 + 2).
      std::vector<std::vector<float>> sun;
      for (const std::vector<float>& p : paired) sun.push_back({p[2], p[3]});
      CHECK(is_net(sun, k, 3));
    }
  }
}

TEST_CASE("draws taken with the previous one leave the next draws as plain draws leave them") {
  for (uint32_t i = 0; i < 64; ++i) {
    Sampler a(7, 3, i), b(7, 3, i);
    a.next_2d(), b.next_2d();
    a.next_2d_with_previous(), b.next_2d();
    a.next_1d_with_previous(), b.next_1d();
    CHECK(a.next_2d() == b.next_2d());
  }
}
