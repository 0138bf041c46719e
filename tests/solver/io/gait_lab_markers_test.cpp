// The Plug-in Gait markers (gait_lab_markers.h) on poses built by hand: the pelvis's
// angles come back from its four markers alone, and the lateral markers sit where placed.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "solver/io/gait_lab_markers.h"

namespace walk {

namespace {

const Vec3& at(const Markers& m, Marker marker) {
  return m[static_cast<size_t>(marker)];
}

// The stick person's pose, its hip line turned by `tilt` (anterior +), then `obliquity`
// (right up +), then `rotation` (right forward +), all about the hip midpoint.
Joints pelvis_turned(double tilt, double obliquity, double rotation) {
  const FigureKind figure = FigureKind::Stick;
  PoseAngles pose;
  pose.hip = Vec2(0.4, 0.9);
  pose.feet = true;
  pose.right.zeta = pose.left.zeta = radians(10);
  Joints j = pose_joints(figure, default_params(figure), pose);
  const Vec3 mid = at(j, Joint::Hip);
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(rotation, Vec3::UnitY()) * Eigen::AngleAxisd(-obliquity, Vec3::UnitX()) *
       Eigen::AngleAxisd(-tilt, Vec3::UnitZ()))
          .toRotationMatrix();
  for (Joint k : {Joint::HipR, Joint::HipL, Joint::Neck}) at(j, k) = mid + turn * (at(j, k) - mid);
  return j;
}

}  // namespace

TEST_CASE("the pelvis's tilt, obliquity and rotation come back from ASIS and PSIS alone") {
  const Params p = default_params(FigureKind::Stick);
  const MarkerPlacement placement{p.a, p.L};
  struct Turn {
    double tilt, obliquity, rotation;
  };
  for (const Turn t : {Turn{8, 0, 0}, Turn{0, 4, 0}, Turn{0, 0, 5}, Turn{-6, 0, 0}}) {
    const Joints j = pelvis_turned(radians(t.tilt), radians(t.obliquity), radians(t.rotation));
    const Markers m = place_markers(j, true, placement);
    const Vec3 asis = at(m, Marker::RASI) - at(m, Marker::LASI);
    const Vec3 forward = 0.5 * (at(m, Marker::RASI) + at(m, Marker::LASI)) -
                         0.5 * (at(m, Marker::RPSI) + at(m, Marker::LPSI));
    INFO(t.tilt << " " << t.obliquity << " " << t.rotation);
    // One turn at a time, so each reads off one plane: the ASIS–PSIS line's drop forward
    // is the tilt; the ASIS line's rise to the right the obliquity, its turn forward the
    // rotation.
    CHECK(degrees(std::atan2(-forward.y(), forward.x())) == Approx(t.tilt).margin(1e-9));
    CHECK(degrees(std::asin(asis.y() / asis.norm())) == Approx(t.obliquity).margin(1e-9));
    CHECK(degrees(std::atan2(asis.x(), asis.z())) == Approx(t.rotation).margin(1e-9));
    // And they are the angles gait_angles reads from the joints.
    const GaitAngles a = gait_angles(j, Side::Right, true);
    CHECK(degrees(at(a, GaitVariable::PelvisTilt)) == Approx(t.tilt).margin(1e-9));
    CHECK(degrees(at(a, GaitVariable::PelvisObliquity)) == Approx(t.obliquity).margin(1e-9));
    CHECK(degrees(at(a, GaitVariable::PelvisRotation)) == Approx(t.rotation).margin(1e-9));
  }
}

TEST_CASE("the ASIS are 1/0.72 of the hip separation apart, knee and ankle markers lateral") {
  const Params p = default_params(FigureKind::Stick);
  const Joints j = pelvis_turned(0, 0, 0);
  const Markers m = place_markers(j, true, {p.a, p.L});
  // Bell et al. 1990: the hip joint centres are 36 % of the ASIS distance from the midline.
  CHECK((at(m, Marker::RASI) - at(m, Marker::LASI)).norm() == Approx(p.a / 0.72));
  for (Side side : {Side::Right, Side::Left}) {
    const bool r = side == Side::Right;
    const Vec3 knee = at(j, r ? Joint::KneeR : Joint::KneeL);
    const Vec3 ankle = at(j, r ? Joint::FootR : Joint::FootL);
    const Vec3 kne = at(m, r ? Marker::RKNE : Marker::LKNE) - knee;
    const Vec3 ank = at(m, r ? Marker::RANK : Marker::LANK) - ankle;
    // The leg is sagittal: its hinge axis is z, outward is +z on the right, −z on the left.
    CHECK(kne.isApprox(Vec3(0, 0, lateral_sign(side) * 0.12 * p.L), 1e-12));
    CHECK(ank.isApprox(Vec3(0, 0, lateral_sign(side) * 0.08 * p.L), 1e-12));
    CHECK(at(m, r ? Marker::RHEE : Marker::LHEE) == at(j, r ? Joint::HeelR : Joint::HeelL));
    CHECK(at(m, r ? Marker::RTOE : Marker::LTOE) == at(j, r ? Joint::ToeR : Joint::ToeL));
  }
}

}  // namespace walk
