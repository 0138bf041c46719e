#include "solver/io/gait_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/base/correlation.h"
#include "solver/base/text_table.h"
#include "solver/io/gait_cycle.h"
#include "solver/io/gait_lab_score.h"
#include "solver/io/gait_report.h"
#include "solver/model/state_machine.h"

namespace walk {

namespace {

bool down(Contact c) {
  return c != Contact::Swing;
}

// The frames [first, last) a gait lab would measure.
struct Window {
  size_t first = 0, last = 0;
  int steps = 0;
};

Window window_of(const Timeline& tl) {
  if (const std::optional<GaitCycle> cycle = steady_cycle(tl))
    return {cycle->first, cycle->last, 2};
  return {0, tl.frames.size() - 1, tl.spec.steps};
}

// Local maxima of the curve standing out by `prominence` from the lowest point on each side
// before a higher one (a cycle wraps around; a whole walk does not).
int humps(const std::vector<double>& v, double prominence, bool cyclic) {
  const int n = static_cast<int>(v.size());
  auto at = [&](int k) {
    if (cyclic) return v[static_cast<size_t>(((k % n) + n) % n)];
    return v[static_cast<size_t>(std::clamp(k, 0, n - 1))];
  };
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (!(at(i) > at(i - 1) && at(i) >= at(i + 1))) continue;
    double left = at(i), right = at(i);
    for (int k = 1; k < n && at(i - k) <= at(i); ++k) left = std::min(left, at(i - k));
    for (int k = 1; k < n && at(i + k) <= at(i); ++k) right = std::min(right, at(i + k));
    if (at(i) - std::max(left, right) >= prominence) ++count;
  }
  return count;
}

}  // namespace

CycleMeasures measure_cycle(const Timeline& tl) {
  CycleMeasures m;
  if (tl.frames.size() < 2) return m;
  const Window w = window_of(tl);
  const Params& p = tl.spec.params;
  const Frame& a = tl.frames[w.first];
  const Frame& b = tl.frames[w.last];
  const double time = b.time - a.time;
  const double advance = at(b.joints, Joint::Hip).x() - at(a.joints, Joint::Hip).x();
  const double leg = at(tl.frames.front().joints, Joint::Hip).y();  // standing
  m.cadence = 60.0 * w.steps / time;
  m.speed = advance / time;
  m.stride_per_leg = 2 * advance / w.steps / leg;
  m.froude = m.speed * m.speed / (p.gravity * leg);
  m.arms = traits(tl.spec.figure).arms;
  std::vector<double> knee, thigh, arm;
  double y_lo = 1e300, y_hi = -1e300;
  int stance = 0, both = 0;
  const size_t n = w.last - w.first;
  for (size_t i = w.first; i < w.last; ++i) {
    const Frame& f = tl.frames[i];
    const bool right_down = down(f.contact_right);
    stance += right_down;
    both += right_down && down(f.contact_left);
    knee.push_back(f.pose.right.zeta);
    thigh.push_back(f.pose.right.theta - f.pose.pitch);
    arm.push_back(f.pose.arm_right.swing);
    if (right_down && i - w.first < n * 3 / 10) {
      m.knee_stance_peak = std::max(m.knee_stance_peak, f.pose.right.zeta);
    }
    if (!right_down) m.knee_swing_peak = std::max(m.knee_swing_peak, f.pose.right.zeta);
    const double y = at(f.joints, Joint::Hip).y();
    y_lo = std::min(y_lo, y);
    y_hi = std::max(y_hi, y);
    m.trunk = std::max(m.trunk, std::abs(f.pose.pitch));
  }
  m.stance = static_cast<double>(stance) / static_cast<double>(n);
  m.double_support = static_cast<double>(both) / static_cast<double>(n);
  // Humps a gait cycle: the window is one cycle (natural) or steps/2 of them (the seed's
  // alternating figures; a cycle is one step for the phase-1 monster).
  const bool cycle = tl.spec.gait == Gait::Natural;
  const double cycles = cycle ? 1.0 : traits(tl.spec.figure).alternates ? w.steps / 2.0 : w.steps;
  m.knee_humps =
      static_cast<int>(std::lround(humps(knee, radians(3), cycle) / std::max(cycles, 1.0)));
  m.thigh_max = *std::max_element(thigh.begin(), thigh.end());
  m.thigh_min = *std::min_element(thigh.begin(), thigh.end());
  m.pelvis = y_hi - y_lo;
  if (m.arms) {
    m.arm_range =
        *std::max_element(arm.begin(), arm.end()) - *std::min_element(arm.begin(), arm.end());
    m.arm_thigh = correlation(arm, thigh);
  }
  return m;
}

namespace {

// Adult walking at its preferred speed: the ranges of issue 12's table. Their centres agree
// with [P] Perry & Burnfield, Gait Analysis, 2nd ed. (2010), ch. 1 (cadence ≈ 113 steps/min,
// 1.37 m/s, stance 60 %, swing 40 %, double support ≈ 20 %), ch. 9 (knee: ≈ 15–20° in
// loading response, ≈ 60° in swing) and ch. 10 (hip: ≈ 30° flexion, ≈ 10° extension); with
// [W] Winter, Biomechanics and Motor Control of Human Movement, 4th ed. (2009), ch. 1
// (speed 1.3–1.4 m/s); [A] Alexander, Science 308:58 (2005) (Froude ≈ 0.25) and [SIE]
// Saunders, Inman & Eberhart, J. Bone Joint Surg. 35-A:543 (1953) (the pelvis rises and
// falls ≈ 5 cm). The ranges themselves are the issue's; no published table at hand gives
// each one to cite by page.
struct Norm {
  const char* quantity;
  double lo, hi;      // in the unit shown
  const char* range;  // as shown
  const char* source;
};

struct Line {
  Norm norm;
  double seed, natural;  // in the unit shown
  const char* format;    // fmt pattern of a value
};

std::string verdict(const Norm& n, double seed, double natural, bool has_natural) {
  auto in = [&](double v) { return v >= n.lo && v <= n.hi; };
  if (!has_natural) return in(seed) ? "seed within" : "seed outside";
  if (in(natural)) return in(seed) ? "both within" : "natural within; the seed's is not";
  return in(seed) ? "seed within; natural outside" : "natural outside";
}

}  // namespace

std::string format_gait_comparison(const Timeline& seed, const std::optional<Timeline>& natural,
                                   const std::string& why) {
  const CycleMeasures s = measure_cycle(seed);
  const CycleMeasures n = natural ? measure_cycle(*natural) : CycleMeasures{};
  const bool has = natural.has_value();
  std::string out = "Gait report: " + std::string(figure_name(seed.spec.figure)) +
                    ", the seed's walk (" + std::to_string(seed.spec.steps) +
                    (seed.spec.steps == 1 ? " step" : " steps") + ", measured over the walk)";
  out += has ? " and the natural walk (" + std::to_string(natural->spec.steps) +
                   " steps, measured over its first steady cycle)\n\n"
             : "\n  natural walk: " + why + "\n\n";
  const double d = degrees(1.0);
  std::vector<Line> lines = {
      {{"cadence (steps/min)", 100, 125, "100 … 125", "[P]"}, s.cadence, n.cadence, "{:.1f}"},
      {{"speed (m/s)", 1.1, 1.5, "1.1 … 1.5", "[P, W]"}, s.speed, n.speed, "{:.3f}"},
      {{"stride / leg length", 1.3, 1.7, "1.3 … 1.7", "[P]"},
       s.stride_per_leg,
       n.stride_per_leg,
       "{:.2f}"},
      {{"Froude number v²/(g·l)", 0.15, 0.35, "0.15 … 0.35", "[A]"}, s.froude, n.froude, "{:.3f}"},
      {{"stance (% of cycle)", 57, 63, "57 … 63", "[P]"}, 100 * s.stance, 100 * n.stance, "{:.1f}"},
      {{"swing (% of cycle)", 37, 43, "37 … 43", "[P]"},
       100 * (1 - s.stance),
       100 * (1 - n.stance),
       "{:.1f}"},
      {{"double support (%)", 15, 25, "15 … 25", "[P]"},
       100 * s.double_support,
       100 * n.double_support,
       "{:.1f}"},
      {{"knee humps a cycle", 2, 2, "2", "[P]"},
       static_cast<double>(s.knee_humps),
       static_cast<double>(n.knee_humps),
       "{:.0f}"},
      {{"knee peak in stance (°)", 10, 25, "10 … 25", "[P]"},
       d * s.knee_stance_peak,
       d * n.knee_stance_peak,
       "{:.1f}"},
      {{"knee peak in swing (°)", 55, 70, "55 … 70", "[P]"},
       d * s.knee_swing_peak,
       d * n.knee_swing_peak,
       "{:.1f}"},
      {{"hip flexion peak (°)", 20, 35, "+20 … +35", "[P]"},
       d * s.thigh_max,
       d * n.thigh_max,
       "{:+.1f}"},
      {{"hip extension peak (°)", -20, -5, "−20 … −5", "[P]"},
       d * s.thigh_min,
       d * n.thigh_min,
       "{:+.1f}"},
      {{"pelvis up and down (cm)", 2.5, 5.5, "2.5 … 5.5", "[SIE]"},
       100 * s.pelvis,
       100 * n.pelvis,
       "{:.1f}"},
      {{"trunk from vertical (°)", 0, 5, "within ±5", "[P]"}, d * s.trunk, d * n.trunk, "{:.1f}"},
  };
  if (s.arms) {
    lines.push_back({{"arm swing, peak to peak (°)", 20, 50, "20 … 50", "[P]"},
                     d * s.arm_range,
                     d * n.arm_range,
                     "{:.1f}"});
    lines.push_back({{"arm vs same-side thigh (r)", -1, -0.8, "< −0.8", "[P]"},
                     s.arm_thigh,
                     n.arm_thigh,
                     "{:+.2f}"});
  }
  std::vector<std::vector<std::string>> rows = {
      {"quantity", "seed", "natural", "adult walking", "verdict"}};
  for (const Line& l : lines) {
    rows.push_back({l.norm.quantity, fmt::format(fmt::runtime(l.format), l.seed),
                    has ? fmt::format(fmt::runtime(l.format), l.natural) : "—",
                    std::string(l.norm.range) + " " + l.norm.source,
                    verdict(l.norm, l.seed, l.natural, has)});
  }
  out += text_table(rows);
  out +=
      "\nSources: [P] Perry & Burnfield, Gait Analysis, 2nd ed., 2010 (ch. 1, 9, 10). [W] Winter,\n"
      "Biomechanics and Motor Control of Human Movement, 4th ed., 2009 (ch. 1). [A] Alexander,\n"
      "Science 308:58, 2005. [SIE] Saunders, Inman & Eberhart, J. Bone Joint Surg. 35-A:543,\n"
      "1953. The ranges are issue 12's; their centres agree with these sources, which we could\n"
      "not cite table by table.\n";
  return out;
}

namespace {
// The natural walk a report measures: the spec's, exact, over at least 6 steps (a steady
// cycle and its neighbours).
WalkSpec natural_walk_of(const WalkSpec& spec) {
  WalkSpec natural = spec;
  natural.gait = Gait::Natural;
  natural.ik = IkMode::Exact;
  natural.steps = std::max(spec.steps, 6);
  return natural;
}

// The gait lab's scores of a natural walk (empty when it has no steady cycle to score).
std::string gait_lab_section(const Timeline& natural) {
  const auto score = score_gait(natural, schwartz2008_norms());
  return score ? format_gait_lab(natural, *score, schwartz2008_norms()) + "\n" : std::string();
}
}  // namespace

std::string compare_gaits(const WalkSpec& spec) {
  WalkSpec seed_spec = spec;
  seed_spec.gait = Gait::Seed;
  std::optional<Timeline> seed;
  try {
    seed = solve_walk(seed_spec);
  } catch (const InputError& e) {
    // A natural walk is reported on its own when the seed's walk with its parameters (a
    // finer dt, a longer stride) is refused; a seed walk's refusal is the walk's own.
    if (spec.gait != Gait::Natural) throw;
    return "Gait report: " + std::string(figure_name(spec.figure)) +
           ", the natural walk; no comparison with the seed's walk, which these parameters "
           "do not let walk:\n  " +
           e.what() + "\n\n" + gait_lab_section(solve_walk(natural_walk_of(spec)));
  }
  std::optional<Timeline> natural;
  std::string why;
  if (!traits(spec.figure).left_knee) {
    why = "none: the phase-1 monster has one knee (--gait natural needs two)";
  } else {
    try {
      natural = solve_walk(natural_walk_of(spec));
    } catch (const InputError& e) {
      why = std::string("refused: ") + e.what();
    }
  }
  std::string out = format_gait_comparison(*seed, natural, why) + "\n";
  // A natural walk's report scores it as a gait lab does; the seed's report stays as it was.
  if (spec.gait == Gait::Natural && natural) out += gait_lab_section(*natural);
  return out + format_gait_report(*seed, measure_gait(*seed));
}

}  // namespace walk
