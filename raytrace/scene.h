// The Embree side of a frame: one device per process, one scene per frame, committed once
// and traced many times from every thread. Spheres are sphere points; limbs are round
// linear curves with a flags buffer saying "no neighbours", so touching limbs are never
// fused into one tube; the ground is a large quad; area lights are quads too. A blurred
// frame puts each rigid part in its own instance with a transform per time step.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "raytrace/bsdf.h"
#include "raytrace/scene_desc.h"

namespace walk::rt {

class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;
  RTCDevice get() const { return device_; }

 private:
  RTCDevice device_;
};

struct Ray {
  Vec3f origin, direction;
  float t_max;
  float time;  // within the shutter, [0, 1]
  // A camera ray's footprint, one pixel wide, for texture filtering: width = footprint +
  // t · spread at distance t (a cone from a pinhole: footprint 0; parallel rays from an
  // orthographic film: spread 0). Other rays have neither: no filtering.
  float spread = 0.0f;     // width per unit distance
  float footprint = 0.0f;  // width at the origin
};

enum class SurfaceKind { Figure, Ground, Light };

struct SurfaceHit {
  float t;
  Vec3f position;
  Vec3f normal;  // geometric, unit, facing the incoming ray
  SurfaceKind kind;
  int index;           // material (figure, ground) or rect light
  float blend = 0.0f;  // ground: the share of material_b under the footprint
};

class Scene {
 public:
  Scene(const EmbreeDevice& device, const SceneDesc& desc);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  std::optional<SurfaceHit> intersect(const Ray& ray) const;
  bool occluded(const Ray& ray) const;
  // The same for many rays at once, in Embree's SIMD packets (16 lanes where the CPU has
  // AVX-512, else 8). One bounce's rays of neighbouring paths traverse the same nodes:
  // replaying the bench's recorded rays grouped by bounce, packets of 8 were 1.5x and of
  // 16 1.7x faster per ray than one ray at a time. Empty `hits` or `blocked`: Embree's
  // packet calls alone, nothing made of what they find (the benchmark's packet baseline).
  void intersect(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits) const;
  void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked) const;
  int packet_width() const { return packet_width_; }
  void set_packet_width(int width) { packet_width_ = width == 16 ? 16 : 8; }  // tests, bench

  // The surface at a hit: a figure's material, or the ground's checker filtered over the
  // ray's footprint (far squares average to grey instead of flickering between samples).
  // Inline for the common case, a material as it is (the call and its result passed back
  // through memory stalled every hit on store forwarding).
  Bsdf bsdf(const SurfaceHit& hit) const {
    if (hit.kind != SurfaceKind::Ground || hit.blend <= 0.0f) return bsdfs_[hit.index];
    return checker_bsdf(hit.blend);
  }
  const SceneDesc& desc() const { return desc_; }
  RTCScene handle() const { return scene_; }  // for the raw-Embree benchmark

  // A point just off the surface on the side `direction` leaves into: secondary rays
  // start here, so they cannot hit the surface they leave. Inline: every shadow and
  // bounce ray takes one, and a call per ray cost more than the arithmetic.
  static Vec3f offset_origin(const Vec3f& p, const Vec3f& normal, const Vec3f& direction) {
    const float scale = std::max({1.0f, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    const float epsilon = 1e-4f * scale;
    return p + (glm::dot(direction, normal) >= 0.0f ? epsilon : -epsilon) * normal;
  }

 private:
  enum class GeometryRole { Spheres, Capsules, SphereInstance, CapsuleInstance, Ground, Light };
  struct GeometryInfo {
    GeometryRole role;
    int index;  // primitive index (instances), light index, or unused
    RTCGeometry geometry;
  };

  void add_sharp_figure(const PoseDesc& pose);
  void add_blurred_figure();
  void add_ground();
  void add_quad(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, const Vec3f& p3,
                GeometryRole role, int index);
  unsigned attach(RTCGeometry geometry, GeometryRole role, int index);
  int material_of(const RTCHit& hit) const;
  void surface_at(const Ray& ray, const RTCRayHit& rh, std::optional<SurfaceHit>& out) const;
  template <int N>
  void intersect_packets(std::span<const Ray> rays,
                         std::span<std::optional<SurfaceHit>> hits) const;
  template <int N>
  void occluded_packets(std::span<const Ray> rays, std::span<uint8_t> blocked) const;
  void shade_ground(const Ray& ray, SurfaceHit& hit) const;
  // The ground's two materials mixed, `blend` of material_b (0 < blend).
  Bsdf checker_bsdf(float blend) const;

  SceneDesc desc_;
  RTCDevice device_;
  RTCScene scene_;
  int packet_width_;
  std::vector<RTCScene> prototypes_;      // one small scene per blurred part
  std::vector<GeometryInfo> geometries_;  // by geomID in scene_
  std::vector<Bsdf> bsdfs_;
};

}  // namespace walk::rt
