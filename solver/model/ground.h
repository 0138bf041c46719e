// The model's ground is the plane y = 0 (the drawn ground sits one foot radius lower, so a
// planted foot's sphere rests on it: shapes.cpp). No joint goes below y = 0 and no shape
// below the drawn ground, in any frame; a walk that would is refused, not drawn.
#pragma once

#include "solver/model/timeline.h"

namespace walk {

// Throws InputError naming the first frame, the part and how far below the ground it goes,
// and what to change.
void require_above_ground(const Timeline& timeline);

}  // namespace walk
