#include "solver/model/pose.h"

#include <algorithm>
#include <cmath>

namespace walk {

std::string_view joint_name(Joint joint) {
  return name_of(kJointNames, joint);
}

std::array<Vec2, 2> leg_points(double L, const Vec2& hip, double pitch, const LegAngles& leg,
                               bool has_knee) {
  const double thigh = leg.theta - pitch;
  if (!has_knee) {
    // One straight stick of 2L; its midpoint stands in for the knee (DESIGN's CSV rule).
    const Vec2 foot = hip + 2 * L * down_rotated(thigh);
    return {0.5 * (hip + foot), foot};
  }
  const Vec2 knee = hip + L * down_rotated(thigh);
  return {knee, knee + L * down_rotated(thigh - leg.zeta)};
}

const char* contact_name(Contact contact) {
  return name_of(kContactNames, contact);
}

FootShape foot_shape(const Params& p) {
  // The ankle sits a fifth of the foot's length ahead of the heel (Winter's foot, fig. 4.1).
  return {0.2 * p.foot_length, 0.8 * p.foot_length, p.ankle_height};
}

namespace {
Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
}  // namespace

Vec2 heel_point(const FootShape& foot, const Vec2& ankle, double pitch) {
  return ankle + rotated({-foot.heel, -foot.ankle_height}, pitch);
}
Vec2 toe_point(const FootShape& foot, const Vec2& ankle, double pitch) {
  return ankle + rotated({foot.toe, -foot.ankle_height}, pitch);
}

double largest_move(const Joints& before, const Joints& after) {
  double move = 0.0;
  for (size_t k = 0; k < before.size(); ++k) move = std::max(move, (after[k] - before[k]).norm());
  return move;
}

double shoulder_height(FigureKind figure, const Params& p) {
  const FigureTraits& t = traits(figure);
  if (!t.arms) return 0.0;
  return t.torso ? p.torso : 0.35 * p.w;
}

Joints pose_joints(FigureKind figure, const Params& p, const PoseAngles& pose) {
  const FigureTraits& t = traits(figure);
  Joints j;
  const Vec3 hip3 = lift_to_3d(pose.hip, 0.0);
  j.fill(hip3);
  at(j, Joint::Hip) = hip3;
  at(j, Joint::Body) = hip3;

  const Vec2 up{std::sin(pose.pitch), std::cos(pose.pitch)};
  for (Side side : {Side::Right, Side::Left}) {
    const double z = lateral_sign(side) * p.a / 2;
    const LegAngles& leg = side == Side::Right ? pose.right : pose.left;
    const bool knee = side == Side::Right || t.left_knee;
    const auto [knee_point, foot] = leg_points(p.L, pose.hip, pose.pitch, leg, knee);
    const bool right = side == Side::Right;
    at(j, right ? Joint::HipR : Joint::HipL) = lift_to_3d(pose.hip, z);
    at(j, right ? Joint::KneeR : Joint::KneeL) = lift_to_3d(knee_point, z);
    at(j, right ? Joint::FootR : Joint::FootL) = lift_to_3d(foot, z);
    const Vec2 heel = pose.feet ? heel_point(foot_shape(p), foot, leg.foot) : foot;
    const Vec2 toe = pose.feet ? toe_point(foot_shape(p), foot, leg.foot) : foot;
    at(j, right ? Joint::HeelR : Joint::HeelL) = lift_to_3d(heel, z);
    at(j, right ? Joint::ToeR : Joint::ToeL) = lift_to_3d(toe, z);
  }
  if (!t.head && !t.arms) return j;

  // Neck: the top of the torso (stick) or of the body sphere (snowman).
  const Vec2 neck = pose.hip + (t.torso ? p.torso : p.w) * up;
  at(j, Joint::Neck) = lift_to_3d(neck, 0.0);
  at(j, Joint::Head) = lift_to_3d(neck + (p.neck + p.head_radius) * up, 0.0);
  if (!t.arms) return j;

  // Shoulders: on the torso's top (stick) or on the body sphere's sides (snowman).
  const Vec2 shoulder = pose.hip + shoulder_height(figure, p) * up;
  const double half_width = t.torso ? p.shoulder_width / 2 : 0.9 * p.w;
  for (Side side : {Side::Right, Side::Left}) {
    const bool right = side == Side::Right;
    const ArmAngles& arm = right ? pose.arm_right : pose.arm_left;
    const double z = lateral_sign(side) * half_width;
    const Vec2 elbow = shoulder + p.upper_arm * down_rotated(arm.swing - pose.pitch);
    const Vec2 hand = elbow + p.forearm * down_rotated(arm.swing - pose.pitch + arm.elbow);
    at(j, right ? Joint::ShoulderR : Joint::ShoulderL) = lift_to_3d(shoulder, z);
    at(j, right ? Joint::ElbowR : Joint::ElbowL) = lift_to_3d(elbow, z);
    at(j, right ? Joint::HandR : Joint::HandL) = lift_to_3d(hand, z);
  }
  return j;
}

}  // namespace walk
