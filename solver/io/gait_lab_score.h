// A walk scored as a gait lab scores a patient (Baker et al. 2009, Gait Posture 30:265):
// over one steady gait cycle at 2 % steps, each of the nine standard angles against the
// normal data of the speed group nearest the walk's dimensionless speed: its Gait Variable
// Score (the RMS difference from the group's mean), the share of the cycle inside the mean
// ± 1 SD, and the Gait Profile Score, the RMS of the nine GVS (and of the four sagittal
// ones: pelvic tilt, hip, knee, ankle). The model is left-right symmetric, so the right
// side's cycle is scored (Baker's GPS averages both sides' cycles; here they are equal).
#pragma once

#include <optional>
#include <span>
#include <string>

#include "solver/io/gait_cycle.h"
#include "solver/io/gait_norms.h"

namespace walk {

// The RMS difference of `model` from the norm's mean over the cycle's points (radians).
double gait_variable_score(const CycleCurve& model, const NormCurve& norm);
// The RMS of some GVS: the GPS of the nine, or of any subset.
double gait_profile_score(std::span<const double> variable_scores);
// The share of the cycle's points at which |model − mean| ≤ SD.
double share_within_sd(const CycleCurve& model, const NormCurve& norm);

struct GaitLabScore {
  GaitCycle cycle;
  double dimensionless_speed = 0.0;  // v/√(g·l) over the cycle, l the standing hip height
  const NormGroup* group = nullptr;  // the nearest group of the norms scored against
  std::array<CycleCurve, kGaitVariableCount> curves;  // the model's, right side, radians
  std::array<double, kGaitVariableCount> gvs{}, within_sd{};
  // Each curve's correlation with the group's mean: its shape, whatever its offset (0 for
  // a constant curve, which has none).
  std::array<double, kGaitVariableCount> shape{};
  double gps = 0.0;           // nine variables
  double gps_sagittal = 0.0;  // pelvic tilt, hip flexion, knee flexion, ankle dorsiflexion
};

// Scores a natural walk's steady cycle against `norms`; nothing for a walk without one
// (steady_cycle).
std::optional<GaitLabScore> score_gait(const Timeline& timeline, const GaitNorms& norms);
// The curves against another group of the same norms.
GaitLabScore rescored(const GaitLabScore& score, const NormGroup& group);

// The report's section: each variable's GVS, share inside ±1 SD and correlation, the two GPS, the
// GPS against every group, and the events against the group's.
std::string format_gait_lab(const Timeline& timeline, const GaitLabScore& score,
                            const GaitNorms& norms);

}  // namespace walk
