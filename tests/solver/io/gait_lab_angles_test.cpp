// The Conventional Gait Model's angles (gait_lab_angles.h) of poses built by hand, whose
// angles are known in closed form, and of the model's own poses, whose CGM angles follow
// from θ, ζ, the pitch and the foot's pitch by the mapping of docs/conventions.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "solver/io/gait_lab_angles.h"

namespace walk {

namespace {

constexpr double kL = 0.45, kHalfHips = 0.1, kHeel = 0.05, kToe = 0.2, kAnkleHeight = 0.07;

// A direction `angle` from straight down, forward positive (θ's convention), in 3-D.
Vec3 down_at(double angle) {
  return {std::sin(angle), -std::cos(angle), 0};
}

// One leg from its hip: thigh and shank along the given directions, the sole heel to toe
// along `sole` (toe forward), `kAnkleHeight` below the ankle square to it.
void place_leg(Joints& j, Side side, const Vec3& hip, const Vec3& thigh, const Vec3& shank,
               const Vec3& sole) {
  const bool right = side == Side::Right;
  const Vec3 knee = hip + kL * thigh.normalized();
  const Vec3 ankle = knee + kL * shank.normalized();
  const Vec3 s = sole.normalized();
  const Vec3 below(0, -kAnkleHeight, 0);  // for the soles here, square enough: only its line counts
  at(j, right ? Joint::HipR : Joint::HipL) = hip;
  at(j, right ? Joint::KneeR : Joint::KneeL) = knee;
  at(j, right ? Joint::FootR : Joint::FootL) = ankle;
  at(j, right ? Joint::HeelR : Joint::HeelL) = ankle - kHeel * s + below;
  at(j, right ? Joint::ToeR : Joint::ToeL) = ankle + kToe * s + below;
}

// Both legs standing straight under level hips, feet flat and forward, trunk upright.
Joints standing() {
  Joints j;
  j.fill(Vec3(0, 2 * kL + kAnkleHeight, 0));
  const Vec3 mid = at(j, Joint::Hip);
  for (Side side : {Side::Right, Side::Left}) {
    place_leg(j, side, mid + Vec3(0, 0, lateral_sign(side) * kHalfHips), down_at(0), down_at(0),
              Vec3::UnitX());
  }
  at(j, Joint::Neck) = mid + Vec3(0, 0.5, 0);
  return j;
}

// Closed forms hold to rounding: 1e-9 of a degree or a radian.
Approx exactly(double value) {
  return Approx(value).epsilon(0).margin(1e-9);
}

double deg(const GaitAngles& a, GaitVariable v) {
  return degrees(at(a, v));
}

}  // namespace

TEST_CASE("standing straight with flat feet: every CGM angle is 0") {
  const Joints j = standing();
  for (Side side : {Side::Right, Side::Left}) {
    for (bool trunk : {true, false}) {
      const GaitAngles a = gait_angles(j, side, trunk);
      for (const GaitVariableInfo& v : kGaitVariables) {
        INFO(v.name);
        CHECK(deg(a, v.variable) == exactly(0));
      }
    }
  }
}

TEST_CASE("a thigh 30° forward, a knee bent 40°, a flat foot: hip 30°, knee 40°, ankle 10°") {
  Joints j = standing();
  // The shank points 30° − 40° = −10° from down: the knee 10° ahead of the ankle, so the
  // shank leans 10° forward over the flat foot, which is 10° of dorsiflexion.
  place_leg(j, Side::Right, at(j, Joint::HipR), down_at(radians(30)), down_at(radians(-10)),
            Vec3::UnitX());
  const GaitAngles a = gait_angles(j, Side::Right, true);
  CHECK(deg(a, GaitVariable::HipFlexion) == exactly(30));
  CHECK(deg(a, GaitVariable::KneeFlexion) == exactly(40));
  CHECK(deg(a, GaitVariable::AnkleDorsiflexion) == exactly(10));
  CHECK(deg(a, GaitVariable::HipAbduction) == exactly(0));
  CHECK(deg(a, GaitVariable::HipRotation) == exactly(0));
  CHECK(deg(a, GaitVariable::FootProgression) == exactly(0));
  // The same leg on the left side reads the same: sagittal angles do not mirror.
  place_leg(j, Side::Left, at(j, Joint::HipL), down_at(radians(30)), down_at(radians(-10)),
            Vec3::UnitX());
  CHECK(deg(gait_angles(j, Side::Left, true), GaitVariable::KneeFlexion) == exactly(40));
}

TEST_CASE("a foot at right angles to the shank is 0, toe down 20° is 20° of plantarflexion") {
  Joints j = standing();
  // A shank leaning 25° forward, the sole square to it (toe 25° down): 0 whatever the
  // shank's tilt.
  place_leg(j, Side::Right, at(j, Joint::HipR), down_at(radians(-25)), down_at(radians(-25)),
            Vec3(std::cos(radians(25)), -std::sin(radians(25)), 0));
  CHECK(deg(gait_angles(j, Side::Right, true), GaitVariable::AnkleDorsiflexion) == exactly(0));
  // An upright shank, the toe 20° below the heel.
  place_leg(j, Side::Right, at(j, Joint::HipR), down_at(0), down_at(0),
            Vec3(std::cos(radians(20)), -std::sin(radians(20)), 0));
  CHECK(deg(gait_angles(j, Side::Right, true), GaitVariable::AnkleDorsiflexion) == exactly(-20));
}

TEST_CASE("the pelvis: a trunk 8° forward is 8° anterior tilt, and the hip flexes against it") {
  Joints j = standing();
  at(j, Joint::Neck) =
      at(j, Joint::Hip) + 0.5 * Vec3(std::sin(radians(8)), std::cos(radians(8)), 0);
  const GaitAngles a = gait_angles(j, Side::Right, true);
  CHECK(deg(a, GaitVariable::PelvisTilt) == exactly(8));
  // The thigh hangs vertically in the room: 8° of flexion relative to the tilted pelvis.
  CHECK(deg(a, GaitVariable::HipFlexion) == exactly(8));
  // A figure without a trunk has an upright pelvis whatever its neck joint holds.
  CHECK(deg(gait_angles(j, Side::Right, false), GaitVariable::PelvisTilt) == exactly(0));
}

TEST_CASE("pelvic obliquity and rotation: the right hip 4° up and 5° forward") {
  Joints j = standing();
  const Vec3 mid = at(j, Joint::Hip);
  // Obliquity: the hip line turned 4° about the forward axis, right side up (the legs stay
  // where they stood: only the pelvis is read here).
  const Vec3 oblique(0, std::sin(radians(4)), std::cos(radians(4)));
  at(j, Joint::HipR) = mid + kHalfHips * oblique;
  at(j, Joint::HipL) = mid - kHalfHips * oblique;
  GaitAngles right = gait_angles(j, Side::Right, true);
  CHECK(deg(right, GaitVariable::PelvisObliquity) == exactly(4));
  CHECK(deg(gait_angles(j, Side::Left, true), GaitVariable::PelvisObliquity) == exactly(-4));
  CHECK(deg(right, GaitVariable::PelvisRotation) == exactly(0));
  // Rotation: the hip line turned 5° about the vertical, right side forward.
  const Vec3 turned(std::sin(radians(5)), 0, std::cos(radians(5)));
  at(j, Joint::HipR) = mid + kHalfHips * turned;
  at(j, Joint::HipL) = mid - kHalfHips * turned;
  right = gait_angles(j, Side::Right, true);
  CHECK(deg(right, GaitVariable::PelvisRotation) == exactly(5));
  CHECK(deg(gait_angles(j, Side::Left, true), GaitVariable::PelvisRotation) == exactly(-5));
  CHECK(deg(right, GaitVariable::PelvisObliquity) == exactly(0));
  CHECK(deg(right, GaitVariable::PelvisTilt) == exactly(0));
}

TEST_CASE("a straight leg swung 10° toward the midline is 10° of adduction on either side") {
  Joints j = standing();
  for (Side side : {Side::Right, Side::Left}) {
    // Medial is −z for the right leg, +z for the left.
    const Vec3 leg(0, -std::cos(radians(10)), -lateral_sign(side) * std::sin(radians(10)));
    const Vec3 hip = at(j, side == Side::Right ? Joint::HipR : Joint::HipL);
    place_leg(j, side, hip, leg, leg, Vec3::UnitX());
    const GaitAngles a = gait_angles(j, side, true);
    INFO(side_letter(side));
    CHECK(deg(a, GaitVariable::HipAbduction) == exactly(10));
    CHECK(deg(a, GaitVariable::HipFlexion) == exactly(0));
    CHECK(deg(a, GaitVariable::KneeFlexion) == exactly(0));
  }
}

TEST_CASE("a thigh turned 15° inward about its axis, the knee at 90°: 15° internal rotation") {
  Joints j = standing();
  for (Side side : {Side::Right, Side::Left}) {
    // The shank points backward (knee 90°), turned 15° about the vertical thigh so that
    // the knee's front faces the midline: the shank's back end swings out, away from it.
    const double out = lateral_sign(side) * std::sin(radians(15));
    const Vec3 shank(-std::cos(radians(15)), 0, out);
    const Vec3 hip = at(j, side == Side::Right ? Joint::HipR : Joint::HipL);
    place_leg(j, side, hip, down_at(0), shank, Vec3(0, -1, 0));
    const GaitAngles a = gait_angles(j, side, true);
    INFO(side_letter(side));
    CHECK(deg(a, GaitVariable::HipRotation) == exactly(15));
    CHECK(deg(a, GaitVariable::KneeFlexion) == exactly(90));
    CHECK(deg(a, GaitVariable::HipFlexion) == exactly(0));
    CHECK(deg(a, GaitVariable::HipAbduction) == exactly(0));
  }
}

TEST_CASE("a flat foot turned 10° out is −10° of foot progression on either side") {
  Joints j = standing();
  for (Side side : {Side::Right, Side::Left}) {
    const Vec3 sole(std::cos(radians(10)), 0, lateral_sign(side) * std::sin(radians(10)));
    const Vec3 hip = at(j, side == Side::Right ? Joint::HipR : Joint::HipL);
    place_leg(j, side, hip, down_at(0), down_at(0), sole);
    INFO(side_letter(side));
    CHECK(deg(gait_angles(j, side, true), GaitVariable::FootProgression) == exactly(-10));
  }
}

TEST_CASE(
    "the model's poses: hip flexion θ, knee ζ, ankle φ + ζ + pitch − θ, pelvic tilt the pitch") {
  // docs/conventions.md's mapping: θ is measured from the body's down axis and the pelvis
  // is the body, so the CGM's hip flexion (thigh relative to pelvis) is θ itself.
  std::mt19937 random(26);
  std::uniform_real_distribution<double> theta(radians(-30), radians(40)),
      zeta(radians(0.5), radians(70)), pitch(radians(-10), radians(20)),
      foot(radians(-30), radians(20));
  const FigureKind figure = FigureKind::Stick;
  Params p = default_params(figure);
  for (int n = 0; n < 50; ++n) {
    PoseAngles pose;
    pose.hip = Vec2(0.3, 0.9);
    pose.pitch = pitch(random);
    pose.feet = true;
    pose.right = {theta(random), zeta(random), foot(random)};
    pose.left = {theta(random), zeta(random), foot(random)};
    const Joints j = pose_joints(figure, p, pose);
    for (Side side : {Side::Right, Side::Left}) {
      const LegAngles& leg = side == Side::Right ? pose.right : pose.left;
      const GaitAngles a = gait_angles(j, side, has_trunk(figure));
      CHECK(at(a, GaitVariable::PelvisTilt) == exactly(pose.pitch));
      CHECK(at(a, GaitVariable::HipFlexion) == exactly(leg.theta));
      CHECK(at(a, GaitVariable::KneeFlexion) == exactly(leg.zeta));
      CHECK(at(a, GaitVariable::AnkleDorsiflexion) ==
            exactly(leg.foot + leg.zeta + pose.pitch - leg.theta));
      for (GaitVariable v :
           {GaitVariable::PelvisObliquity, GaitVariable::PelvisRotation, GaitVariable::HipAbduction,
            GaitVariable::HipRotation, GaitVariable::FootProgression}) {
        CHECK(at(a, v) == exactly(0));
      }
    }
  }
}

TEST_CASE("the columns: the pelvis's three once, then each side's six, named as the issue asks") {
  const auto names = gait_angle_columns();
  CHECK(names.front() == "pelvis_tilt_deg");
  CHECK(names[2] == "pelvis_rotation_deg");
  CHECK(names[3] == "hip_flexion_r_deg");
  CHECK(names[8] == "foot_progression_r_deg");
  CHECK(names[9] == "hip_flexion_l_deg");
  CHECK(names.back() == "foot_progression_l_deg");
  Joints j = standing();
  place_leg(j, Side::Left, at(j, Joint::HipL), down_at(radians(20)), down_at(radians(20)),
            Vec3::UnitX());
  const auto values = gait_angle_values(j, true);
  CHECK(values[3] == exactly(0));   // the right hip
  CHECK(values[9] == exactly(20));  // the left hip, in degrees
}

}  // namespace walk
