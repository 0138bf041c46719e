// A leg as a two-link chain hung from a hip that may be anywhere and a body that may be
// pitched: the foot is hip + L·down(θ − pitch) + L·down(θ − pitch − ζ). Eq. (3) is this with
// the hip at (0, 2L) and no pitch, eq. (9) with the hip on the fall's circle and pitch
// 90° − α. The state machine uses it for the phase-2 trailing leg in the pull-up, which
// the seed gives no equation of its own.
#pragma once

#include <cmath>

#include "conventions.h"

namespace walk {

struct LegChain {
  double L;
  Vec2 hip;
  double pitch;
  Vec2 position(const Vec2& q) const {
    return hip + L * down_rotated(q[0] - pitch) + L * down_rotated(q[0] - pitch - q[1]);
  }
  Mat2 jacobian(const Vec2& q) const {
    const double thigh = q[0] - pitch, shin = q[0] - pitch - q[1];
    Mat2 J;
    J << L * std::cos(thigh) + L * std::cos(shin), -L * std::cos(shin),
        L * std::sin(thigh) + L * std::sin(shin), -L * std::sin(shin);
    return J;
  }
  Vec2 base() const { return hip; }
  double first_angle(double psi, double offset) const { return psi + offset + pitch; }
  double direction(const Vec2& d) const { return std::atan2(d.x(), -d.y()); }
};

}  // namespace walk
