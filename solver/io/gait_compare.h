// The seed's walk, the natural walk and adult walking side by side (issue 12's report):
// the same quantities measured the same way from both timelines' frames — over the natural
// walk's first steady gait cycle (right heel strike to right heel strike, after the first
// step), over the seed walk's whole walk — each with the adult range and a verdict.
#pragma once

#include <optional>
#include <string>

#include "solver/base/input_error.h"
#include "solver/model/timeline.h"

namespace walk {

// What a gait lab measures over one window of frames. Angles in radians.
struct CycleMeasures {
  double cadence = 0.0;           // steps a minute
  double speed = 0.0;             // hip advance / time, m/s
  double stride_per_leg = 0.0;    // stride (a right and a left step) / leg length
  double froude = 0.0;            // speed² / (g · leg length)
  double stance = 0.0;            // share of the window the right foot is down
  double double_support = 0.0;    // share with both feet down
  int knee_humps = 0;             // local maxima of the right knee standing out by ≥ 3°
  double knee_stance_peak = 0.0;  // largest right ζ with the foot down, first 30 % of the window
  double knee_swing_peak = 0.0;   // largest right ζ with the foot in the air
  double thigh_max = 0.0, thigh_min = 0.0;  // right thigh from the vertical
  double pelvis = 0.0;                      // the hip's vertical excursion, m
  bool arms = false;
  double arm_range = 0.0;  // right arm, peak to peak
  double arm_thigh = 0.0;  // correlation of the right arm with the right thigh
  double trunk = 0.0;      // largest |pitch|
};

// The window: the natural walk's first steady cycle (with at least 6 steps), else the
// whole walk but its closing rest; `leg` is the leg length, the standing hip height.
CycleMeasures measure_cycle(const Timeline& timeline);

// The comparison table with sources. `natural` is empty for the phase-1 monster (no natural
// gait) or when the natural walk was refused (`why` says why).
std::string format_gait_comparison(const Timeline& seed, const std::optional<Timeline>& natural,
                                   const std::string& why);

// walk-solve --report: solves `spec` as the seed's walk and as the natural one (with at
// least 6 steps, so that it has a steady cycle between its first and closing steps; same figure and
// parameters), and returns the comparison, then (when `spec` is a natural walk) the gait
// lab's scores of its steady cycle (gait_lab_score.h), then the seed walk's own report
// (gait_report.h).
std::string compare_gaits(const WalkSpec& spec);

}  // namespace walk
