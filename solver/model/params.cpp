#include "solver/model/params.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "solver/base/input_error.h"
#include "solver/model/conventions.h"
#include "solver/model/pose.h"

namespace walk {

Params default_params(FigureKind figure) {
  Params p;
  if (figure == FigureKind::Snowman) {
    // The seed's look: the monster's 1 m hips and body sphere, the head resting on top.
    p.neck = 0.0;
  }
  if (figure == FigureKind::Stick) {
    // A 1.75 m adult, from Winter's segment lengths in fractions of the height H
    // (Biomechanics and Motor Control of Human Movement, 4th ed., 2009, fig. 4.1): thigh
    // and shank 0.245 H (L = 0.43 m); shoulders at 0.818 H, chin at 0.870 H, head 0.130 H
    // tall, upper arm 0.186 H, forearm 0.146 H (to the wrist; the hand's ball sits a bit
    // beyond). Standing on the drawn ground (a foot sphere of 0.047 m): 0.047 + 0.86 hips
    // + 0.52 torso + 0.095 neck + 0.23 head = 1.75 m.
    p.L = 0.43;
    p.w = 0.12;
    p.a = 0.2;
    p.s = 0.5;  // within reach at the default fall's α₁ = 72° (2·2L·cos α₁ = 0.53 m)
    p.clearance = 0.05;
    p.head_radius = 0.115;
    p.neck = 0.095;
    p.torso = 0.52;
    p.upper_arm = 0.32;
    p.forearm = 0.27;
    p.shoulder_width = 0.4;
  }
  // Feet for the natural gait, in Winter's proportions of the leg (fig. 4.1: foot 0.152 H,
  // ankle 0.039 H, thigh and shank 0.245 H each): 0.27 m and 0.068 m for the stick person.
  p.foot_length = 0.152 / 0.245 * p.L;
  p.ankle_height = 0.039 / 0.245 * p.L;
  return p;
}

// Each row: the field, its written unit, and what it means. The accessor lambdas are made
// by FIELD so that the table stays one line a parameter.
#define FIELD(f) \
  [](const Params& p) { return static_cast<double>(p.f); }, [](Params& p, double v) { p.f = v; }

const std::vector<ParamSpec>& param_specs() {
  static const std::vector<ParamSpec> specs = {
      {"L", "m", "length of the thigh and of the shin (hip height 2L)", false, 0.05, 5, false,
       false, FIELD(L)},
      {"w", "m", "radius of the body sphere", false, 0, 5, true, false, FIELD(w)},
      {"a", "m", "separation of the hips R and L (must be < 2w: the hips are inside the body)",
       false, 0, 5, false, false, FIELD(a)},
      {"theta1", "deg", "how high the thigh is lifted in State 2 (eq. 2)", true, 0, 90, true, true,
       FIELD(theta1)},
      {"s", "m", "step length (eq. 7); must also be within reach at the end of the fall", false, 0,
       20, true, false, FIELD(s)},
      {"N", "frames", "frames per state (eqs. 5, 10, 14)", false, 1, 10000, false, false,
       [](const Params& p) { return static_cast<double>(p.N); },
       [](Params& p, double v) { p.N = static_cast<int>(v); }, true},
      {"c0", "deg", "alpha at t = 0 (eq. 8); the fall starts upright", true, 90, 90, false, false,
       FIELD(c0)},
      {"c1", "deg/s", "d(alpha)/dt at t = 0 (eq. 8; the pendulum's push-off)", true, -3600, 3600,
       false, false, FIELD(c1)},
      {"c2", "deg/s^2", "quadratic coefficient of the fall (eq. 8)", true, -36000, 36000, false,
       false, FIELD(c2)},
      {"dt", "s", "time per frame (eq. 8)", false, 0, 1, true, false, FIELD(dt)},
      {"dtheta4", "deg", "trailing leg pulled in by this much a frame (State 4)", true, 0, 90, true,
       false, FIELD(dtheta4)},
      {"zeta_max", "deg", "the knee bends in [0, zeta_max]", true, 0, 180, true, true,
       FIELD(zeta_max)},
      {"body_mass", "kg", "mass of the body (pendulum fall)", false, 0, 1000, true, false,
       FIELD(body_mass)},
      {"leg_mass", "kg", "mass of each leg (pendulum fall)", false, 0, 1000, false, false,
       FIELD(leg_mass)},
      {"gravity", "m/s^2", "gravitational acceleration (pendulum fall)", false, 0, 100, true, false,
       FIELD(gravity)},
      {"clearance", "m", "phase 2+: height of the trailing foot's arc in the pull-up", false, 0, 5,
       false, false, FIELD(clearance)},
      {"arm_swing", "deg", "phase 3: each arm's swing at the walk's widest stride", true, 0, 60,
       false, false, FIELD(arm_swing)},
      {"elbow", "deg", "phase 3: elbow bend with the arm hanging (+ half the forward swing)", true,
       0, 120, false, false, FIELD(elbow)},
      {"head_radius", "m", "phase 3: radius of the head", false, 0, 2, true, false,
       FIELD(head_radius)},
      {"neck", "m", "phase 3: gap from the body (or torso) to the head", false, 0, 2, false, false,
       FIELD(neck)},
      {"torso", "m", "stick person: hips to shoulders", false, 0, 5, true, false, FIELD(torso)},
      {"upper_arm", "m", "phase 3: shoulder to elbow", false, 0, 5, true, false, FIELD(upper_arm)},
      {"forearm", "m", "phase 3: elbow to hand", false, 0, 5, true, false, FIELD(forearm)},
      {"shoulder_width", "m", "phase 3: distance between the shoulders", false, 0, 5, true, false,
       FIELD(shoulder_width)},
      {"sv_threshold", "", "singular values below this times the largest are set to 0", false, 0,
       0.1, false, false, FIELD(sv_threshold)},
      {"damping", "m", "damped least squares lambda; 0 is the plain pseudo-inverse", false, 0, 1,
       false, false, FIELD(damping)},
      {"froude", "", "natural gait: Froude number v^2/(g l), l the standing hip height (eq. N1)",
       false, 0.05, 0.5, false, false, FIELD(froude)},
      {"speed", "m/s", "natural gait: walking speed; 0 takes it from froude (eq. N1)", false, 0, 3,
       false, false, FIELD(speed)},
      {"duty", "", "natural gait: share of the cycle a foot is down (eq. N3)", false, 0.55, 0.7,
       false, false, FIELD(duty)},
      {"foot_length", "m", "natural gait: heel to toe (must be <= L)", false, 0, 5, true, false,
       FIELD(foot_length)},
      {"ankle_height", "m", "natural gait: ankle above the flat foot (must be <= L/2)", false, 0, 5,
       true, false, FIELD(ankle_height)},
      {"knee_swing", "deg", "natural gait: the swing knee's peak (eq. N7)", true, 40, 75, false,
       false, FIELD(knee_swing)},
  };
  return specs;
}
#undef FIELD

const ParamSpec* find_param(std::string_view name) {
  for (const auto& spec : param_specs()) {
    if (name == spec.name) return &spec;
  }
  return nullptr;
}

std::vector<std::string> param_names() {
  std::vector<std::string> names;
  for (const auto& spec : param_specs()) names.emplace_back(spec.name);
  return names;
}

std::string range_text(const ParamSpec& spec) {
  if (spec.lo == spec.hi) return "exactly " + format_number(spec.lo) + " " + spec.unit;
  std::string text = spec.lo_open ? "(" : "[";
  text += format_number(spec.lo) + ", " + format_number(spec.hi);
  text += spec.hi_open ? ")" : "]";
  if (*spec.unit) text += std::string(" ") + spec.unit;
  if (spec.integer) text += ", a whole number";
  return text;
}

double written_value(const ParamSpec& spec, const Params& params) {
  const double v = spec.get(params);
  return spec.angle ? degrees(v) : v;
}

void set_param(Params& params, std::string_view name, double value, const std::string& where) {
  const ParamSpec* spec = find_param(name);
  const std::string prefix = where.empty() ? "" : where + ": ";
  if (!spec) {
    std::string message = prefix + "unknown parameter " + quoted_text(name);
    const std::string guess = nearest_name(name, param_names());
    if (!guess.empty()) message += "; did you mean '" + guess + "'?";
    throw InputError(message + " (see walk-solve --help)");
  }
  const std::string label = prefix + spec->name + " = " + format_number(value);
  if (!std::isfinite(value)) {
    throw InputError(label + " is not a finite number; allowed " + range_text(*spec));
  }
  const bool below = spec->lo_open ? value <= spec->lo : value < spec->lo;
  const bool above = spec->hi_open ? value >= spec->hi : value > spec->hi;
  // c0 is fixed, but floating-point writers may say 90.0000000001.
  const bool fixed_ok = spec->lo == spec->hi && std::abs(value - spec->lo) < 1e-9;
  if ((below || above) && !fixed_ok) {
    throw InputError(label + " is out of range; allowed " + range_text(*spec) + " (" +
                     spec->meaning + ")");
  }
  if (spec->integer && value != std::floor(value)) {
    throw InputError(label + " must be a whole number; allowed " + range_text(*spec));
  }
  spec->set(params, spec->angle ? radians(fixed_ok ? spec->lo : value) : value);
}

void set_param(Params& params, std::string_view name, std::string_view text,
               const std::string& where) {
  double value = 0;
  const auto* begin = text.data();
  const auto* end = text.data() + text.size();
  // from_chars reads no sign '+'; people write "+0.5" (but not "+-0.5").
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    const std::string prefix = where.empty() ? "" : where + ": ";
    const ParamSpec* spec = find_param(name);
    std::string message =
        prefix + escaped_text(name) + " = " + quoted_text(text) + " is not a number";
    if (spec) message += "; allowed " + range_text(*spec);
    // Unknown names are reported as such even when the value is also bad.
    if (!spec) set_param(params, name, 0.0, where);
    throw InputError(message);
  }
  set_param(params, name, value, where);
}

void validate_ranges(const Params& params, FigureKind figure) {
  for (const auto& spec : param_specs()) {
    // Re-running set_param on a copy checks the range with the same messages.
    Params copy = params;
    set_param(copy, spec.name, written_value(spec, params), "");
  }
  if (params.a >= 2 * params.w && !traits(figure).torso) {  // a body sphere
    throw InputError("a = " + format_number(params.a) +
                     " must be < 2w = " + format_number(2 * params.w) +
                     " m: the hips R and L sit inside the body sphere (Fig. 1)");
  }
  // Phase 3: an arm hanging straight down from the shoulder must end above the ground.
  const double shoulder = 2 * params.L + shoulder_height(figure, params);
  const double arm = params.upper_arm + params.forearm;
  if (traits(figure).arms && arm >= shoulder) {
    throw InputError("upper_arm + forearm = " + format_number(arm) +
                     " m reaches the ground from the shoulders at " + format_number(shoulder) +
                     " m; make upper_arm or forearm shorter (or L" +
                     (traits(figure).torso ? ", torso" : "") + " longer)");
  }
}

}  // namespace walk
