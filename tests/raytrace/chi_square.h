// Pearson's χ² goodness-of-fit test for the engine's samplers (after pbrt-v4's
// bsdfs_test.cpp): samples are binned, each bin's expected count is the density integrated
// over it numerically, and a p-value below the threshold says the sampler does not draw
// the density it reports. Directions are binned over (θ, φ) and integrated with dω =
// sin θ dθ dφ (smooth at the poles, where cos θ as a coordinate is not); the horizon
// θ = π/2 is a bin edge.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <vector>

#include "raytrace/math.h"

namespace walk::rt::test {

// Q(a, x) = Γ(a, x) / Γ(a), the regularized upper incomplete gamma function
// (series below a + 1, continued fraction above; Numerical Recipes §6.2).
inline double gamma_q(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double log_prefix = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > std::abs(sum) * 1e-15; ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return 1.0 - sum * std::exp(log_prefix);
  }
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return std::exp(log_prefix) * h;
}

// The p-value of observed counts against expected ones. Bins expecting fewer than
// `min_expected` are pooled (smallest first) so the χ² approximation holds; a sample in a
// bin the density says is empty fails outright (p = 0).
inline double chi_square_p_value(const std::vector<double>& observed,
                                 const std::vector<double>& expected, double min_expected = 5.0) {
  std::vector<size_t> order(expected.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return expected[a] < expected[b]; });
  double pooled_observed = 0.0, pooled_expected = 0.0, chi2 = 0.0;
  int dof = 0;
  for (const size_t i : order) {
    if (expected[i] == 0.0) {
      if (observed[i] > 0.0) return 0.0;
      continue;
    }
    if (expected[i] < min_expected) {
      pooled_observed += observed[i];
      pooled_expected += expected[i];
      continue;
    }
    if (pooled_expected > 0.0 && pooled_expected < min_expected) {
      // The pool is still too small: give it this bin too.
      pooled_observed += observed[i];
      pooled_expected += expected[i];
      continue;
    }
    const double diff = observed[i] - expected[i];
    chi2 += diff * diff / expected[i];
    ++dof;
  }
  if (pooled_expected > 0.0) {
    const double diff = pooled_observed - pooled_expected;
    chi2 += diff * diff / pooled_expected;
    ++dof;
  }
  return gamma_q(0.5 * (dof - 1), 0.5 * chi2);
}

// ∫∫ f(x, y) over [x0,x1]×[y0,y1] by composite 3-point Gauss–Legendre, n intervals a
// side. Its nodes are inside each interval: a density that jumps at a bin's edge (a
// microfacet density at the horizon) is never evaluated on the wrong side of it.
inline double gauss_2d(const std::function<double(double, double)>& f, double x0, double x1,
                       double y0, double y1, int n = 8) {
  static constexpr double kNode[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr double kWeight[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      const double x = x0 + (i + 0.5 * (1.0 + kNode[a])) * hx;
      for (int j = 0; j < n; ++j) {
        for (int b = 0; b < 3; ++b) {
          sum += kWeight[a] * kWeight[b] * f(x, y0 + (j + 0.5 * (1.0 + kNode[b])) * hy);
        }
      }
    }
  }
  return sum * hx * hy / 4.0;
}

inline Vec3f direction_at(double theta, double phi) {
  const double sin_theta = std::sin(theta);
  return {static_cast<float>(sin_theta * std::cos(phi)),
          static_cast<float>(sin_theta * std::sin(phi)), static_cast<float>(std::cos(theta))};
}

// ∫ pdf dω over θ ∈ [t0, t1], φ ∈ [p0, p1].
inline double integrate_patch(const std::function<double(const Vec3f&)>& pdf, double t0, double t1,
                              double p0, double p1, int n) {
  return gauss_2d([&](double t, double p) { return pdf(direction_at(t, p)) * std::sin(t); }, t0, t1,
                  p0, p1, n);
}

// A solid-angle density integrated over the whole sphere.
inline double integrate_sphere(const std::function<double(const Vec3f&)>& pdf, int theta_bins = 100,
                               int phi_bins = 100) {
  double total = 0.0;
  const double dt = M_PI / theta_bins, dphi = 2.0 * M_PI / phi_bins;
  for (int i = 0; i < theta_bins; ++i) {
    for (int j = 0; j < phi_bins; ++j) {
      total += integrate_patch(pdf, i * dt, (i + 1) * dt, j * dphi, (j + 1) * dphi, 2);
    }
  }
  return total;
}

// Directions binned over (θ, φ): `theta_bins` × `phi_bins` bins.
struct SphereBins {
  int theta_bins = 20, phi_bins = 40;

  int size() const { return theta_bins * phi_bins; }
  int bin_of(const Vec3f& w) const {
    const double theta = std::acos(std::clamp(double(w.z), -1.0, 1.0));
    double phi = std::atan2(double(w.y), double(w.x));
    if (phi < 0.0) phi += 2.0 * M_PI;
    const int i = std::min(static_cast<int>(theta / M_PI * theta_bins), theta_bins - 1);
    const int j = std::min(static_cast<int>(phi / (2.0 * M_PI) * phi_bins), phi_bins - 1);
    return i * phi_bins + j;
  }
  // `samples` × the density's integral over each bin.
  std::vector<double> expected(const std::function<double(const Vec3f&)>& pdf,
                               double samples) const {
    std::vector<double> counts(size());
    const double dt = M_PI / theta_bins, dphi = 2.0 * M_PI / phi_bins;
    for (int i = 0; i < theta_bins; ++i) {
      for (int j = 0; j < phi_bins; ++j) {
        counts[i * phi_bins + j] =
            samples * integrate_patch(pdf, i * dt, (i + 1) * dt, j * dphi, (j + 1) * dphi, 6);
      }
    }
    return counts;
  }
};

}  // namespace walk::rt::test
