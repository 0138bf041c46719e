// The model's conventions, written once (docs/conventions.md explains them with figures).
//
//  * Units: metres and seconds. Angles are degrees in files and on the command line and
//    radians everywhere inside the code; convert only at the edges with radians()/degrees().
//  * World frame: x forward (the walking direction), y up (the ground is y = 0), z to the
//    walker's right. Sagittal (2-D) quantities are (x, y). Step k starts with the hip
//    midpoint at x = k·s; the first step starts at x = 0.
//  * Hip angle θ: the thigh measured from the body's down axis, forward positive.
//    Knee bend ζ ≥ 0: the shin points along θ − ζ (the knee only bends backward).
#pragma once

#include <Eigen/Core>
#include <numbers>

namespace walk {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;

inline constexpr double kPi = std::numbers::pi;

constexpr double radians(double degrees) {
  return degrees * (kPi / 180.0);
}
constexpr double degrees(double radians) {
  return radians * (180.0 / kPi);
}

// A unit vector at angle `angle` from straight down, rotated toward +x (forward):
// the direction of a limb whose angle is measured like θ.
inline Vec2 down_rotated(double angle) {
  return {std::sin(angle), -std::cos(angle)};
}

// Lifts a sagittal point into 3-D at lateral offset z (z > 0 is the walker's right).
inline Vec3 lift_to_3d(const Vec2& p, double z) {
  return {p.x(), p.y(), z};
}

enum class Side { Right, Left };
inline Side other(Side side) {
  return side == Side::Right ? Side::Left : Side::Right;
}
inline const char* side_letter(Side side) {
  return side == Side::Right ? "R" : "L";
}
// Lateral sign of a side: the right hip sits at z = +a/2, the left at z = −a/2.
inline double lateral_sign(Side side) {
  return side == Side::Right ? 1.0 : -1.0;
}

}  // namespace walk
