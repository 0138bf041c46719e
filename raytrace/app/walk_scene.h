// From the solver's world to the renderer's: a frame's Shapes become primitives with the
// figure's palette, and a "look" (sky, sun, fill light, ground) completes the scene. The
// drivers add poses and a camera.
#pragma once

#include <array>
#include <vector>

#include "raytrace/scene_desc.h"
#include "solver/model/shapes.h"
#include "solver/model/timeline.h"

namespace walk::rt {

// The solver's Eigen doubles as the renderer's GLM floats: the one place the two meet.
inline Vec3f to_vec3f(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

struct LookSettings {
  SkyKind sky = SkyKind::Daylight;
  float turbidity = 3.0f;
  float sun_elevation_degrees = 42.0f;
  float sun_azimuth_degrees = -35.0f;  // like the camera's: from +z (the walker's right) towards +x
  float sun_radius_degrees = 1.2f;     // the real sun is 0.27°; larger gives softer shadows
  float sun_irradiance = 3.0f;         // 0: no sun
  float sky_intensity = 1.5f;
  bool area_light = false;    // a soft fill panel on the camera's left
  float checker_size = 0.5f;  // m; 0: plain ground
  bool footprints = false;
};

// The primitives of one frame, using materials from `material_offset` on.
PoseDesc to_pose(const Shapes& shapes, int material_offset = 0);

std::array<Vec3f, 2> box_of(const Shapes& shapes);
std::array<Vec3f, 2> box_union(const std::array<Vec3f, 2>& a, const std::array<Vec3f, 2>& b);

// Towards the sun of `look`, unit.
Vec3f sun_direction(const LookSettings& look);

// A sun this low casts a shadow of at most this many figure heights into the frame: lower,
// the frame would be mostly shadow (at 1 degree it is 57 heights long), whose far end the
// sun's penumbra has blurred away anyway.
inline constexpr float kMaxFramedShadow = 3.0f;

// What a camera frames: the eight corners of the figure's `box` and, when `look` has a sun,
// those corners cast along the sun onto the ground at `ground_height`. The shadow of
// anything in the box lies in the hull of the cast corners, so a frame (convex) holding
// them holds the shadow.
std::vector<Vec3f> figure_and_shadow(const std::array<Vec3f, 2>& box, const LookSettings& look,
                                     float ground_height);

// Materials, ground, sky, sun and lights for a figure; no poses and no camera yet.
// `centre` is where the figure stands (the fill light is placed relative to it).
SceneDesc base_scene(FigureKind figure, const LookSettings& look, float ground_height,
                     const Vec3f& centre);

// Where planted feet stood over the whole walk, one print per planting.
std::vector<Footprint> footprints_of(const Timeline& timeline, float radius);

}  // namespace walk::rt
