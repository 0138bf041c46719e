// Phase 3: the arms swing about the vertical, each in opposition to the leg on its side —
// the right arm goes back as the right leg goes forward, the left arm forward.
//
//   arm_R = −arm_swing · (θ_R − θ_L) / Δ,   arm_L = −arm_R,   Δ = max over the walk of |θ_R − θ_L|
//
// θ_R − θ_L is the legs' spread in the body's own frame (the pitch cancels), so the arms
// hang straight down whenever the legs are together (rest) and reach ±arm_swing at the
// walk's widest stride. Dividing by the walk's own Δ (not by θ₁) keeps the swing bounded
// for every θ₁: the arm never passes ±arm_swing ≤ 60° from the body's down axis. The elbow
// folds a little more as the arm swings forward, as people's do:
//   elbow = elbow₀ + ½·max(0, arm)
#pragma once

#include "solver/model/params.h"
#include "solver/model/pose.h"
#include "solver/model/timeline.h"

namespace walk {

// One arm, from the spread θ_same − θ_other and the walk's widest Δ.
ArmAngles arm_for_spread(const Params& p, double spread, double widest);

// Sets both arms of every frame of the walk (figures with arms) and recomputes the joints.
void swing_arms(Timeline& timeline);

}  // namespace walk
