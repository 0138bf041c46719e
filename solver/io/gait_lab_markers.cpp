#include "solver/io/gait_lab_markers.h"

namespace walk {

namespace {

Vec3& at(Markers& markers, Marker m) {
  return markers[static_cast<size_t>(m)];
}

}  // namespace

MarkerPlacement marker_placement(const Params& p) {
  return {p.a, p.L};
}

const std::array<std::string, kMarkerCount>& marker_names() {
  static const std::array<std::string, kMarkerCount> names = [] {
    std::array<std::string, kMarkerCount> lower;
    for (size_t k = 0; k < kMarkerCount; ++k) {
      for (const char* c = kMarkerNames[k]; *c; ++c) lower[k] += static_cast<char>(*c - 'A' + 'a');
    }
    return lower;
  }();
  return names;
}

Markers place_markers(const Joints& joints, bool trunk, const MarkerPlacement& placement) {
  const Mat3 pelvis = pelvis_frame(joints, trunk);
  const Vec3 forward = pelvis.col(0), up = pelvis.col(1), right = pelvis.col(2);
  // Bell et al. 1990: the hip joint centres from the ASIS midpoint, in shares of W.
  const double w = placement.hip_separation / 0.72;
  const Vec3 asis_mid = at(joints, Joint::Hip) + w * (0.19 * forward + 0.30 * up);
  const Vec3 psis_mid = asis_mid - 0.7 * w * forward;
  Markers m;
  at(m, Marker::RASI) = asis_mid + 0.5 * w * right;
  at(m, Marker::LASI) = asis_mid - 0.5 * w * right;
  at(m, Marker::RPSI) = psis_mid + 0.19 * w * right;
  at(m, Marker::LPSI) = psis_mid - 0.19 * w * right;
  for (Side side : {Side::Right, Side::Left}) {
    const bool r = side == Side::Right;
    const Vec3 out = lateral_sign(side) * leg_frames(joints, side, pelvis).thigh.col(2);
    at(m, r ? Marker::RKNE : Marker::LKNE) =
        at(joints, r ? Joint::KneeR : Joint::KneeL) + 0.12 * placement.L * out;
    at(m, r ? Marker::RANK : Marker::LANK) =
        at(joints, r ? Joint::FootR : Joint::FootL) + 0.08 * placement.L * out;
    at(m, r ? Marker::RHEE : Marker::LHEE) = at(joints, r ? Joint::HeelR : Joint::HeelL);
    at(m, r ? Marker::RTOE : Marker::LTOE) = at(joints, r ? Joint::ToeR : Joint::ToeL);
  }
  return m;
}

}  // namespace walk
