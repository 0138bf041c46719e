// The IK at work, drawn into the 3-D view in the swing leg's plane: the state's path of
// targets and the current target, the swing foot's trail in this step, the knee's allowed
// range and the stance leg's angle α with the ground.
#pragma once

#include "preview/overlay_labels.h"
#include "solver/model/timeline.h"

namespace preview {

// Draws with the view's matrices loaded; its labels are written in the 2-D pass
// (view_labels in preview/screen_layout.h).
void draw_ik_overlay(const walk::Timeline& timeline, const walk::Frame& frame);

}  // namespace preview
