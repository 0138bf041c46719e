#include "raytrace/app/walk_scene.h"

#include "raytrace/app/palette.h"

namespace walk::rt {

PoseDesc to_pose(const Shapes& shapes, int material_offset) {
  PoseDesc pose;
  for (const Sphere& s : shapes.spheres) {
    pose.spheres.push_back({to_vec3f(s.center), static_cast<float>(s.radius),
                            static_cast<int>(s.material) + material_offset, s.part});
  }
  for (const Capsule& c : shapes.capsules) {
    pose.capsules.push_back({to_vec3f(c.a), to_vec3f(c.b), static_cast<float>(c.radius),
                             static_cast<int>(c.material) + material_offset, c.part});
  }
  return pose;
}

std::array<Vec3f, 2> box_of(const Shapes& shapes) {
  const std::array<Vec3, 2> b = bounds(shapes);
  return {to_vec3f(b[0]), to_vec3f(b[1])};
}

std::array<Vec3f, 2> box_union(const std::array<Vec3f, 2>& a, const std::array<Vec3f, 2>& b) {
  return {glm::min(a[0], b[0]), glm::max(a[1], b[1])};
}

namespace {
Vec3f direction_from(float azimuth_degrees, float elevation_degrees) {
  const float az = glm::radians(azimuth_degrees), el = glm::radians(elevation_degrees);
  return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}
}  // namespace

Vec3f sun_direction(const LookSettings& look) {
  return direction_from(look.sun_azimuth_degrees, look.sun_elevation_degrees);
}

std::vector<Vec3f> figure_and_shadow(const std::array<Vec3f, 2>& box, const LookSettings& look,
                                     float ground_height) {
  std::vector<Vec3f> points;
  for (int c = 0; c < 8; ++c)
    points.push_back({box[c & 1].x, box[(c >> 1) & 1].y, box[(c >> 2) & 1].z});
  if (look.sun_irradiance <= 0.0f) return points;
  const Vec3f sun = sun_direction(look);
  // Ground metres of shadow per metre of height, capped (kMaxFramedShadow).
  Vec3f along = Vec3f(-sun.x, 0.0f, -sun.z) / sun.y;
  if (const float l = glm::length(along); l > kMaxFramedShadow) along *= kMaxFramedShadow / l;
  for (int c = 0; c < 8; ++c) {
    const Vec3f p = points[size_t(c)];
    const float above = std::max(p.y - ground_height, 0.0f);
    points.push_back(Vec3f(p.x, ground_height, p.z) + above * along);
  }
  return points;
}

SceneDesc base_scene(FigureKind figure, const LookSettings& look, float ground_height,
                     const Vec3f& centre) {
  SceneDesc desc;
  desc.materials = figure_palette(figure);
  desc.ground.height = ground_height;
  desc.ground.checker_size = look.checker_size;
  desc.ground.material_a = kGroundMaterialA;
  desc.ground.material_b = kGroundMaterialB;

  const Vec3f sun_direction = walk::rt::sun_direction(look);
  desc.sky.kind = look.sky;
  desc.sky.turbidity = look.turbidity;
  desc.sky.sun_direction = sun_direction;
  // The daylight model is in kcd/m² and a clear day's sun gives ~100 klx: one unit of
  // irradiance per 33 klx keeps the sky's share of the light what it is outdoors.
  desc.sky.scale = 0.01f * look.sky_intensity * std::max(look.sun_irradiance, 1.0f);
  desc.sky.uniform *= look.sky_intensity * 0.3f;
  desc.sky.zenith *= look.sky_intensity * 0.5f;
  desc.sky.horizon *= look.sky_intensity * 0.5f;
  if (look.sun_irradiance > 0.0f) {
    SunLight sun;
    sun.direction = sun_direction;
    sun.angular_radius = glm::radians(look.sun_radius_degrees);
    // Slightly warm, as sunlight through some atmosphere is.
    sun.irradiance = look.sun_irradiance * Color(1.0f, 0.93f, 0.84f);
    desc.sun = sun;
  }
  if (look.area_light) {
    // A 2 m square panel left of and above the figure, facing it.
    RectLight panel;
    const Vec3f to_panel = direction_from(-70.0f, 35.0f);
    const Vec3f c = centre + 3.5f * to_panel;
    const Vec3f u = glm::normalize(glm::cross(Vec3f(0.0f, 1.0f, 0.0f), -to_panel));
    const Vec3f v = glm::cross(-to_panel, u);
    panel.corner = c - u - v;
    panel.edge_u = 2.0f * u;
    panel.edge_v = 2.0f * v;
    if (glm::dot(panel.normal(), centre - c) < 0.0f) std::swap(panel.edge_u, panel.edge_v);
    panel.radiance = Color(1.2f);
    desc.rect_lights.push_back(panel);
  }
  return desc;
}

std::vector<Footprint> footprints_of(const Timeline& timeline, float radius) {
  std::vector<Footprint> prints;
  bool was_planted[2] = {false, false};
  for (const Frame& f : timeline.frames) {
    const bool planted[2] = {f.planted_right, f.planted_left};
    const Joint feet[2] = {Joint::FootR, Joint::FootL};
    for (int side = 0; side < 2; ++side) {
      if (planted[side] && !was_planted[side]) {
        const Vec3& p = at(f.joints, feet[side]);
        prints.push_back({static_cast<float>(p.x()), static_cast<float>(p.z()), radius});
      }
      was_planted[side] = planted[side];
    }
  }
  return prints;
}

}  // namespace walk::rt
