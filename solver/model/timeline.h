// The solved walk: one Frame per animation frame, and the span of frames of each state.
// Everything the preview, the renderer and the exports need is here; none of them solves.
#pragma once

#include <string>
#include <vector>

#include "solver/base/enum_names.h"
#include "solver/model/fall.h"
#include "solver/model/figure.h"
#include "solver/model/ik.h"
#include "solver/model/params.h"
#include "solver/model/pose.h"
#include "solver/model/state_info.h"

namespace walk {

const char* state_name(StateKind state);         // "rest", "lift", "step", "pullup", ...
StateKind parse_state(const std::string& name);  // throws InputError

// Which walk: the seed's (its four states, the default and what the lessons teach), or a
// person's (natural_gait.h).
enum class Gait { Seed, Natural };
inline constexpr EnumTable<Gait, 2> kGaitNames{{{Gait::Seed, "seed"}, {Gait::Natural, "natural"}}};
const char* gait_name(Gait gait);
Gait parse_gait(const std::string& name);  // throws InputError
// The states a walk of `gait` goes through, in the table's order (state_info.h): the seed's
// four; the natural gait's rest (standing, at either end) and its two phases.
std::vector<const StateInfo*> gait_states(Gait gait);

// A place in the walk by state: "step:0.5" is half-way through the first step's state 3;
// "step:0.5:1" names the step too (from 0). The --at of walk-render and walk-preview.
struct StateAt {
  StateKind state;
  double fraction;
  int step = 0;
};
StateAt parse_state_at(const std::string& text);  // throws InputError
// The middle of the first step's swing, a still's default: "step:0.5" (state 3) of the
// seed's gait, "single:0.5" (single support) of the natural one, which has no state 3.
StateAt mid_stride(Gait gait);
// The seed's numbering: rest is State 1, lift 2, step 3, pull-up 4; 0 for the natural
// gait's phases, which the seed does not have.
int seed_state_number(StateKind state);
// "State 2" for the seed's states, "double support" / "single support" for the natural's.
std::string state_label(StateKind state);
// "the lift (State 2) of step 0, frame 3 of 25" (rest: no frame): where a refusal happened.
std::string describe_frame(StateKind state, int step, int i, int n);
// The state and the equations it runs on, for the preview's panel ("State 2: eqs. (1)-(6)").
std::string state_equations(StateKind state);

struct Frame {
  int index = 0;             // frame number in the whole walk, from 0
  int step = 0;              // which step, from 0
  Side swing = Side::Right;  // the leg that steps in this step
  StateKind state = StateKind::Rest;
  // The seed's i: a state's frames are i = 1 … n (n = frames_in_state); its i = 0 is the
  // previous state's last frame. Rest's one frame is i = 0 (frames_in_state = 1).
  int frame_in_state = 0;
  int frames_in_state = 1;
  double t = 0.0;          // time within the state, s (eq. 8's t in State 3)
  double time = 0.0;       // time since the walk began, s (= index·dt)
  double alpha = kPi / 2;  // stance leg's angle with the ground
  double beta = 0.0;       // eq. (13)'s β of the swing leg (pull-up only; else 0)
  PoseAngles pose;
  Joints joints{};
  bool planted_right = true;  // the foot is on the ground and must not slide
  bool planted_left = true;
  // How each foot meets the ground: the natural gait's rockers; the seed's feet are Flat
  // when planted and Swing when not.
  Contact contact_right = Contact::Flat;
  Contact contact_left = Contact::Flat;
  IkReport ik;                // the state's IK chain this frame (rest: the trivial report)
  const char* equation = "";  // the equation the IK target comes from, e.g. "eq. (3)"
};

struct StateSpan {
  int step = 0;
  Side swing = Side::Right;
  StateKind state = StateKind::Rest;
  int first = 0, last = 0;  // frame indices, inclusive
  // The state's largest distance from its equation's targets, / L (seed mode's open loop;
  // ≤ 1e-9 in exact mode); a rest's drift is the jump into the rest pose, / L.
  double drift = 0.0;
  double seam = 0.0;  // largest joint move (m) from the previous frame into this state
};

struct WalkSpec {
  FigureKind figure = FigureKind::Monster;
  Params params = default_params(FigureKind::Monster);
  int steps = 2;
  IkMode ik = IkMode::Exact;
  FallModel fall = FallModel::Quadratic;
  Gait gait = Gait::Seed;
};

inline constexpr int kMaxSteps = 1000;  // a cap on --steps
// A cap on a walk's frames: about 0.2 GB of timeline (a frame is ~0.8 kB); the defaults'
// 1000 steps are 76,001 frames.
inline constexpr int kMaxFrames = 250000;

struct Timeline {
  WalkSpec spec;
  std::vector<Frame> frames;
  std::vector<StateSpan> spans;
  double max_drift = 0.0;  // the largest span drift (0 in exact mode, to 1e-9)

  // The frame at a state and a fraction of it ("step:0.5" is the middle of the first step
  // state): frame i = round(fraction·n) of its i = 0 … n, where i = 0 is the pose it starts
  // from (the frame before its first); throws InputError when the walk has no such state.
  const Frame& at_state(StateKind state, double fraction, int step = 0) const;
};

}  // namespace walk
