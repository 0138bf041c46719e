#include "solver/model/ground.h"

#include <cmath>
#include <string>

#include "solver/base/input_error.h"
#include "solver/model/shapes.h"

namespace walk {

namespace {

bool is_arm(std::string_view part) {
  return part.find("arm") != std::string_view::npos ||
         part.find("elbow") != std::string_view::npos ||
         part.find("hand") != std::string_view::npos;
}

[[noreturn]] void refuse(const Timeline& tl, const Frame& f, std::string_view part, double depth) {
  const std::string where = describe_frame(f.state, f.step, f.frame_in_state, f.frames_in_state) +
                            " (alpha = " + format_number(std::round(degrees(f.alpha) * 100) / 100) +
                            "°)";
  const bool natural = tl.spec.gait == Gait::Natural;
  const bool body_sphere = !traits(tl.spec.figure).torso;
  std::string advice;
  if (is_arm(part)) {
    advice = "shorten upper_arm or forearm, or make arm_swing smaller";
  } else if (natural) {
    // The natural walk's hip stays near its standing height: what reaches the ground is the
    // body sphere, or a swinging foot that scuffs.
    advice = body_sphere ? "make w smaller than the hip height, or knee_swing larger"
                         : "make knee_swing larger, or foot_length or ankle_height smaller";
  } else {
    advice = std::string("the body falls too deep: make c1 and c2 closer to 0, or s smaller") +
             (body_sphere ? ", or w smaller" : "");
  }
  throw InputError("the walk goes below the ground: in " + where + " the " + std::string(part) +
                   " is " + format_number(depth, 3) + " m below it; " + advice);
}

}  // namespace

void require_above_ground(const Timeline& tl) {
  const Params& p = tl.spec.params;
  const double tolerance = 1e-9 * p.L;
  for (const Frame& f : tl.frames) {
    for (int j = 0; j < kJointCount; ++j) {
      const double y = f.joints[static_cast<size_t>(j)].y();
      if (y < -tolerance) refuse(tl, f, joint_name(static_cast<Joint>(j)), -y);
    }
    const Shapes shapes = make_shapes(tl.spec.figure, p, f);
    const double ground = shapes.ground.height;
    for (const Sphere& s : shapes.spheres) {
      const double bottom = s.center.y() - s.radius;
      if (bottom < ground - tolerance) refuse(tl, f, material_name(s.material), ground - bottom);
    }
    for (const Capsule& c : shapes.capsules) {
      const double bottom = std::min(c.a.y(), c.b.y()) - c.radius;
      if (bottom < ground - tolerance) refuse(tl, f, material_name(c.material), ground - bottom);
    }
  }
}

}  // namespace walk
