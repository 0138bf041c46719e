// One gait cycle of a natural walk as a gait lab cuts it: from a right heel strike to the
// next, in the steady walk (not the first step, which starts from standing), its events,
// and curves over it sampled at 0, 2, …, 100 % as normal data are.
#pragma once

#include <functional>
#include <optional>

#include "solver/io/gait_norms.h"
#include "solver/model/timeline.h"

namespace walk {

struct GaitCycle {
  size_t first = 0, last = 0;  // frames of the right heel strike and the next one
  // The events as shares of the cycle's time, each at the first frame of the new contact.
  double opposite_foot_off = 0.0, opposite_foot_contact = 0.0, foot_off = 0.0;
};

// The cycle from the second right heel strike to the third (a heel strike is the first
// frame the foot is down after a swing): the first ends the first step, so the cycle is
// the steady walk's. Nothing for a seed walk, or a walk too short to have three (a natural
// walk of 6 steps or more has them).
std::optional<GaitCycle> steady_cycle(const Timeline& timeline);

// `value` of the cycle's frames at kCyclePoints evenly spaced times from its first frame to
// its last, linearly between frames.
CycleCurve resample_cycle(const Timeline& timeline, const GaitCycle& cycle,
                          const std::function<double(const Frame&)>& value);

}  // namespace walk
