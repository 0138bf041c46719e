// A gait lab's normal data: each variable's mean and SD over the gait cycle for groups of
// people walking at different speeds, and each group's speed and gait events. The product
// ships Schwartz, Rozumalski & Trost 2008 (data/norms/, CC BY-SA 4.0), compiled in.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "solver/io/gait_lab_angles.h"

namespace walk {

// A cycle sampled as a gait lab plots it: 0, 2, …, 100 % from a heel strike to the next.
inline constexpr size_t kCyclePoints = 51;
using CycleCurve = std::array<double, kCyclePoints>;

struct NormCurve {
  CycleCurve mean{}, sd{};  // radians
};

struct NormGroup {
  std::string name;    // "Free"
  double speed = 0.0;  // the group's mean v/√(g·leg length)
  // The events, as shares of the cycle from the foot's contact (0) to its next (1).
  double opposite_foot_off = 0.0, opposite_foot_contact = 0.0, foot_off = 0.0;
  std::array<NormCurve, kGaitVariableCount> curves;  // in kGaitVariables' order
};

struct GaitNorms {
  std::string source;             // "Schwartz et al. 2008": what a report credits
  std::vector<NormGroup> groups;  // slowest first, as the events file lists them
};

// Reads the two files of data/norms/README.md: `curves` (a row a group and percent: speed,
// percent, then NAME_mean, NAME_sd in degrees for each of kGaitVariables) and `events` (a
// row a group: speed, dimensionless_speed, opposite_foot_off, opposite_foot_contact,
// foot_off in %). Throws InputError naming the file (as `*_name`), the line and the problem:
// a column missing or out of order, a number that is not one, a negative SD, a percent out
// of its place, a group with fewer or more than 51 rows, or in one file only.
GaitNorms parse_gait_norms(std::string_view curves, const std::string& curves_name,
                           std::string_view events, const std::string& events_name,
                           std::string source);

// The shipped data (data/norms/schwartz2008.csv and schwartz2008-events.csv), parsed once.
const GaitNorms& schwartz2008_norms();

// The group whose speed is nearest `dimensionless_speed` (v/√(g·leg length)).
const NormGroup& nearest_group(const GaitNorms& norms, double dimensionless_speed);

// The two files' bytes, compiled in (cmake/WalkEmbedText.cmake).
extern const std::string_view kSchwartz2008Curves;
extern const std::string_view kSchwartz2008Events;

}  // namespace walk
