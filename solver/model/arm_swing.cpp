#include "solver/model/arm_swing.h"

#include <algorithm>
#include <cmath>

namespace walk {

ArmAngles arm_for_spread(const Params& p, double spread, double widest) {
  ArmAngles arm;
  if (widest > 0.0) arm.swing = -p.arm_swing * std::clamp(spread / widest, -1.0, 1.0);
  arm.elbow = p.elbow + 0.5 * std::max(0.0, arm.swing);
  return arm;
}

void swing_arms(Timeline& timeline) {
  const WalkSpec& spec = timeline.spec;
  if (!traits(spec.figure).arms) return;
  double widest = 0.0;
  for (const Frame& f : timeline.frames) {
    widest = std::max(widest, std::abs(f.pose.right.theta - f.pose.left.theta));
  }
  for (Frame& f : timeline.frames) {
    const double spread = f.pose.right.theta - f.pose.left.theta;
    f.pose.arm_right = arm_for_spread(spec.params, spread, widest);
    f.pose.arm_left = arm_for_spread(spec.params, -spread, widest);
    f.joints = pose_joints(spec.figure, spec.params, f.pose);
  }
}

}  // namespace walk
