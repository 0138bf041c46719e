#include "solver/model/natural_timing.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/base/input_error.h"

namespace walk {

NaturalTiming natural_timing(const Params& p, double leg) {
  NaturalTiming t;
  t.leg = leg;
  t.froude = p.froude;
  if (p.speed > 0) {
    // A speed picks the Froude number; it must still be a walk the model allows.
    t.froude = p.speed * p.speed / (p.gravity * leg);
    const ParamSpec& fr = *find_param("froude");
    if (t.froude < fr.lo || t.froude > fr.hi) {
      throw InputError("speed = " + format_number(p.speed, 4) +
                       " m/s is a Froude number v^2/(g l) = " + format_number(t.froude, 3) +
                       " for a hip height l = " + format_number(leg, 4) + " m; allowed froude " +
                       range_text(fr) + ", so speed in [" +
                       format_number(std::sqrt(fr.lo * p.gravity * leg), 3) + ", " +
                       format_number(std::sqrt(fr.hi * p.gravity * leg), 3) + "] m/s");
    }
  }
  t.speed = std::sqrt(t.froude * p.gravity * leg);  // eq. (N1)
  t.stride = 2.3 * leg * std::pow(t.froude, 0.3);   // eq. (N2)
  t.step = t.stride / 2;
  t.step_time = t.step / t.speed;
  t.duty = p.duty;
  return t;
}

namespace {

// ∫ f over [a, b] by the midpoint rule on n panels (never at the ends, where the start and
// the stop make the integrand's parts 0/0).
template <class F>
double midpoint(const F& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += f(a + (i + 0.5) * h);
  return sum * h;
}

}  // namespace

std::vector<double> hip_positions(const std::function<double(double)>& height, double end,
                                  double ramp, const NaturalTiming& timing, double gravity,
                                  double dt, int max_frames) {
  const double S = timing.step;
  // The steady walk: ẋ² = V² − 2g(y − ȳ) (eq. N5) over a step of the periodic y(x).
  constexpr int kPanels = 400;
  const double mean_y = midpoint(height, 0.0, S, kPanels) / S;
  auto steady = [&](double V, double x) {
    // Never below a tenth of V: a figure so slow it would stall at the top is still walked.
    return std::sqrt(std::max(V * V - 2 * gravity * (height(x) - mean_y), 0.01 * V * V));
  };
  auto step_time = [&](double V) {
    return midpoint([&](double x) { return 1.0 / steady(V, x); }, 0.0, S, kPanels);
  };
  // V so that a steady step takes T = S/v: bisection, the step time falls as V grows.
  double lo = 1e-3 * timing.speed, hi = 10 * timing.speed;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (step_time(mid) > timing.step_time ? lo : hi) = mid;
  }
  const double V = 0.5 * (lo + hi);

  // Start and stop: ẋ² scales by q = z(2 − z), z = distance from the end / ramp (≤ 1), so
  // ẋ ∝ √distance near either end, as for a body that falls from rest.
  auto speed = [&](double x) {
    const double zs = std::min(x / ramp, 1.0), ze = std::min((end - x) / ramp, 1.0);
    return steady(V, x) * std::sqrt(std::max(zs * (2 - zs) * ze * (2 - ze), 0.0));
  };
  // t(x) as a table. Near each end x = m·w² (m = the ramp, or half the walk), so that
  // dt = dx/ẋ stays finite; uniform in between.
  const double m = std::min(ramp, end / 2);
  const int per_piece = std::clamp(static_cast<int>(2000 * end / S), 2000, 2000000);
  std::vector<double> xs{0.0}, ts{0.0};
  auto add = [&](double x, double dt_piece) {
    xs.push_back(x);
    ts.push_back(ts.back() + dt_piece);
  };
  const int n_ramp = 2000;
  for (int i = 0; i < n_ramp; ++i) {  // x = m·w², dx = 2m·w dw
    const double w0 = static_cast<double>(i) / n_ramp, w1 = static_cast<double>(i + 1) / n_ramp;
    const double w = 0.5 * (w0 + w1);
    add(m * w1 * w1, 2 * m * w / speed(m * w * w) * (w1 - w0));
  }
  if (end - 2 * m > 0) {
    for (int i = 0; i < per_piece; ++i) {
      const double x0 = m + (end - 2 * m) * i / per_piece;
      const double x1 = m + (end - 2 * m) * (i + 1) / per_piece;
      add(x1, (x1 - x0) / speed(0.5 * (x0 + x1)));
    }
  }
  for (int i = n_ramp - 1; i >= 0; --i) {  // mirrored: end − x = m·w²
    const double w0 = static_cast<double>(i) / n_ramp, w1 = static_cast<double>(i + 1) / n_ramp;
    const double w = 0.5 * (w0 + w1);
    add(end - m * w0 * w0, 2 * m * w / speed(end - m * w * w) * (w1 - w0));
  }
  const double total = ts.back();
  const double frames = std::floor(total / dt) + 2;
  if (frames > max_frames) {
    throw InputError("the walk would have " + format_number(frames, 6) + " frames, more than the " +
                     std::to_string(max_frames) +
                     " a walk may have (its time / dt); use fewer --steps or a larger dt");
  }
  std::vector<double> positions;
  positions.reserve(static_cast<size_t>(frames));
  size_t k = 0;
  for (int i = 0;; ++i) {
    const double t = i * dt;
    if (t >= total - 1e-9 * dt) break;
    while (k + 1 < ts.size() && ts[k + 1] <= t) ++k;
    const double u = (t - ts[k]) / (ts[k + 1] - ts[k]);
    positions.push_back(xs[k] + u * (xs[k + 1] - xs[k]));
  }
  positions.push_back(end);
  return positions;
}

}  // namespace walk
