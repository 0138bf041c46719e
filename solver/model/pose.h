// A figure's pose: the joint angles of one frame, and the 3-D joint positions they give.
#pragma once

#include <array>
#include <string_view>

#include "solver/base/enum_names.h"
#include "solver/model/conventions.h"
#include "solver/model/figure.h"
#include "solver/model/params.h"

namespace walk {

enum class Joint {
  Hip,  // midpoint of the two hips (the CSV's hip_x, hip_y)
  HipR,
  KneeR,
  FootR,
  HipL,
  KneeL,
  FootL,
  Body,  // centre of the body sphere (monster, snowman) or the pelvis (stick)
  Neck,  // top of the torso (stick) or of the body sphere (snowman)
  Head,  // centre of the head
  ShoulderR,
  ElbowR,
  HandR,
  ShoulderL,
  ElbowL,
  HandL,
  // The natural gait's feet (heel and toe under and ahead of the ankle, which is FootR/FootL);
  // the seed's figures have none, and these sit at the leg's tip.
  HeelR,
  ToeR,
  HeelL,
  ToeL,
  Count
};
inline constexpr int kJointCount = static_cast<int>(Joint::Count);
inline constexpr EnumTable<Joint, kJointCount> kJointNames{{
    {Joint::Hip, "hip"},
    {Joint::HipR, "hip_r"},
    {Joint::KneeR, "knee_r"},
    {Joint::FootR, "foot_r"},
    {Joint::HipL, "hip_l"},
    {Joint::KneeL, "knee_l"},
    {Joint::FootL, "foot_l"},
    {Joint::Body, "body"},
    {Joint::Neck, "neck"},
    {Joint::Head, "head"},
    {Joint::ShoulderR, "shoulder_r"},
    {Joint::ElbowR, "elbow_r"},
    {Joint::HandR, "hand_r"},
    {Joint::ShoulderL, "shoulder_l"},
    {Joint::ElbowL, "elbow_l"},
    {Joint::HandL, "hand_l"},
    {Joint::HeelR, "heel_r"},
    {Joint::ToeR, "toe_r"},
    {Joint::HeelL, "heel_l"},
    {Joint::ToeL, "toe_l"},
}};
std::string_view joint_name(Joint joint);  // "hip", "knee_r", ...

struct LegAngles {
  double theta = 0.0;  // thigh from the body's down axis, forward positive
  double zeta = 0.0;   // knee bend, ≥ 0 (a knee-less leg keeps 0)
  double foot = 0.0;   // natural gait: the foot's pitch from the ground, toe up positive
};

// How a foot meets the ground (natural gait; the seed's point feet are flat or in swing):
// heel strike rolls on the heel, then the foot is flat, then it rolls on the toe until
// toe-off: Perry's three rockers.
enum class Contact { Swing, Heel, Flat, Toe };
inline constexpr EnumTable<Contact, 4> kContactNames{{
    {Contact::Swing, "swing"},
    {Contact::Heel, "heel"},
    {Contact::Flat, "flat"},
    {Contact::Toe, "toe"},
}};
const char* contact_name(Contact contact);

struct ArmAngles {
  double swing = 0.0;  // upper arm from the body's down axis, forward positive
  double elbow = 0.0;  // forearm bend, forward positive
};

// Everything that places the figure: where the hips are, how the body is pitched, and
// each limb's angles. Positions follow from this alone (pose_joints).
struct PoseAngles {
  Vec2 hip = Vec2::Zero();  // sagittal hip midpoint
  double pitch = 0.0;       // forward tilt of the body from upright (90° − α in State 3)
  LegAngles right, left;
  ArmAngles arm_right, arm_left;
  bool feet = false;  // the legs end in an ankle and a foot (natural gait)
};

using Joints = std::array<Vec3, kJointCount>;

inline const Vec3& at(const Joints& joints, Joint j) {
  return joints[static_cast<size_t>(j)];
}
inline Vec3& at(Joints& joints, Joint j) {
  return joints[static_cast<size_t>(j)];
}

// A leg's knee and foot from its hip: the thigh along θ − pitch from world down, the shin
// along θ − pitch − ζ (eq. 3 and eq. 9 are this with the hip at (0, 2L) and at the fall's
// hip). Returns {knee, foot}.
std::array<Vec2, 2> leg_points(double L, const Vec2& hip, double pitch, const LegAngles& leg,
                               bool has_knee);

// The natural gait's foot, in its own frame with the ankle at the origin and the foot flat:
// the heel `heel` behind and `ankle_height` below, the toe `toe` ahead and as far below.
struct FootShape {
  double heel = 0.0, toe = 0.0, ankle_height = 0.0;
};
FootShape foot_shape(const Params& p);  // from foot_length and ankle_height
// The heel and the toe of a foot whose ankle is at `ankle`, pitched by `pitch` (toe up > 0).
Vec2 heel_point(const FootShape& foot, const Vec2& ankle, double pitch);
Vec2 toe_point(const FootShape& foot, const Vec2& ankle, double pitch);

// Where the shoulders sit above the hip midpoint, along the body's up axis: on top of the
// torso (stick) or a third of the way up the body sphere (snowman); 0 for armless figures.
double shoulder_height(FigureKind figure, const Params& p);

// The largest distance any joint moves from `before` to `after` (a seam, a jump into rest).
double largest_move(const Joints& before, const Joints& after);

// All 3-D joint positions of the figure (unused joints of simpler figures sit at the hip).
Joints pose_joints(FigureKind figure, const Params& p, const PoseAngles& pose);

}  // namespace walk
