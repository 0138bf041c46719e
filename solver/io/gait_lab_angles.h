// The Conventional Gait Model's joint angles (Davis et al. 1991; Baker, Measuring Walking,
// 2013), computed from a frame's joint positions alone, as a gait lab computes them from
// markers: pelvis relative to the room; hip, knee and ankle each as the distal segment
// relative to the proximal one; the foot's progression relative to the walking direction.
// docs/conventions.md says how each one maps to the model's own angles.
#pragma once

#include <array>
#include <string>

#include "solver/model/pose.h"

namespace walk {

// The nine variables of the Gait Profile Score (Baker et al. 2009, Gait Posture 30:265), in
// its order. The pelvis is one segment; the others are a side's.
enum class GaitVariable {
  PelvisTilt,
  PelvisObliquity,
  PelvisRotation,
  HipFlexion,
  HipAbduction,
  HipRotation,
  KneeFlexion,
  AnkleDorsiflexion,
  FootProgression,
};
inline constexpr size_t kGaitVariableCount = 9;

struct GaitVariableInfo {
  GaitVariable variable;
  const char* name;   // "hip_flexion": the norm file's and (with _r_deg, _l_deg) the CSV's
  const char* title;  // "hip flexion": a report's
  bool sagittal;      // one of the 4-sagittal GPS's: pelvic tilt, hip, knee, ankle
  bool pelvis;        // the pelvis's (one column); else a side's
};
inline constexpr std::array<GaitVariableInfo, kGaitVariableCount> kGaitVariables{{
    {GaitVariable::PelvisTilt, "pelvis_tilt", "pelvic tilt", true, true},
    {GaitVariable::PelvisObliquity, "pelvis_obliquity", "pelvic obliquity", false, true},
    {GaitVariable::PelvisRotation, "pelvis_rotation", "pelvic rotation", false, true},
    {GaitVariable::HipFlexion, "hip_flexion", "hip flexion", true, false},
    {GaitVariable::HipAbduction, "hip_abduction", "hip adduction (+)", false, false},
    {GaitVariable::HipRotation, "hip_rotation", "hip rotation", false, false},
    {GaitVariable::KneeFlexion, "knee_flexion", "knee flexion", true, false},
    {GaitVariable::AnkleDorsiflexion, "ankle_dorsiflexion", "ankle dorsiflexion", true, false},
    {GaitVariable::FootProgression, "foot_progression", "foot progression", false, false},
}};

// One side's nine angles in the CGM's signs, radians: anterior pelvic tilt, this side's hip
// up (obliquity) and forward (rotation); hip flexion, adduction and internal rotation; knee
// flexion; ankle dorsiflexion (0 with the foot at right angles to the shank); foot
// progression, toe in positive. The pelvis's three are the same segment seen from each side:
// the left's obliquity and rotation are the right's negated.
using GaitAngles = std::array<double, kGaitVariableCount>;

inline double& at(GaitAngles& angles, GaitVariable v) {
  return angles[static_cast<size_t>(v)];
}
inline double at(const GaitAngles& angles, GaitVariable v) {
  return angles[static_cast<size_t>(v)];
}

// Whether a figure's joints hold a trunk axis (a neck above the hips): the snowman's and
// the stick person's; the monsters have none.
constexpr bool has_trunk(FigureKind figure) {
  return traits(figure).head || traits(figure).torso;
}

// A segment's orientation: orthonormal columns forward, up, right (the world's x, y, z for a
// segment as it stands in the rest pose).
using Mat3 = Eigen::Matrix3d;
// The pelvis: its right axis through the hip joints, its up axis the trunk's (`trunk`: a
// neck above the hips; else the vertical).
Mat3 pelvis_frame(const Joints& joints, bool trunk);
// A leg's thigh and shank (their up axis along the bone, their right axis the knee's hinge
// axis, square to the plane of hip, knee and ankle; the pelvis's for a straight leg) and its
// foot (forward along the sole, heel to toe; the shank's for a point foot).
struct LegFrames {
  Mat3 thigh, shank, foot;
};
LegFrames leg_frames(const Joints& joints, Side side, const Mat3& pelvis);

// A frame's angles from its joints. `trunk`: the figure has a trunk segment (a neck above
// the hips), whose axis is the pelvis's up axis; without one the pelvis stands upright
// (tilt 0), as the model has no pelvis of its own. The walking direction is +x.
GaitAngles gait_angles(const Joints& joints, Side side, bool trunk);

// The pelvis's three once, a side's six for each side.
inline constexpr size_t kGaitAngleColumns = [] {
  size_t pelvis = 0;
  for (const GaitVariableInfo& v : kGaitVariables) pelvis += v.pelvis;
  return pelvis + 2 * (kGaitVariables.size() - pelvis);
}();
static_assert(kGaitAngleColumns == 15);

// The natural CSV's and JSON's names of these columns, in the order they are written:
// pelvis_tilt_deg, pelvis_obliquity_deg, pelvis_rotation_deg, then hip_flexion_r_deg …
// foot_progression_r_deg, then the same with _l.
std::array<std::string, kGaitAngleColumns> gait_angle_columns();
// A frame's values in that order, degrees.
std::array<double, kGaitAngleColumns> gait_angle_values(const Joints& joints, bool trunk);

}  // namespace walk
