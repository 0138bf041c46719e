// Adaptive sampling's estimator and stopping rule: the half-buffer error against the
// closed forms of a few hand-made sample sets, its mean over many synthetic pixels of
// known variance against σ²/n, the window mean, the display weighting, and the rule
// stopping exactly the pixels it should.
#include "raytrace/adaptive.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "raytrace/sampler.h"

using namespace walk::rt;

namespace {

HalfBuffers buffers_of(std::initializer_list<double> samples) {
  HalfBuffers h;
  for (const double s : samples) h.add(s);
  return h;
}

// Uniform in [0, 1) from a hash: variance 1/12.
double uniform(uint64_t pixel, int sample) {
  return static_cast<double>(mix64(pixel * 7919u + static_cast<uint64_t>(sample) + 1) >> 11) *
         0x1p-53;
}

}  // namespace

TEST_CASE("half-buffers: the error of hand-made sample sets") {
  // One sample: no estimate yet.
  CHECK(std::isinf(buffers_of({5.0}).squared_standard_error()));
  // 1 and 3: halves 1 and 3, σ² ≈ (A − B)²/(1/1 + 1/1) = 2, over n = 2: 1.
  CHECK(buffers_of({1.0, 3.0}).squared_standard_error() == Approx(1.0));
  CHECK(buffers_of({1.0, 3.0}).mean() == Approx(2.0));
  // 1, 3, 5, 7: halves (1+3)/2 = 2 and (5+7)/2 = 6 at the doubling to 4; σ² ≈ 16/(1/2 +
  // 1/2) = 16, over 4: 4.
  CHECK(buffers_of({1.0, 3.0, 5.0, 7.0}).squared_standard_error() == Approx(4.0));
  // A fifth sample: carried forward as 1/n from the doubling at 4, 4 · 4/5.
  CHECK(buffers_of({1.0, 3.0, 5.0, 7.0, 100.0}).squared_standard_error() == Approx(3.2));
  CHECK(buffers_of({1.0, 3.0, 5.0, 7.0, 100.0}).mean() == Approx(116.0 / 5.0));
  // A constant pixel has no error, however many samples.
  CHECK(buffers_of({0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}).squared_standard_error() == 0.0);
  // Halves that differ only by their order within a half: the same estimate.
  CHECK(buffers_of({3.0, 1.0, 7.0, 5.0}).squared_standard_error() == Approx(4.0));
}

TEST_CASE("half-buffers: over pixels of known variance the estimate averages σ²/n") {
  // Independent uniform samples: σ² = 1/12. (A − B)²/4 is σ²/n times a χ² with one
  // degree of freedom, whose mean is 1 and variance 2: over 40 000 pixels the mean is
  // within 3·√(2/40000) ≈ 2 % of σ²/n.
  const int pixels = 40000;
  for (const int n : {2, 16, 64}) {
    double sum = 0.0;
    for (int p = 0; p < pixels; ++p) {
      HalfBuffers h;
      for (int i = 0; i < n; ++i) h.add(uniform(static_cast<uint64_t>(p), i));
      sum += h.squared_standard_error();
    }
    INFO("n " << n);
    CHECK(sum / pixels == Approx(1.0 / 12.0 / n).epsilon(0.022));
  }
  // Between doublings the estimate of 16 is scaled to 24 samples: σ²/24 on average.
  double sum = 0.0;
  for (int p = 0; p < pixels; ++p) {
    HalfBuffers h;
    for (int i = 0; i < 24; ++i) h.add(uniform(static_cast<uint64_t>(p), i));
    sum += h.squared_standard_error();
  }
  CHECK(sum / pixels == Approx(1.0 / 12.0 / 24.0).epsilon(0.022));
}

TEST_CASE("half-buffers see what Sobol' points cancel, where the variance cannot") {
  // A pixel integrating x + y over its 2-D draw: variance 1/6 a sample, so plain Monte
  // Carlo's squared error at 64 samples is 1/384. Owen-scrambled Sobol' integrates a
  // linear function with error ~n^-3/2, and the halves (each a net) say so.
  double sobol = 0.0;
  const int pixels = 200;
  for (int p = 0; p < pixels; ++p) {
    HalfBuffers h;
    for (int i = 0; i < 64; ++i) {
      Sampler s(5, static_cast<uint64_t>(p), static_cast<uint32_t>(i));
      const Vec2f u = s.next_2d();
      h.add(u.x + u.y);
    }
    sobol += h.squared_standard_error();
  }
  CHECK(sobol / pixels < 1.0 / 384.0 / 20.0);
}

TEST_CASE("window mean: a clipped box average") {
  const int w = 5, h = 4;
  std::vector<double> values(w * h), out(w * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) values[y * w + x] = x + 10.0 * y;  // a plane
  }
  window_mean(values, w, h, 1, out);
  // Inside, a plane's 3×3 mean is the plane itself.
  CHECK(out[1 * w + 1] == Approx(11.0));
  CHECK(out[2 * w + 3] == Approx(23.0));
  // The corner averages (0, 0), (1, 0), (0, 1), (1, 1): (0 + 1 + 10 + 11)/4.
  CHECK(out[0] == Approx(5.5));
  // An edge pixel (2, 0) averages x = 1…3 over y = 0, 1: 2 + 5.
  CHECK(out[2] == Approx(7.0));
  // Radius 0 is the identity.
  window_mean(values, w, h, 0, out);
  CHECK(out == values);
}

TEST_CASE("relative error: relative at the image's mean, as √L elsewhere, floored") {
  const HalfBuffers at_mean = buffers_of({1.0, 3.0});  // mean 2, SE² 1
  CHECK(relative_squared_error(at_mean, 2.0, 0.05) == Approx(1.0 / 4.0));
  // Four times brighter than the image: the same absolute error counts 1/4 as much.
  CHECK(relative_squared_error(at_mean, 0.5, 0.05) == Approx(1.0 / (2.0 * 0.5)));
  // A dark pixel counts as floor · M bright: mean 0 with SE² 1 (−1 and 1).
  const HalfBuffers dark = buffers_of({-1.0, 1.0});
  CHECK(relative_squared_error(dark, 2.0, 0.25) == Approx(1.0 / (0.5 * 2.0)));
  CHECK(relative_squared_error(dark, 0.0, 0.25) == 0.0);  // a black image has no error
  CHECK(image_mean_luminance(std::vector<HalfBuffers>{at_mean, dark}) == Approx(1.0));
}

TEST_CASE("the stopping rule stops quiet windows, not their noisy neighbours") {
  // 6×3 pixels: columns 0–2 constant 1 (no error), columns 3–5 two samples of 0, then 2s.
  const int w = 6, h = 3;
  StoppingRule rule;
  rule.target = 0.01;
  rule.min_samples = 4;
  std::vector<HalfBuffers> pixels(w * h);
  std::vector<double> errors(w * h), window(w * h);
  std::vector<unsigned char> converged(w * h, 0);
  auto add = [&](int samples) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int i = 0; i < samples; ++i) {
          const int n = pixels[y * w + x].samples();
          pixels[y * w + x].add(x < 3 ? 1.0 : (n < 2 ? 0.0 : 2.0));
        }
      }
    }
  };
  add(2);
  // Below min_samples nothing stops, quiet or not (at 2 every pixel has equal halves).
  CHECK(update_converged(pixels, w, h, rule, errors, window, converged) == 0);
  add(2);
  // At 4 samples: columns 0 and 1 see only quiet pixels; column 2's window reaches the
  // noisy column 3 (halves 0 and 2 there: huge error), so it keeps going.
  CHECK(update_converged(pixels, w, h, rule, errors, window, converged) == 2 * h);
  for (int y = 0; y < h; ++y) {
    CHECK(converged[y * w + 0] == 1);
    CHECK(converged[y * w + 1] == 1);
    CHECK(converged[y * w + 2] == 0);
    CHECK(converged[y * w + 3] == 0);
  }
  // A converged pixel stays converged whatever its neighbours do next.
  add(4);
  CHECK(update_converged(pixels, w, h, rule, errors, window, converged) >= 2 * h);
  CHECK(converged[0] == 1);
}

TEST_CASE("projected error: sampling pixels fall as 1/n to the cap, stopped ones stay") {
  std::vector<HalfBuffers> pixels(3);
  for (HalfBuffers& h : pixels) {
    for (int i = 0; i < 16; ++i) h.add(1.0);
  }
  const std::vector<double> errors{0.04, 0.01, 0.0};
  const std::vector<unsigned char> converged{0, 1, 0};
  // (0.04 · 16/64 + 0.01 (stopped) + 0 · 16/64) / 3 = 0.02 / 3.
  CHECK(projected_error(pixels, errors, converged, 64) == Approx(0.02 / 3.0));
  // At or past the cap nothing falls any more: the mean of the errors themselves.
  CHECK(projected_error(pixels, errors, converged, 16) == Approx(0.05 / 3.0));
  CHECK(projected_error(pixels, errors, converged, 8) == Approx(0.05 / 3.0));
  // A pixel without an estimate yet (+infinity) leaves the projection unknown.
  const std::vector<double> unknown{std::numeric_limits<double>::infinity(), 0.01, 0.0};
  CHECK(std::isinf(projected_error(pixels, unknown, converged, 64)));
}

TEST_CASE("the stopping rule stops below the image's error at a low cap, above the target") {
  // 6×3 pixels at 4 samples: columns 0–2 quiet (1, 1, 1.04, 1.04: halves 1 and 1.04,
  // squared error 0.04²/4 = 4e-4, mean 1.02), columns 3–5 noisy (0, 0, 2, 2: halves 0
  // and 2, squared error 1, mean 1). Image mean M = 1.01, so the quiet pixels' relative
  // squared error is 4e-4 / (1.02 · 1.01) = 3.88e-4 (RMS 0.0197, above the target 0.01)
  // and the noisy ones' 1 / (1 · 1.01) = 0.990.
  const int w = 6, h = 3;
  std::vector<HalfBuffers> pixels(w * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (const double v :
           x < 3 ? std::vector{1.0, 1.0, 1.04, 1.04} : std::vector{0.0, 0.0, 2.0, 2.0})
        pixels[y * w + x].add(v);
    }
  }
  std::vector<double> errors(w * h), window(w * h);
  StoppingRule rule;
  rule.target = 0.01;
  rule.min_samples = 4;
  auto stopped = [&](int cap, double share) {
    rule.cap = cap;
    rule.cap_share = share;
    std::vector<unsigned char> converged(w * h, 0);
    update_converged(pixels, w, h, rule, errors, window, converged);
    return converged;
  };
  // No cap, or no share: the target alone, which no window meets.
  for (const unsigned char c : stopped(0, 2.0)) CHECK(c == 0);
  for (const unsigned char c : stopped(64, 0.0)) CHECK(c == 0);
  // Cap 64: the image's error there is (3.88e-4 + 0.990)/2 · 4/64 = 0.0310, twice that
  // 0.062. Columns 0 and 1 (windows of quiet pixels, 3.88e-4) stop; column 2's window
  // reaches the noisy column (3 of 9 pixels: 0.33), so it and the noisy ones go on.
  const std::vector<unsigned char> capped = stopped(64, 2.0);
  for (int y = 0; y < h; ++y) {
    CHECK(capped[y * w + 0] == 1);
    CHECK(capped[y * w + 1] == 1);
    for (int x = 2; x < w; ++x) CHECK(capped[y * w + x] == 0);
  }
}
