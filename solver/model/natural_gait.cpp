#include "solver/model/natural_gait.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "solver/base/input_error.h"
#include "solver/model/arm_swing.h"
#include "solver/model/easing.h"
#include "solver/model/ground.h"
#include "solver/model/ik.h"
#include "solver/model/natural_timing.h"
#include "solver/model/pose.h"
#include "solver/model/two_link_ik.h"

namespace walk {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The first foot leaves the ground this far (× S) into the hip's travel; the closing foot
// lands this far before the end, and lifts off no later than kClosingLiftOff before it.
constexpr double kFirstLiftOff = 0.15;
constexpr double kClosingLanding = 0.02;
constexpr double kClosingLiftOff = 0.2;
// The lift peaks at this share of the swing (the knee's swing peak comes early, at about
// 70 % of the cycle).
constexpr double kLiftPeak = 0.35;
// Perry's loading response: the knee bends to about 18° by 15 % of the cycle and is back
// near straight by 30 %; the heel rises at about 31 %.
constexpr double kLoadingKnee = radians(18);
constexpr double kLoadingEnd = 0.3;
constexpr double kHeelOff = 0.31;
// The fewest frames a swing may take: fewer would skip the foot's flight (a coarse dt).
constexpr int kMinSwingFrames = 8;

// The natural gait's messages print angles to 0.01°.
std::string deg(double radians_value) {
  return format_degrees(degrees(radians_value), 2, TinyAngles::RoundedToZero);
}

// A foot's time on the ground: its flat ankle at x = `at`, from the hip's x = `from`
// (landing; −∞ for the first stance) to `until` (toe-off; +∞ for the last). A stance that
// began with a heel strike (or the first stance of the left foot, which the right leaves
// first) carries the body until the other foot's heel strike at `next_strike`: it is the
// leading stance, whose leg sets the hip's height (eq. N4). After that the foot trails.
struct Stance {
  double at = 0.0;
  double from = -kInfinity, until = kInfinity;
  bool heel_strike = false;  // landed on the heel (every step but the closing one)
  bool leading = false;
  double next_strike = kInfinity;
  // How the leading leg hands over at next_strike: the foot's pitch and the knee then.
  double end_pitch = 0.0, end_knee = kStanceKnee;
};

// One foot's flight (eq. N7), with the hip's x at toe-off and at landing.
struct Swing {
  Side leg = Side::Right;
  double lift_off = 0.0, land = 0.0;
  Vec2 start = Vec2::Zero(), start_slope = Vec2::Zero();  // the ankle at toe-off, d/du there
  double start_pitch = 0.0, start_pitch_slope = 0.0;
  Vec2 end = Vec2::Zero();  // the ankle at landing
  double end_pitch = 0.0;
  double lift = 0.0;  // H
};

struct FootState {
  Vec2 ankle = Vec2::Zero();
  double pitch = 0.0;
  Contact contact = Contact::Flat;
};

struct Plan {
  const Params& p;
  NaturalTiming timing;
  FootShape foot;
  double end = 0.0;  // the hip's x at the end, standing
  std::vector<Swing> swings;
  std::vector<Stance> stances[2];  // by side, in order
  // The leading stances by `from` (the right foot's before the left's where equal): the
  // hip's height asks for one at every x, so it is a search, not a scan.
  std::vector<const Stance*> leading;
};

const std::vector<Stance>& stances_of(const Plan& plan, Side side) {
  return plan.stances[side == Side::Right ? 0 : 1];
}
std::vector<Stance>& stances_of(Plan& plan, Side side) {
  return plan.stances[side == Side::Right ? 0 : 1];
}

// eq. (N6), the heel rocker: the heel on the ground behind the flat ankle, the foot pitched
// from kHeelStrikePitch at landing down to flat.
Vec2 heel_rocker_ankle(const Plan& plan, const Stance& st, double pitch) {
  const FootShape& f = plan.foot;
  // The ankle is the heel less the ankle-to-heel arm of pose.h's foot (heel_point).
  return Vec2(st.at - f.heel, 0.0) - heel_point(f, Vec2::Zero(), pitch);
}

// eq. (N6), the toe rocker: the toe on the ground ahead of the flat ankle, heel up.
Vec2 toe_rocker_ankle(const Plan& plan, const Stance& st, double pitch) {
  const FootShape& f = plan.foot;
  return Vec2(st.at + f.toe, 0.0) - toe_point(f, Vec2::Zero(), pitch);
}

[[noreturn]] void refuse_reach(const Plan& plan, double x, const char* what) {
  throw InputError(std::string("no natural walk: the ") + what +
                   " cannot reach its foot with the hip at x = " + format_metres(x) +
                   " (step S = " + format_metres(plan.timing.step) +
                   "); make froude or duty smaller, or foot_length shorter");
}

// The leading leg, at the hip's x (eq. N6): its foot rolls on the heel for kHeelRocker of
// the cycle, stands flat, and from heel-off (kHeelOff) turns on its toe to end_pitch at
// the other foot's heel strike; its knee bends to kLoadingKnee and straightens to
// kStanceKnee in the first kLoadingEnd of the cycle (Perry's loading response), then
// moves to end_knee with the foot.
struct LeadingLeg {
  FootState foot;
  double knee = kStanceKnee;
};
LeadingLeg leading_leg(const Plan& plan, const Stance& st, double x) {
  const double S = plan.timing.step;
  LeadingLeg leg;
  if (st.heel_strike) {
    const double c = (x - st.from) / (2 * S);  // share of the cycle since heel strike
    if (c < kLoadingEnd) {
      const double bump = std::sin(kPi * c / kLoadingEnd);
      leg.knee = kStanceKnee + (kLoadingKnee - kStanceKnee) * bump * bump;
    }
    if (c < kHeelRocker) {
      const double pitch = kHeelStrikePitch * (1 - smoothstep(c / kHeelRocker));
      leg.foot = {heel_rocker_ankle(plan, st, pitch), pitch, Contact::Heel};
      return leg;
    }
  }
  const double heel_off = st.at + (2 * kHeelOff - 0.5) * S;
  if (x <= heel_off || !std::isfinite(st.next_strike)) {
    leg.foot = {Vec2(st.at, plan.foot.ankle_height), 0.0, Contact::Flat};
    return leg;
  }
  const double u = smoothstep((x - heel_off) / (st.next_strike - heel_off));
  leg.knee = kStanceKnee + (st.end_knee - kStanceKnee) * u;
  const double pitch = st.end_pitch * u;
  leg.foot = {toe_rocker_ankle(plan, st, pitch), pitch, pitch < 0 ? Contact::Toe : Contact::Flat};
  return leg;
}

// The leading stance at the hip's x: the last one to begin at or before x (the first of
// those that begin there).
const Stance& leading_stance(const Plan& plan, double x) {
  auto after = std::upper_bound(plan.leading.begin(), plan.leading.end(), x,
                                [](double at, const Stance* st) { return at < st->from; });
  // The left foot's first stance leads from the start (from = −∞), so `after` is past it.
  const double from = (*std::prev(after))->from;
  return **std::lower_bound(plan.leading.begin(), after, from,
                            [](const Stance* st, double at) { return st->from < at; });
}

// The hip's height over a leg whose ankle is at `ankle` with the knee at `knee`, the hip at
// x: the inverted pendulum's arc, y = y_ankle + √((2L cos(ζ/2))² − (x − x_ankle)²).
double height_over(const Plan& plan, const Vec2& ankle, double knee, double x, const char* what) {
  const double reach = 2 * plan.p.L * std::cos(knee / 2);
  const double dx = x - ankle.x();
  if (std::abs(dx) >= reach) refuse_reach(plan, x, what);
  return ankle.y() + std::sqrt(reach * reach - dx * dx);
}

// eq. (N4): the hip's height, set by the leading leg.
double hip_height(const Plan& plan, double x) {
  const Stance& st = leading_stance(plan, x);
  const LeadingLeg leg = leading_leg(plan, st, x);
  return height_over(plan, leg.foot.ankle, leg.knee, x, "leading leg");
}
Vec2 hip_at(const Plan& plan, double x) {
  return {x, hip_height(plan, x)};
}

// The knee a trailing leg keeps: kStanceKnee at the other foot's heel strike, bending to
// kToeOffKnee by toe-off (pre-swing).
double trailing_knee(const Stance& st, double x) {
  if (!std::isfinite(st.until) || !(st.next_strike < st.until)) return kStanceKnee;
  const double u = (x - st.next_strike) / (st.until - st.next_strike);
  return kStanceKnee + (kToeOffKnee - kStanceKnee) * smoothstep(u);
}

// The foot pitch (≤ 0, heel up) that puts the ankle `reach` from the hip, turning about
// the toe: the law of cosines in the triangle hip–toe–ankle. 0 when the flat foot is
// already within reach.
double toe_rocker_pitch(const Plan& plan, const Stance& st, const Vec2& hip, double reach) {
  const FootShape& f = plan.foot;
  if ((hip - Vec2(st.at, f.ankle_height)).norm() <= reach * (1 + 1e-12)) return 0.0;
  const Vec2 toe(st.at + f.toe, 0.0);
  const Vec2 arm(-f.toe, f.ankle_height);  // toe → ankle, foot flat
  const double rho = arm.norm();
  const double d = (hip - toe).norm();
  const double cos_delta = (d * d + rho * rho - reach * reach) / (2 * d * rho);
  if (cos_delta < -1 || cos_delta > 1) refuse_reach(plan, hip.x(), "trailing leg");
  const double gamma = std::atan2(hip.y() - toe.y(), hip.x() - toe.x()) + std::acos(cos_delta);
  return std::min(0.0, gamma - std::atan2(arm.y(), arm.x()));
}

// eq. (N6): a foot on the ground with the hip at x. A leading foot as leading_leg() says;
// a trailing one stays flat while its leg reaches the flat ankle with the knee bent at
// least trailing_knee(), else turns on its toe until it does.
FootState stance_foot(const Plan& plan, const Stance& st, double x) {
  if (st.leading && x < st.next_strike) return leading_leg(plan, st, x).foot;
  const double reach = 2 * plan.p.L * std::cos(trailing_knee(st, x) / 2);
  const double pitch = toe_rocker_pitch(plan, st, hip_at(plan, x), reach);
  if (pitch == 0.0) return {Vec2(st.at, plan.foot.ankle_height), 0.0, Contact::Flat};
  return {toe_rocker_ankle(plan, st, pitch), pitch, Contact::Toe};
}

// eq. (N7): the swing ankle at u ∈ [0, 1] of its flight: a cubic Hermite from toe-off
// (leaving as the toe rocker left it) to landing (at rest), lifted by H·sin²(π·u^k), k
// putting the lift's peak at kLiftPeak.
FootState swing_foot(const Swing& sw, double u) {
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u;
  const double k = std::log(0.5) / std::log(kLiftPeak);
  const double bump = std::sin(kPi * std::pow(u, k));
  Vec2 ankle = h00 * sw.start + h10 * sw.start_slope + h01 * sw.end;  // lands at rest
  ankle.y() += sw.lift * bump * bump;
  const double pitch = h00 * sw.start_pitch + h10 * sw.start_pitch_slope + h01 * sw.end_pitch;
  return {ankle, pitch, Contact::Swing};
}

// A swinging foot turns about its ankle just enough that neither its toe (just after
// toe-off, still rolling) nor its heel (just before heel strike) dips below the ground;
// with the ankle itself too low for both, the ground check refuses the walk.
double clear_the_ground(const FootShape& foot, const Vec2& ankle, double pitch) {
  // toe_y = a_y + R sin(φ − δ), R = |(toe, −h)|, δ = atan2(h, toe): ≥ 0 needs φ ≥ δ − asin(a_y/R).
  const double rt = std::hypot(foot.toe, foot.ankle_height);
  const double rh = std::hypot(foot.heel, foot.ankle_height);
  if (ankle.y() < rt && toe_point(foot, ankle, pitch).y() < 0) {
    pitch = std::atan2(foot.ankle_height, foot.toe) - std::asin(ankle.y() / rt);
  }
  // heel_y = a_y − R′ sin(φ + δ′), δ′ = atan2(h, heel): ≥ 0 needs φ ≤ asin(a_y/R′) − δ′.
  if (ankle.y() < rh && heel_point(foot, ankle, pitch).y() < 0) {
    pitch = std::asin(ankle.y() / rh) - std::atan2(foot.ankle_height, foot.heel);
  }
  return pitch;
}

double swing_u(const Swing& sw, double x) {
  return (x - sw.lift_off) / (sw.land - sw.lift_off);
}

// The knee the two-link leg needs to put its end at `ankle` from `hip` (law of cosines).
double knee_for(double L, const Vec2& hip, const Vec2& ankle) {
  const double r = std::min((ankle - hip).norm(), 2 * L);
  return 2 * std::acos(r / (2 * L));
}

// H of eq. (N7): the lift whose swing bends the knee to knee_swing at its peak (the peak
// grows with H: the higher the ankle, the closer to the hip).
double swing_lift(const Plan& plan, Swing sw) {
  const double L = plan.p.L;
  auto peak = [&](double lift) {
    sw.lift = lift;
    double knee = 0.0;
    for (int i = 1; i < 200; ++i) {
      const double u = i / 200.0;
      const double x = sw.lift_off + u * (sw.land - sw.lift_off);
      knee = std::max(knee, knee_for(L, hip_at(plan, x), swing_foot(sw, u).ankle));
    }
    return knee;
  };
  // A negative H lowers the flight instead (the ground check refuses a toe that scuffs).
  double lo = -L / 2, hi = L;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (peak(mid) < plan.p.knee_swing ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const Stance* stance_at(const Plan& plan, Side side, double x) {
  for (const Stance& st : stances_of(plan, side)) {
    if (x >= st.from && x <= st.until) return &st;
  }
  return nullptr;
}

FootState foot_at(const Plan& plan, Side side, double x) {
  if (const Stance* st = stance_at(plan, side, x)) return stance_foot(plan, *st, x);
  for (const Swing& sw : plan.swings) {
    if (sw.leg != side || x <= sw.lift_off || x >= sw.land) continue;
    // Late in the swing the leg is nearly straight and the hip still behind the landing:
    // where the path runs beyond the leg at kStanceKnee, the ankle swings on that circle
    // about the hip (a pendulum's end) and meets the path again at landing.
    FootState foot = swing_foot(sw, swing_u(sw, x));
    const Vec2 hip = hip_at(plan, x);
    const double reach = 2 * plan.p.L * std::cos(kStanceKnee / 2);
    if ((foot.ankle - hip).norm() > reach) {
      foot.ankle = hip + reach * (foot.ankle - hip).normalized();
    }
    foot.pitch = clear_the_ground(plan.foot, foot.ankle, foot.pitch);
    return foot;
  }
  return {};  // not reached: every x of the walk is in a stance or a swing of each foot
}

// The footholds and the timing of every step (eq. N3), and how each leading leg hands the
// body over to the next: all the hip's height needs (eq. N4). The swings' paths come after
// (plan_swings), once the walk's frames are known to fit.
Plan make_plan(const WalkSpec& spec) {
  const Params& p = spec.params;
  Plan plan{p, natural_timing(p, standing_hip_height(p)), foot_shape(p), 0.0, {}, {}, {}};
  const double S = plan.timing.step;
  const double beta = plan.timing.duty;
  const int K = spec.steps;
  plan.end = (K - 1) * S;

  // Swings alternate from the right. Swing j lands with the hip half-way, at (j + ½)·S, on
  // (j + 1)·S, except the closing one, which sets its foot beside the other at (K − 1)·S.
  for (Side side : {Side::Right, Side::Left}) stances_of(plan, side).push_back(Stance{});
  stances_of(plan, Side::Left).front().leading = true;  // the right foot leaves first
  for (int j = 0; j < K; ++j) {
    const Side leg = j % 2 == 0 ? Side::Right : Side::Left;
    const bool closing = j == K - 1;
    Stance& leaving = stances_of(plan, leg).back();
    Swing sw;
    sw.leg = leg;
    const double toe_off = leaving.at + (2 * beta - 0.5) * S;  // eq. (N3)
    sw.lift_off = j == 0 ? kFirstLiftOff * S : toe_off;
    if (closing && j > 0) sw.lift_off = std::min(toe_off, plan.end - kClosingLiftOff * S);
    sw.land = closing ? plan.end - kClosingLanding * S : (j + 0.5) * S;
    leaving.until = sw.lift_off;
    Stance landed;
    landed.at = closing ? plan.end : (j + 1) * S;
    landed.from = sw.land;
    landed.heel_strike = !closing;
    landed.leading = !closing;
    sw.end_pitch = landed.heel_strike ? kHeelStrikePitch : 0.0;
    sw.end = landed.heel_strike ? heel_rocker_ankle(plan, landed, kHeelStrikePitch)
                                : Vec2(landed.at, plan.foot.ankle_height);
    stances_of(plan, leg).push_back(landed);
    plan.swings.push_back(sw);
  }
  // Each stance's next heel strike of the other foot: where a leading leg hands over, and
  // where a trailing one begins its pre-swing. At the hand-over both legs hold the hip: the
  // new one at kStanceKnee on its heel, the old one turned on its toe (or flat) to reach it.
  for (Side side : {Side::Right, Side::Left}) {
    for (Stance& st : stances_of(plan, side)) {
      for (const Swing& sw : plan.swings) {
        if (sw.leg != side && sw.land > st.from && sw.land < plan.end - kClosingLanding * S) {
          st.next_strike = sw.land;
          break;
        }
      }
      if (!st.leading || !std::isfinite(st.next_strike)) continue;
      const Stance* next = nullptr;
      for (const Stance& o : stances_of(plan, other(side))) {
        if (o.from == st.next_strike) next = &o;
      }
      const Vec2 hip(st.next_strike,
                     height_over(plan, heel_rocker_ankle(plan, *next, kHeelStrikePitch),
                                 kStanceKnee, st.next_strike, "leading leg"));
      const double reach = 2 * p.L * std::cos(kStanceKnee / 2);
      st.end_pitch = toe_rocker_pitch(plan, st, hip, reach);
      st.end_knee =
          st.end_pitch < 0 ? kStanceKnee : knee_for(p.L, hip, Vec2(st.at, plan.foot.ankle_height));
    }
  }
  return plan;
}

// The plan's leading stances by `from`, for leading_stance (the plan no longer moves).
void index_leading_stances(Plan& plan) {
  plan.leading.clear();
  for (Side side : {Side::Right, Side::Left}) {
    for (const Stance& st : stances_of(plan, side)) {
      if (st.leading) plan.leading.push_back(&st);
    }
  }
  std::stable_sort(plan.leading.begin(), plan.leading.end(),
                   [](const Stance* a, const Stance* b) { return a->from < b->from; });
}

// Each swing's path (eq. N7): leaving as its foot's toe rocker left it, lifted by H.
void plan_swings(Plan& plan) {
  for (Swing& sw : plan.swings) {
    // Leaving as the toe rocker leaves (the slope per unit u of the flight, by a difference).
    const Stance& leaving = *stance_at(plan, sw.leg, sw.lift_off);
    const double span = sw.land - sw.lift_off;
    const double h = 1e-6 * span;
    const FootState a = stance_foot(plan, leaving, sw.lift_off);
    const FootState b = stance_foot(plan, leaving, sw.lift_off - h);
    sw.start = a.ankle;
    sw.start_pitch = a.pitch;
    sw.start_slope = (a.ankle - b.ankle) / h * span;
    sw.start_pitch_slope = (a.pitch - b.pitch) / h * span;
    sw.lift = swing_lift(plan, sw);
  }
}

LegAngles& leg_of_pose(PoseAngles& pose, Side side) {
  return side == Side::Right ? pose.right : pose.left;
}

const char* equation_of(Contact contact) {
  switch (contact) {
    case Contact::Swing:
      return "eq. (N7)";
    case Contact::Heel:
    case Contact::Toe:
      return "eq. (N6)";
    case Contact::Flat:
      break;
  }
  return "eq. (N8)";
}

}  // namespace

double standing_hip_height(const Params& p) {
  return p.ankle_height + 2 * p.L * std::cos(kStanceKnee / 2);
}

void validate_natural_walk(const WalkSpec& spec) {
  validate_ranges(spec.params, spec.figure);
  const Params& p = spec.params;
  if (!traits(spec.figure).left_knee) {
    std::vector<std::string> kneed;  // the figures the natural gait can walk
    for (const FigureTraits& figure : kFigureTraits) {
      if (figure.left_knee) kneed.emplace_back(figure.name);
    }
    throw InputError("--gait natural needs a knee in each leg: use --figure " +
                     spoken_list(kneed, "or") + " (the phase-1 monster drags a straight left leg)");
  }
  if (spec.ik != IkMode::Exact) {
    throw InputError(
        "--gait natural solves its feet exactly (a planted foot must not slide): use --ik exact");
  }
  if (spec.steps < 2 || spec.steps > kMaxSteps) {
    throw InputError(
        "--steps = " + std::to_string(spec.steps) +
        " is out of range for --gait natural; allowed [2, " + std::to_string(kMaxSteps) +
        "] (a natural walk starts and stops standing: a first step and a closing one)");
  }
  if (p.foot_length > p.L) {
    throw InputError("foot_length = " + format_metres(p.foot_length) +
                     " is out of range; allowed (0, L = " + format_metres(p.L) + "]");
  }
  if (p.ankle_height > p.L / 2) {
    throw InputError("ankle_height = " + format_metres(p.ankle_height) +
                     " is out of range; allowed (0, L/2 = " + format_metres(p.L / 2) + "]");
  }
  const double knee = std::max(p.knee_swing, kToeOffKnee);
  if (knee > p.zeta_max) {
    throw InputError("zeta_max = " + deg(p.zeta_max) +
                     " is less than the natural gait's knee peak " + deg(knee) +
                     " (knee_swing, or 35° at toe-off); use zeta_max >= " + deg(knee) +
                     " or a smaller knee_swing");
  }
  // A given speed must be a walk (natural_timing refuses it otherwise), and the frames must
  // see each swing: at least kMinSwingFrames of them.
  const NaturalTiming t = natural_timing(p, standing_hip_height(p));
  const double swing = (1 - t.duty) * 2 * t.step_time;
  if (p.dt > swing / kMinSwingFrames) {
    throw InputError(
        "dt = " + format_number(p.dt, 4) + " s is too coarse for --gait natural: a swing takes " +
        format_number(swing, 3) + " s and needs at least " + std::to_string(kMinSwingFrames) +
        " frames; use dt <= " + format_number(swing / kMinSwingFrames, 3) + " s");
  }
}

Timeline solve_natural_walk(const WalkSpec& spec) {
  validate_natural_walk(spec);
  const Params& p = spec.params;
  Plan plan = make_plan(spec);
  index_leading_stances(plan);
  // The frames first: a walk too long for kMaxFrames is refused before its swings are planned.
  const std::vector<double> xs =
      hip_positions([&](double x) { return hip_height(plan, x); }, plan.end, plan.timing.step,
                    plan.timing, p.gravity, p.dt, kMaxFrames);
  plan_swings(plan);

  Timeline tl;
  tl.spec = spec;
  tl.frames.reserve(xs.size());
  const IkSettings ik = IkSettings::from(p);
  const int K = spec.steps;
  PoseAngles pose;
  pose.feet = true;
  for (size_t k = 0; k < xs.size(); ++k) {
    const double x = xs[k];
    Frame f;
    f.index = static_cast<int>(k);
    f.time = f.index * p.dt;
    int landed = 0;
    for (const Swing& sw : plan.swings) landed += sw.land < x ? 1 : 0;
    f.step = std::min(landed, K - 1);
    f.swing = plan.swings[static_cast<size_t>(f.step)].leg;
    pose.hip = hip_at(plan, x);
    for (Side side : {Side::Right, Side::Left}) {
      const FootState foot = foot_at(plan, side, x);
      const HipChain chain{p.L, pose.hip};
      LegAngles& leg = leg_of_pose(pose, side);
      const Vec2 q0 =
          k == 0 ? knee_back_ik(chain, p.L, p.L, foot.ankle) : Vec2(leg.theta, leg.zeta);
      IkReport report;
      const Vec2 q = ik_solve(chain, q0, foot.ankle, ik, &report);
      const bool planted = foot.contact != Contact::Swing;
      if (report.residual > kTargetTolerance * p.L) {
        throw InputError("no exact solution: at frame " + std::to_string(k) +
                         " of the natural walk (step " + std::to_string(f.step) + ") the " +
                         (planted ? "stance" : "swing") + " leg's ankle is " +
                         format_metres((foot.ankle - pose.hip).norm()) +
                         " from its hip, outside the leg's reach [2L cos(zeta_max/2), 2L] = [" +
                         format_metres(2 * p.L * std::cos(p.zeta_max / 2)) + ", " +
                         format_metres(2 * p.L) + "]; make froude or knee_swing smaller");
      }
      leg = {q[0], q[1], foot.pitch};
      (side == Side::Right ? f.planted_right : f.planted_left) = planted;
      (side == Side::Right ? f.contact_right : f.contact_left) = foot.contact;
      if (side == f.swing) {
        f.ik = report;
        f.equation = equation_of(foot.contact);
      } else {
        // The stance leg's angle with the ground, as the seed's α.
        f.alpha = std::atan2(pose.hip.y() - foot.ankle.y(), pose.hip.x() - foot.ankle.x());
      }
    }
    const bool standing = k == 0 || k + 1 == xs.size();
    f.state = standing                            ? StateKind::Rest
              : f.planted_right && f.planted_left ? StateKind::Double
                                                  : StateKind::Single;
    f.pose = pose;
    f.joints = pose_joints(spec.figure, p, pose);
    tl.frames.push_back(f);
  }
  // Spans: runs of frames in one state of one step. A state's frames are i = 1 … n (rest:
  // its one frame i = 0), as the seed's.
  for (size_t k = 0; k < tl.frames.size();) {
    size_t last = k;
    while (last + 1 < tl.frames.size() && tl.frames[last + 1].state == tl.frames[k].state &&
           tl.frames[last + 1].step == tl.frames[k].step) {
      ++last;
    }
    StateSpan span;
    span.step = tl.frames[k].step;
    span.swing = tl.frames[k].swing;
    span.state = tl.frames[k].state;
    span.first = static_cast<int>(k);
    span.last = static_cast<int>(last);
    if (k > 0) span.seam = largest_move(tl.frames[k - 1].joints, tl.frames[k].joints);
    const bool rest = span.state == StateKind::Rest;
    const int n = static_cast<int>(last - k) + 1;
    for (size_t i = k; i <= last; ++i) {
      Frame& f = tl.frames[i];
      f.frame_in_state = rest ? 0 : static_cast<int>(i - k) + 1;
      f.frames_in_state = n;
      f.t = f.frame_in_state * p.dt;
    }
    tl.spans.push_back(span);
    k = last + 1;
  }
  swing_arms(tl);
  require_above_ground(tl);
  return tl;
}

}  // namespace walk
