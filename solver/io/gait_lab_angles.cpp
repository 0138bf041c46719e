#include "solver/io/gait_lab_angles.h"

#include <algorithm>
#include <cmath>

namespace walk {

namespace {

// a × b (Eigen's cross() is in its Geometry module, which this layer does not use).
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
          a.x() * b.y() - a.y() * b.x()};
}

// A segment's frame: orthonormal columns forward, up, right — the world's x, y, z for a
// segment as it stands in the rest pose. Built from the one axis the segment defines
// exactly (`along`) and a hint of another, made square to it; the third completes the
// right-handed set (forward × up = right, and cyclically).
enum Axis { kForward = 0, kUp = 1, kRight = 2 };
Mat3 segment_frame(Axis exact, const Vec3& along, Axis hinted, const Vec3& hint) {
  Mat3 m;
  const Vec3 a = along.normalized();
  m.col(exact) = a;
  m.col(hinted) = (hint - hint.dot(a) * a).normalized();
  const int third = 3 - exact - hinted;
  m.col(third) = cross(m.col((third + 1) % 3), m.col((third + 2) % 3));
  return m;
}

// The CGM's Cardan sequence (Kadaba 1990, Davis 1991) of `distal` relative to `proximal`:
// first about the proximal segment's lateral axis (flexion), then about the floating
// forward axis (adduction of a right limb), last about the distal segment's long axis
// (internal rotation of a right limb): R = Rz(flexion)·Rx(adduction)·Ry(rotation) in
// (forward, up, right) coordinates.
struct Cardan {
  double flexion, adduction, rotation;
};
Cardan cardan(const Mat3& proximal, const Mat3& distal) {
  const Mat3 r = proximal.transpose() * distal;
  return {std::atan2(-r(0, 1), r(1, 1)), std::asin(std::clamp(r(2, 1), -1.0, 1.0)),
          std::atan2(-r(2, 0), r(2, 2))};
}

// Shorter than this (m), a vector defines no direction: a point foot's heel-to-toe, the
// hips of a figure with a = 0.
constexpr double kNoLength = 1e-12;

}  // namespace

Mat3 pelvis_frame(const Joints& joints, bool trunk) {
  // Its right axis through the hip joints (as the CGM's runs through the ASIS markers), its
  // up axis the trunk's, made square to it.
  const Vec3 hips = at(joints, Joint::HipR) - at(joints, Joint::HipL);
  const Vec3 right = hips.norm() > kNoLength ? hips : Vec3::UnitZ();
  const Vec3 up = trunk ? Vec3(at(joints, Joint::Neck) - at(joints, Joint::Hip)) : Vec3::UnitY();
  return segment_frame(kRight, right, kUp, up);
}

LegFrames leg_frames(const Joints& joints, Side side, const Mat3& pelvis) {
  const bool right = side == Side::Right;
  const Vec3& hip = at(joints, right ? Joint::HipR : Joint::HipL);
  const Vec3& knee = at(joints, right ? Joint::KneeR : Joint::KneeL);
  const Vec3& ankle = at(joints, right ? Joint::FootR : Joint::FootL);
  const Vec3 heel_to_toe = at(joints, right ? Joint::ToeR : Joint::ToeL) -
                           at(joints, right ? Joint::HeelR : Joint::HeelL);
  // The knee is a hinge: its axis is square to the plane of hip, knee and ankle, pointing
  // right when the knee bends backward. A straight leg has no plane; then the pelvis's axis.
  const Vec3 thigh_down = knee - hip, shank_down = ankle - knee;
  const Vec3 bend = cross(shank_down, thigh_down);
  const Vec3 knee_axis =
      bend.norm() > 1e-9 * thigh_down.norm() * shank_down.norm() ? bend : pelvis.col(kRight);
  LegFrames f;
  f.thigh = segment_frame(kUp, -thigh_down, kRight, knee_axis);
  f.shank = segment_frame(kUp, -shank_down, kRight, knee_axis);
  // The foot's long axis is its sole, heel to toe; a point foot (the seed's) stands at
  // right angles to the shank.
  f.foot = heel_to_toe.norm() > kNoLength ? segment_frame(kForward, heel_to_toe, kRight, knee_axis)
                                          : f.shank;
  return f;
}

GaitAngles gait_angles(const Joints& joints, Side side, bool trunk) {
  const bool right = side == Side::Right;
  const Mat3 pelvis = pelvis_frame(joints, trunk);
  const auto [thigh, shank, foot] = leg_frames(joints, side, pelvis);

  // A left limb's adduction and internal rotation turn it the other way about the same axes.
  const double mirror = right ? 1.0 : -1.0;
  const Cardan p = cardan(Mat3::Identity(), pelvis);
  const Cardan h = cardan(pelvis, thigh);
  GaitAngles a{};
  at(a, GaitVariable::PelvisTilt) = -p.flexion;  // the top forward: anterior
  at(a, GaitVariable::PelvisObliquity) = -mirror * p.adduction;
  at(a, GaitVariable::PelvisRotation) = mirror * p.rotation;
  at(a, GaitVariable::HipFlexion) = h.flexion;
  at(a, GaitVariable::HipAbduction) = mirror * h.adduction;
  at(a, GaitVariable::HipRotation) = mirror * h.rotation;
  at(a, GaitVariable::KneeFlexion) = -cardan(thigh, shank).flexion;  // the shank back
  at(a, GaitVariable::AnkleDorsiflexion) = cardan(shank, foot).flexion;
  // In the ground's plane, from the walking direction (+x); toward the midline is "in".
  const Vec3 toe = foot.col(0);
  at(a, GaitVariable::FootProgression) = std::atan2(-mirror * toe.z(), toe.x());
  return a;
}

std::array<std::string, kGaitAngleColumns> gait_angle_columns() {
  std::array<std::string, kGaitAngleColumns> columns;
  size_t k = 0;
  for (const GaitVariableInfo& v : kGaitVariables) {
    if (v.pelvis) columns[k++] = std::string(v.name) + "_deg";
  }
  for (const char* side : {"_r_deg", "_l_deg"}) {
    for (const GaitVariableInfo& v : kGaitVariables) {
      if (!v.pelvis) columns[k++] = v.name + std::string(side);
    }
  }
  return columns;
}

std::array<double, kGaitAngleColumns> gait_angle_values(const Joints& joints, bool trunk) {
  const GaitAngles right = gait_angles(joints, Side::Right, trunk);
  const GaitAngles left = gait_angles(joints, Side::Left, trunk);
  std::array<double, kGaitAngleColumns> values;
  size_t k = 0;
  for (const GaitVariableInfo& v : kGaitVariables) {
    if (v.pelvis) values[k++] = degrees(at(right, v.variable));
  }
  for (const GaitAngles* side : {&right, &left}) {
    for (const GaitVariableInfo& v : kGaitVariables) {
      if (!v.pelvis) values[k++] = degrees(at(*side, v.variable));
    }
  }
  return values;
}

}  // namespace walk
