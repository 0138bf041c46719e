// How a state's target moves along its path in time: the seed's path geometry (a straight
// line from one equation's point to the next), timed by an easing instead of the seed's
// constant step δ = (x₁ − x₀)/N: smoothstep for the lift and the pull-up, ease-in for the
// step.
//
// Why: every state starts or ends at a straight knee (the foot under the hip, the leg at
// full reach 2L), where the knee bend ζ = 2 acos(r / 2L) grows like the square root of the
// distance from full reach. A target that leaves (or reaches) the straight leg at constant
// speed therefore bends the knee by ~√(1/N) in its first frame — 11° at the defaults, 7× the
// lift's mean of θ₁/N = 1.6° a frame — and the velocity jumps at every seam. Smoothstep
// leaves and reaches each end with zero speed, the distance changes like u², and ζ like u:
// the knee moves as smoothly at the seams as inside the state.
//
//   v(u) = 3u² − 2u³,  v(0) = 0, v(1) = 1, v′(0) = v′(1) = 0
//   frame i of N:  target = x₀ + v(i/N)·(x₁ − x₀),  δᵢ = (x₁ − x₀)·(v(i/N) − v((i − 1)/N))
//
// The step (State 3) starts from the lift's bent knee and ends on the ground as the body
// lands on the foot, not at a straight knee. Its foot eases in from rest (the lift ended
// still) and lands at the line's mean speed:
//   w(u) = u²(2 − u),  w(0) = 0, w(1) = 1, w′(0) = 0, w′(1) = 1,  w(u) ≤ u
// Being never ahead of the seed's constant pace (w ≤ u), the foot stays as close to the
// falling hip as the seed's does: every step the seed can reach, this one reaches too.
// (Smoothstep runs ahead of it in the second half, where the hip has not yet fallen.)
#pragma once

#include <algorithm>

namespace walk {

inline double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

inline double ease_in(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (2 - u);
}

// Where frame i of n is along the lift's or the pull-up's path (0 at i = 0, 1 at i = n).
inline double path_fraction(int i, int n) {
  return smoothstep(static_cast<double>(i) / n);
}

// Where frame i of n is along the step's path.
inline double step_fraction(int i, int n) {
  return ease_in(static_cast<double>(i) / n);
}

}  // namespace walk
