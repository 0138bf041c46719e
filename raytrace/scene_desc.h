// What a frame is made of, independent of Embree: the primitives of each time step of
// the shutter, the materials, the ground, the lights and the camera. Embree's scene is
// built from this (scene.h), --dump-scene writes exactly this (scene_json.h), and tests
// build it by hand.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "raytrace/bsdf.h"
#include "raytrace/lights.h"
#include "raytrace/math.h"
#include "raytrace/sky.h"

namespace walk::rt {

struct MaterialDesc {
  std::string name;
  BsdfKind kind = BsdfKind::Diffuse;
  Color color{0.8f};       // albedo, or F0 for metal
  float roughness = 0.5f;  // perceptual, α = roughness²
};

struct SphereDesc {
  Vec3f center;
  float radius;
  int material;
  int part;
};

struct CapsuleDesc {
  Vec3f a, b;
  float radius;
  int material;
  int part;
};

// All primitives at one instant. Every time step of a shutter has the same primitives in
// the same order; only their placement changes.
struct PoseDesc {
  std::vector<SphereDesc> spheres;
  std::vector<CapsuleDesc> capsules;
};

// A planted foot's print on the ground (an option: it shows where the feet stood).
struct Footprint {
  float x, z, radius;
};

struct GroundDesc {
  bool enabled = true;
  float height = 0.0f;
  float checker_size = 0.25f;  // m; 0 gives a plain ground of material_a
  int material_a = 0, material_b = 0;
  std::vector<Footprint> footprints;
  Color footprint_tint{0.35f, 0.3f, 0.28f};  // multiplies the ground's albedo
};

struct CameraDesc {
  Vec3f eye{0.0f, 1.0f, 5.0f}, target{0.0f, 1.0f, 0.0f}, up{0.0f, 1.0f, 0.0f};
  float vfov_degrees = 30.0f;
  float aperture_radius = 0.0f;  // m; 0 is a pinhole
  float focus_distance = 0.0f;   // m; 0 focuses on the target
  // m: the film's height in the world for an orthographic camera (parallel rays along the
  // view, a side view's true proportions); 0 is a perspective camera.
  float ortho_height = 0.0f;
  // The camera's translation (eye and target together) at time steps evenly spaced over
  // the shutter, like SceneDesc::poses, so a camera tracking a moving figure moves while
  // the shutter is open; empty: the camera stands still.
  std::vector<Vec3f> travel;
};

struct SceneDesc {
  // One pose: a sharp frame. Several: time steps evenly spaced over the shutter [0, 1].
  std::vector<PoseDesc> poses;
  std::vector<MaterialDesc> materials;
  GroundDesc ground;
  SkySettings sky;
  std::optional<SunLight> sun;
  std::vector<RectLight> rect_lights;
  CameraDesc camera;

  // Something moves while the shutter is open: each camera sample draws its time.
  bool blurred() const { return poses.size() > 1 || camera.travel.size() > 1; }
};

}  // namespace walk::rt
