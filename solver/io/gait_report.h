// A gait report: the walk measured the way a gait lab measures people (step and stride
// length, cadence, speed, joint ranges, foot clearance, phase durations), printed beside
// the normative values of adult walking, so that a class sees how far the seed's
// abstraction is from a real gait and which parameter moves which number.
#pragma once

#include <array>
#include <string>

#include "solver/model/timeline.h"

namespace walk {

// How long one state lasts, averaged over the walk's steps.
struct StateDuration {
  double frames = 0.0;   // frames a step spends in the state
  double seconds = 0.0;  // frames · dt
  double percent = 0.0;  // share of the step's frames
};

// Everything measured from the timeline's frames (not from the parameters), SI units,
// angles in radians.
struct GaitReport {
  int steps = 0;
  double duration = 0.0;       // time from the first frame to the last, s
  double step_time = 0.0;      // duration / steps, s
  double cadence = 0.0;        // steps per minute, 60 / step_time
  double speed = 0.0;          // hip advance / duration, m/s
  double step_length = 0.0;    // swing foot ahead of the stance foot at touch-down, mean, m
  double stride_length = 0.0;  // hip advance over a gait cycle (R and L step; phase 1: one), m
  double froude = 0.0;         // speed² / (g · 2L): walking's dimensionless speed
  double hip_min = 0.0, hip_max = 0.0;  // θ over both legs and all frames
  // θ − pitch: the thigh from the world's vertical. The model's body pitches forward with
  // the stance leg, a person's pelvis stays nearly upright, so this is the angle that
  // compares with a gait lab's hip extension.
  double thigh_min = 0.0, thigh_max = 0.0;
  double knee_min = 0.0, knee_max = 0.0;  // ζ over both legs and all frames
  // Largest ζ of a leg in swing: the swing leg in lift and step, and (two-kneed figures)
  // the trailing leg, which swings forward in the pull-up.
  double knee_swing_peak = 0.0;
  double swing_foot_peak = 0.0;     // highest the swing foot gets in lift and step, m
  double trailing_foot_peak = 0.0;  // highest the trailing foot gets in the pull-up, m
  // Share of the walk's time with both feet planted: of the frame-to-frame intervals, those
  // with both feet planted at both ends; holds (a frame repeating the previous pose) are
  // no walking time and count in neither.
  double double_support = 0.0;
  bool arms = false;
  double arm_min = 0.0, arm_max = 0.0;  // arm swing over both arms (figures with arms)
  std::array<StateDuration, kSeedStates.size()> states;  // indexed by StateKind
};

GaitReport measure_gait(const Timeline& timeline);

// The report as a plain-text table (model | adult walking | what it means), with the
// sources of the normative values at its foot.
std::string format_gait_report(const Timeline& timeline, const GaitReport& report);

}  // namespace walk
