// The Plug-in Gait lower-body markers (the Conventional Gait Model's), placed on the
// model's segments as a gait lab places them on a person, so that a tool that reads
// markers (OpenSim, pyCGM2) can recompute every angle: ASIS and PSIS on the pelvis, a
// lateral marker on each knee's hinge axis and each ankle, heel and toe on the sole.
#pragma once

#include <array>
#include <string>

#include "solver/io/gait_lab_angles.h"

namespace walk {

enum class Marker { RASI, LASI, RPSI, LPSI, RKNE, LKNE, RANK, LANK, RHEE, LHEE, RTOE, LTOE };
inline constexpr size_t kMarkerCount = 12;
// Plug-in Gait's names, in Marker's order ("RASI"); files write them lower case in CSV
// and JSON columns (rasi_x) and as they are in TRC.
inline constexpr std::array<const char*, kMarkerCount> kMarkerNames{
    "RASI", "LASI", "RPSI", "LPSI", "RKNE", "LKNE", "RANK", "LANK", "RHEE", "LHEE", "RTOE", "LTOE"};

using Markers = std::array<Vec3, kMarkerCount>;

// Where the markers sit on a figure whose hip joints are `hip_separation` apart and whose
// thigh is `L` long. The pelvis's are from Bell, Pedersen & Brand (1990, J Biomech 23:617):
// the hip joint centres 36 % of the ASIS distance W either side of the ASIS midpoint, 30 %
// of it below and 19 % behind, so W = separation / 0.72; the PSIS W·0.7 behind the ASIS, 0.38 W
// apart, level with them, so that the line from the PSIS midpoint to the ASIS midpoint is
// the pelvis's forward axis (the model's pelvis has no anatomical tilt: standing, its
// tilt is 0). The knee's and ankle's lateral markers half a knee (0.12 L) and half an
// ankle (0.08 L) out along the knee's hinge axis: chosen, as a person's widths.
struct MarkerPlacement {
  double hip_separation = 0.0, L = 0.0;
};

// A walk's placement: its hip separation `a` and thigh `L`.
MarkerPlacement marker_placement(const Params& p);
// The names as CSV and JSON columns have them: "rasi", …, "ltoe".
const std::array<std::string, kMarkerCount>& marker_names();

// The markers of a frame, from its joints (`trunk` as gait_angles takes it).
Markers place_markers(const Joints& joints, bool trunk, const MarkerPlacement& placement);

}  // namespace walk
