// The analytic inverse of a two-link chain by the law of cosines, on the knee-back branch
// (ζ ≥ 0). Used by the IK where the Jacobian is singular (the straight knee, see
// docs/errata.md) and as the oracle the tests hold the iterative solver to.
#pragma once

#include <algorithm>
#include <cmath>

#include "solver/model/conventions.h"

namespace walk {

// For any chain of state2_lift.h, state3_step.h or state4_pullup.h: the (first angle, ζ) that put
// its end at `target`, with links of lengths L1 (from the base) and L2. A target out of reach is
// pulled onto the reachable annulus (the chain points at it, stretched or folded).
template <class Chain>
Vec2 knee_back_ik(const Chain& chain, double L1, double L2, const Vec2& target) {
  const Vec2 d = target - chain.base();
  const double r = std::clamp(d.norm(), std::abs(L1 - L2), L1 + L2);
  // Law of cosines in the triangle base–knee–end: r² = L1² + L2² + 2 L1 L2 cos ζ.
  const double cos_zeta = (r * r - L1 * L1 - L2 * L2) / (2 * L1 * L2);
  // Within rounding of full reach the leg is straight: acos(1 − δ) ≈ √(2δ) would turn a
  // 1e-16 rounding error into a 1e-8 knee bend, while ζ = 0 misses by only ~δ·L.
  const bool straight = r >= (L1 + L2) * (1 - 1e-13);
  const double zeta = straight ? 0.0 : std::acos(std::clamp(cos_zeta, -1.0, 1.0));
  // The first link leads the base→end line by this angle (ζ/2 when L1 = L2).
  const double lead = std::atan2(L2 * std::sin(zeta), L1 + L2 * std::cos(zeta));
  return {chain.first_angle(chain.direction(d), lead), zeta};
}

}  // namespace walk
