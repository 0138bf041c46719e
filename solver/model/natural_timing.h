// The natural gait's clock: how fast, how long a step, how long each foot is down, all from
// the leg's length and gravity (docs/natural.md, eqs. N1–N3 and N5).
//
// Dynamic similarity (Alexander 1976, Nature 261:129; 1984, American Scientist 72:348):
// animals of any size walk alike at the same Froude number Fr = v²/(g·l), l the hip height.
// Measured over many species and people, the relative stride is λ/l = 2.3·Fr^0.3.
//
//   (N1)  v = √(Fr·g·l)                      (or Fr = v²/(g·l) when a speed is given)
//   (N2)  λ = 2.3·l·Fr^0.3,  S = λ/2,  T = S/v,  cadence = 60/T steps a minute
//   (N3)  a foot is down for a share β (the duty factor) of the cycle; with the hip half-way
//         between the feet at heel strike, toe-off comes when the hip is (2β − ½)·S past the
//         trailing ankle, and both feet are down for 2β − 1 of the cycle.
//
// The inverted pendulum: a stance leg vaults the body over its foot, trading speed for
// height (Cavagna 1977):
//   (N5)  ½ẋ² + g·y(x) = ½V² + g·ȳ    (ȳ the hip's mean height; V sets the mean speed to v)
// It bounds walking: the hip's arc of radius l needs v²/l ≤ g, so Fr ≤ 1 (people change to
// running near Fr = 0.5).
#pragma once

#include <functional>
#include <vector>

#include "solver/model/params.h"

namespace walk {

struct NaturalTiming {
  double leg = 0.0;        // l: the standing hip height, m
  double froude = 0.0;     // Fr (eq. N1)
  double speed = 0.0;      // v, m/s (eq. N1)
  double stride = 0.0;     // λ, m (eq. N2)
  double step = 0.0;       // S = λ/2, m
  double step_time = 0.0;  // T = S/v, s
  double duty = 0.0;       // β (eq. N3)
};

// The timing of a leg whose standing hip height is `leg` (eqs. N1–N3). Throws InputError
// when a given `speed` puts the Froude number outside froude's range.
NaturalTiming natural_timing(const Params& p, double leg);

// The hip's forward position at each frame, from standing at x = 0 to standing at `end`
// (eq. N5): the steady speed follows the pendulum's energy over the height y(x); the walk
// starts and stops like a body falling from rest (ẋ² ∝ distance for the first and last
// step, `ramp` metres), so both ends take finite time. Returns x at t = 0, dt, 2dt, …
// and `end` last (the final frame, standing); every x is ahead of the one before.
std::vector<double> hip_positions(const std::function<double(double)>& height, double end,
                                  double ramp, const NaturalTiming& timing, double gravity,
                                  double dt, int max_frames);

}  // namespace walk
