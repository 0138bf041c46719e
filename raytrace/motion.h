// Motion blur of rigid parts, done the way Embree interpolates instances: each part at
// each time step is a rotation (quaternion, slerped), a translation (lerped) and a length
// scale (lerped) of a prototype. Embree 3.13's own motion blur of round linear curves is
// broken (fixed in 4.0.1), so limbs are blurred as instances built from these placements;
// pose_at() gives the same interpolation as sharp primitives, so a blurred frame can be
// checked against the average of sharp sub-frames.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <utility>
#include <vector>

#include "raytrace/scene_desc.h"

namespace walk::rt {

// p_world = translation + rotation · (scale_y along the local y axis) · p_local.
struct Placement {
  Vec3f translation;
  glm::quat rotation;
  float scale_y;
};

// The prototype of a capsule: from the origin along local +y, its first time step's length.
struct CapsulePrototype {
  float length;
  float radius;
};

CapsulePrototype capsule_prototype(const std::vector<PoseDesc>& poses, int capsule);
// The capsule's placement at every time step; consecutive quaternions lie in the same
// hemisphere so slerp takes the short way.
std::vector<Placement> capsule_placements(const std::vector<PoseDesc>& poses, int capsule);

// Of `steps` time steps evenly spaced over the shutter, the one starting the interval that
// holds `time` ∈ [0, 1], and the fraction of the way to the next (0 for a single step).
std::pair<int, float> shutter_bracket(size_t steps, float time);

// The pose at shutter time t ∈ [0, 1], interpolated exactly as the instances are.
PoseDesc pose_at(const std::vector<PoseDesc>& poses, float time);

}  // namespace walk::rt
