#include "raytrace/motion.h"

#include <stdexcept>

namespace walk::rt {

namespace {

// A rotation taking +y to `axis` that is well-conditioned for every axis (limbs mostly
// point down, where the shortest arc from +y is singular).
glm::quat rotation_to_axis(const Vec3f& axis) {
  const ShadingFrame frame(axis);  // n = axis; s, t complete it
  // Columns: local x → s, local y → axis, local z → completes a right-handed basis.
  const glm::mat3 m(frame.s, frame.n, glm::cross(frame.s, frame.n));
  return glm::normalize(glm::quat_cast(m));
}

Vec3f direction(const CapsuleDesc& c) {
  const Vec3f d = c.b - c.a;
  const float len = glm::length(d);
  return len > 0.0f ? d / len : Vec3f(0.0f, 1.0f, 0.0f);
}

}  // namespace

CapsulePrototype capsule_prototype(const std::vector<PoseDesc>& poses, int capsule) {
  const CapsuleDesc& c = poses.front().capsules[capsule];
  return {std::max(glm::length(c.b - c.a), 1e-6f), c.radius};
}

std::vector<Placement> capsule_placements(const std::vector<PoseDesc>& poses, int capsule) {
  const float length0 = capsule_prototype(poses, capsule).length;
  std::vector<Placement> placements;
  glm::quat previous = rotation_to_axis(direction(poses.front().capsules[capsule]));
  for (const PoseDesc& pose : poses) {
    const CapsuleDesc& c = pose.capsules[capsule];
    const Vec3f d = direction(c);
    // Rotate the previous step's frame by the shortest arc to the new axis: no twist.
    const Vec3f previous_axis = previous * Vec3f(0.0f, 1.0f, 0.0f);
    glm::quat q = glm::normalize(glm::rotation(previous_axis, d) * previous);
    if (glm::dot(q, previous) < 0.0f) q = -q;
    placements.push_back({c.a, q, glm::length(c.b - c.a) / length0});
    previous = q;
  }
  return placements;
}

std::pair<int, float> shutter_bracket(size_t steps, float time) {
  if (steps <= 1) return {0, 0.0f};
  const float x = std::clamp(time, 0.0f, 1.0f) * static_cast<float>(steps - 1);
  const int i = std::min(static_cast<int>(x), static_cast<int>(steps) - 2);
  return {i, x - static_cast<float>(i)};
}

PoseDesc pose_at(const std::vector<PoseDesc>& poses, float time) {
  if (poses.empty()) throw std::logic_error("pose_at: no poses");
  const auto [i, f] = shutter_bracket(poses.size(), time);
  if (poses.size() == 1) return poses.front();
  PoseDesc out = poses[i];
  for (size_t s = 0; s < out.spheres.size(); ++s) {
    out.spheres[s].center = glm::mix(poses[i].spheres[s].center, poses[i + 1].spheres[s].center, f);
  }
  for (size_t c = 0; c < out.capsules.size(); ++c) {
    const std::vector<Placement> p = capsule_placements(poses, static_cast<int>(c));
    const float length0 = capsule_prototype(poses, static_cast<int>(c)).length;
    const Vec3f a = glm::mix(p[i].translation, p[i + 1].translation, f);
    const glm::quat q = glm::slerp(p[i].rotation, p[i + 1].rotation, f);
    const float scale = glm::mix(p[i].scale_y, p[i + 1].scale_y, f);
    out.capsules[c].a = a;
    out.capsules[c].b = a + q * Vec3f(0.0f, length0 * scale, 0.0f);
  }
  return out;
}

}  // namespace walk::rt
