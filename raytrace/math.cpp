#include "raytrace/math.h"

namespace walk::rt {

Vec3f sample_uniform_sphere(const Vec2f& u) {
  const float z = 1.0f - 2.0f * u.x;
  const float r = safe_sqrt(1.0f - z * z);
  const Vec2f cs = cos_sin_2pi(u.y);
  return {r * cs.x, r * cs.y, z};
}

}  // namespace walk::rt
