// The walk's parameters: the seed's own (L, w, a, theta1, s, N, c0, c1, c2, dt, dtheta4)
// and the few this model adds (knee range, masses for the pendulum fall, arm swing, the
// stick person's proportions, IK thresholds). Each has a unit, a default per figure and
// a documented range; `param_specs()` is the one table the CLI, the lessons, the docs and
// the validation all read.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solver/model/conventions.h"
#include "solver/model/figure.h"

namespace walk {

struct Params {
  // --- the seed's parameters (Fig. 1–4) ---
  double L = 0.5;               // length of the thigh and of the shin, m (hip height is 2L)
  double w = 0.3;               // radius of the body sphere, m
  double a = 0.3;               // separation of the hips R and L, m
  double theta1 = radians(40);  // how high the thigh is lifted in State 2, rad (eq. 2)
  double s = 0.5;               // step length, m (eq. 7)
  int N = 25;                   // frames per state (eqs. 5, 10, 14)
  double c0 = radians(90);      // α(0), rad (eq. 8); the fall starts upright, so c0 = 90°
  double c1 = radians(-30);     // dα/dt at t = 0, rad/s (eq. 8; also the pendulum's push-off)
  double c2 = radians(-12);     // rad/s² (eq. 8)
  double dt = 0.02;             // time per frame, s (eq. 8)
  double dtheta4 = radians(1);  // how fast the trailing leg is pulled in, rad per frame (State 4)

  // --- the model's own ---
  double zeta_max = radians(150);  // the knee's range is [0, zeta_max], rad
  double body_mass = 40.0;         // kg, the body sphere (pendulum fall)
  double leg_mass = 10.0;          // kg, each leg (pendulum fall)
  double gravity = 9.81;           // m/s²
  double clearance = 0.05;         // phase 2+: height of the trailing foot's arc in the pull-up, m
  double arm_swing = radians(20);  // phase 3: each arm's swing at the widest stride, rad
  double elbow = radians(15);      // phase 3: elbow bend at rest, rad
  double head_radius = 0.16;       // phase 3: m
  double neck = 0.08;           // phase 3: from the body's top (or the torso's end) to the head, m
  double torso = 0.5;           // stick person: hips to shoulders, m
  double upper_arm = 0.3;       // phase 3: shoulder to elbow, m
  double forearm = 0.28;        // phase 3: elbow to hand, m
  double shoulder_width = 0.4;  // phase 3: m
  double sv_threshold = 1e-8;  // singular values below this × σ_max are set to 0 (M⁺ = V D⁺ Uᵀ)
  double damping = 0.0;        // damped least squares λ, m; 0 is the plain pseudo-inverse

  // --- the natural gait's (natural_gait.h, docs/natural.md) ---
  double froude = 0.18;             // Fr = v²/(g·l), walking's dimensionless speed (eq. N1)
  double speed = 0.0;               // m/s; > 0 picks the speed instead of froude (eq. N1)
  double duty = 0.6;                // share of a gait cycle a foot is on the ground (eq. N3)
  double foot_length = 0.31;        // heel to toe, m (the ankle a fifth of it from the heel)
  double ankle_height = 0.079;      // ankle above the ground with the foot flat, m
  double knee_swing = radians(60);  // the swing knee's peak, rad (eq. N7)
};

// Defaults that look right for each figure: 1 m hip height for the monsters and the
// snowman (the seed's look), a 1.75 m person for the stick figure.
Params default_params(FigureKind figure);

struct ParamSpec {
  const char* name;
  const char* unit;  // as written in files and on the command line ("m", "deg", "deg/s", ...)
  const char* meaning;
  bool angle;     // stored in radians, written in degrees
  double lo, hi;  // allowed range, in the written unit
  bool lo_open, hi_open;
  double (*get)(const Params&);  // in internal units
  void (*set)(Params&, double);  // in internal units
  bool integer = false;
};

const std::vector<ParamSpec>& param_specs();
const ParamSpec* find_param(std::string_view name);
std::vector<std::string> param_names();

// "[0, 90)" style text of a spec's allowed range, in the written unit.
std::string range_text(const ParamSpec& spec);

// Parses and sets NAME=VALUE (VALUE in the written unit). `where` prefixes messages
// ("--set", "lessons/2.toml:14"). Throws InputError for an unknown name (with the nearest
// valid one), a non-number, NaN or infinity, or a value outside the range.
void set_param(Params& params, std::string_view name, std::string_view value,
               const std::string& where);
void set_param(Params& params, std::string_view name, double written_value,
               const std::string& where);

// Value in the written unit (degrees for angles).
double written_value(const ParamSpec& spec, const Params& params);

// Checks every parameter's range and the relations between them that need no solving
// (e.g. hips inside the body). Walk-level checks (reach, fall) live in state_machine.cpp.
void validate_ranges(const Params& params, FigureKind figure);

}  // namespace walk
