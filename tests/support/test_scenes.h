// Small hand-built scenes for the renderer's tests: no solver, just primitives, a sky and
// a camera, rendered tiny so the whole suite stays fast.
#pragma once

#include <numeric>

#include "raytrace/renderer.h"

namespace walk::rt::test {

inline MaterialDesc diffuse(Color albedo) {
  return {"diffuse", BsdfKind::Diffuse, albedo, 1.0f};
}

// A sphere with a capsule leaning on it (a concave crease between them), one material.
inline PoseDesc sphere_and_capsule(int material = 0) {
  PoseDesc pose;
  pose.spheres.push_back({{0.0f, 0.5f, 0.0f}, 0.5f, material, 0});
  pose.capsules.push_back({{0.3f, 0.2f, 0.3f}, {0.9f, 1.1f, 0.2f}, 0.18f, material, 1});
  return pose;
}

inline CameraDesc looking_at(Vec3f eye, Vec3f target, float vfov = 40.0f) {
  CameraDesc c;
  c.eye = eye;
  c.target = target;
  c.vfov_degrees = vfov;
  if (std::abs(glm::normalize(target - eye).y) > 0.99f) c.up = {0.0f, 0.0f, -1.0f};
  return c;
}

inline SkySettings uniform_sky(float radiance) {
  SkySettings s;
  s.kind = SkyKind::Uniform;
  s.uniform = Color(radiance);
  return s;
}

inline RenderSettings tiny(int spp, int width = 24, int height = 24) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  s.seed = 7;
  return s;
}

inline double mean_luminance(const Image& image) {
  double sum = 0.0;
  for (const Color& c : image.color) sum += luminance(c);
  return sum / static_cast<double>(image.color.size());
}

// RMSE of luminance between two images of the same size.
inline double rmse(const Image& a, const Image& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.color.size(); ++i) {
    const double d = luminance(a.color[i]) - luminance(b.color[i]);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.color.size()));
}

}  // namespace walk::rt::test
