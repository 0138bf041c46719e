// How a state's target moves along its path in time: the seed's path geometry (a straight
// line from one equation's point to the next), timed by smoothstep instead of the seed's
// constant step δ = (x₁ − x₀)/N.
//
// Why: every state starts or ends at a straight knee (the foot under the hip, the leg at
// full reach 2L), where the knee bend ζ = 2 acos(r / 2L) grows like the square root of the
// distance from full reach. A target that leaves (or reaches) the straight leg at constant
// speed therefore bends the knee by ~√(1/N) in its first frame — 17× the state's mean at the
// defaults — and the velocity jumps at every seam. Smoothstep leaves and reaches each end
// with zero speed, the distance changes like u², and ζ like u: the knee moves as smoothly at
// the seams as inside the state.
//
//   v(u) = 3u² − 2u³,  v(0) = 0, v(1) = 1, v′(0) = v′(1) = 0
//   frame i of N:  target = x₀ + v(i/N)·(x₁ − x₀),  δᵢ = (x₁ − x₀)·(v(i/N) − v((i − 1)/N))
#pragma once

#include <algorithm>

namespace walk {

inline double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

// Where frame i of a state of n frames is along its path (0 at i = 0, 1 at i = n).
inline double path_fraction(int i, int n) {
  return smoothstep(static_cast<double>(i) / n);
}

}  // namespace walk
