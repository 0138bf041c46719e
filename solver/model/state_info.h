// Every state of the seed's walk and every phase of the natural gait, described once: what
// it is called, its equations, what runs it and for how many frames, which frame a handout
// shows of it and how a plot shades it. The state machine, the frame cap, the plots, the
// gait report, the handout and the class view's HUD read these rows; a new seed state is
// its own stateN_*.h/.cpp and a row here (and the enum's value and name beside it).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "solver/base/enum_names.h"
#include "solver/model/params.h"

namespace walk {

// The seed's four states, and the natural gait's two phases (natural_gait.h): double support
// (both feet on the ground, the weight passing from the trailing leg to the leading one) and
// single support (one foot on the ground, the other swinging). A natural walk stands (rest)
// at its first and last frame.
enum class StateKind { Rest, Lift, Step, Pullup, Double, Single };

// What a seed state's run_* takes (state.h): the state, the walk so far and its cursor.
struct State;
struct WalkContext;
struct WalkCursor;
using RunState = void (*)(const State& state, WalkContext& ctx, WalkCursor& cursor);
// How many frames a seed state has in one step, known before solving (the frame cap reads
// it): from the parameters, whether the trailing leg has a knee, and the fall's final α.
using StateFrames = int (*)(const Params& p, bool trailing_knee, double alpha1);

struct StateInfo {
  StateKind kind;
  const char* name;             // as files and --at spell it (kStateNames)
  const char* word;             // in prose and a plot's legend: "pull-up"
  const char* label;            // "State 2"; the natural gait's "double support"
  const char* equations;        // "eqs. (1)-(6)": what the state runs on
  int seed_number;              // the seed's State 1–4; 0 for the natural gait's phases
  RunState run;                 // the seed's states; the natural gait solves its phases itself
  StateFrames frames;           // the seed's states: frames per step
  const char* frames_term;      // those frames in the frame cap's formula: "N", "pull-up", "1"
  double key_frame;             // the frame a handout shows: this share of the span
  std::uint32_t fill, ink;      // a plot's shading of the span, and its label's ink (0xrrggbb)
  bool hold = false;            // one frame that holds a pose, without IK (rest)
  bool swing_supports = false;  // the planted swing leg carries the body (its α, eq. 13's β)
};

// The seed's run_* (state1_rest.h … state4_pullup.h), named here for the rows.
void run_rest(const State& state, WalkContext& ctx, WalkCursor& cursor);
void run_lift(const State& state, WalkContext& ctx, WalkCursor& cursor);
void run_step(const State& state, WalkContext& ctx, WalkCursor& cursor);
void run_pullup(const State& state, WalkContext& ctx, WalkCursor& cursor);
int pullup_frames(const Params& p, bool trailing_knee, double alpha1);

// The seed's States 1–4 (seed §3.1), in the order a step runs them.
inline constexpr auto kSeedStates = std::to_array<StateInfo>({
    {.kind = StateKind::Rest,
     .name = "rest",
     .word = "rest",
     .label = "State 1",
     .equations = "at rest (Fig. 1)",
     .seed_number = 1,
     .run = &run_rest,
     .frames = [](const Params&, bool, double) { return 1; },
     .frames_term = "1",
     .key_frame = 0.0,
     .fill = 0x9a9a9a,
     .ink = 0x666666,
     .hold = true},
    {.kind = StateKind::Lift,
     .name = "lift",
     .word = "lift",
     .label = "State 2",
     .equations = "eqs. (1)-(6)",
     .seed_number = 2,
     .run = &run_lift,
     .frames = [](const Params& p, bool, double) { return p.N; },
     .frames_term = "N",
     .key_frame = 1.0,  // the foot at the top of the lift
     .fill = 0xe4eefb,
     .ink = 0x3c6ea8},
    {.kind = StateKind::Step,
     .name = "step",
     .word = "step",
     .label = "State 3",
     .equations = "eqs. (7)-(10)",
     .seed_number = 3,
     .run = &run_step,
     .frames = [](const Params& p, bool, double) { return p.N; },
     .frames_term = "N",
     .key_frame = 0.5,
     .fill = 0xfdebd6,
     .ink = 0xb0651c},
    {.kind = StateKind::Pullup,
     .name = "pullup",
     .word = "pull-up",
     .label = "State 4",
     .equations = "eqs. (11)-(14)",
     .seed_number = 4,
     .run = &run_pullup,
     .frames = &pullup_frames,
     .frames_term = "pull-up",
     .key_frame = 0.4,  // the hip rising, the trailing leg on its way
     .fill = 0xe3f2df,
     .ink = 0x3f8a3a,
     .swing_supports = true},
});

// The natural gait's phases (natural_gait.h solves them; its walk stands in the seed's rest
// at either end).
inline constexpr auto kNaturalPhases = std::to_array<StateInfo>({
    {.kind = StateKind::Double,
     .name = "double",
     .word = "double",
     .label = "double support",
     .equations = "eqs. (N1)-(N6)",
     .seed_number = 0,
     .run = nullptr,
     .frames = nullptr,
     .frames_term = "",
     .key_frame = 0.5,
     .fill = 0xf3e4f5,
     .ink = 0x8a3f8f},
    {.kind = StateKind::Single,
     .name = "single",
     .word = "single",
     .label = "single support",
     .equations = "eqs. (N1)-(N7)",
     .seed_number = 0,
     .run = nullptr,
     .frames = nullptr,
     .frames_term = "",
     .key_frame = 0.5,
     .fill = 0xe6f4f4,
     .ink = 0x2f7f7f},
});

inline constexpr int kStateCount = static_cast<int>(kSeedStates.size() + kNaturalPhases.size());

// The row of a state: the seed's rows, then the natural gait's, in the enum's order.
constexpr const StateInfo& state_info(StateKind kind) {
  const auto i = static_cast<size_t>(kind);
  return i < kSeedStates.size() ? kSeedStates[i] : kNaturalPhases[i - kSeedStates.size()];
}

// Each row in its enum value's place (state_info_test.cpp checks that every value of the
// enum has a row).
constexpr bool rows_in_enum_order() {
  for (int i = 0; i < kStateCount; ++i) {
    if (state_info(static_cast<StateKind>(i)).kind != static_cast<StateKind>(i)) return false;
  }
  return true;
}
static_assert(rows_in_enum_order(), "the rows of kSeedStates and kNaturalPhases, in enum order");

// The states' names, as files and --at spell them, from the rows.
inline constexpr EnumTable<StateKind, kStateCount> kStateNames = [] {
  EnumTable<StateKind, kStateCount> names{};
  for (int i = 0; i < kStateCount; ++i) {
    const StateInfo& row = state_info(static_cast<StateKind>(i));
    names[static_cast<size_t>(i)] = {row.kind, row.name};
  }
  return names;
}();

}  // namespace walk
