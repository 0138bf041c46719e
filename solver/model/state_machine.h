// The state machine of the seed's §4: for each step, rest → lift → step → pull-up, the
// swing leg right for every step in phase 1 and alternating from phase 2 on; then rest,
// shifted by s. solve_walk() runs it and returns the whole timeline.
#pragma once

#include "solver/model/timeline.h"

namespace walk {

// Checks everything that can be checked before solving: parameter ranges, the fall (α
// must never rise above 90°), and that every step target is within the swing leg's reach
// at the α it meets. Throws InputError saying by how much, and which parameter to change.
void validate_walk(const WalkSpec& spec);

// Solves the walk (calls validate_walk first).
Timeline solve_walk(const WalkSpec& spec);

}  // namespace walk
