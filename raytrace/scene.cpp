#include "raytrace/scene.h"

#include <glm/gtc/quaternion.hpp>
#include <stdexcept>
#include <string>

#include "raytrace/motion.h"

namespace walk::rt {

namespace {

constexpr float kGroundExtent = 2000.0f;  // m: the ground reaches the horizon in any shot

void check_device(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("Embree error ") + std::to_string(error) + " in " + what);
  }
}

RTCRay to_rtc(const Ray& ray) {
  RTCRay r;
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.tnear = 0.0f;  // secondary origins are offset instead (see offset_origin)
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.time = ray.time;
  r.tfar = ray.t_max;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
  return r;
}

RTCGeometry new_sphere_points(RTCDevice device, const std::vector<glm::vec4>& points) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* v = static_cast<glm::vec4*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(glm::vec4), points.size()));
  std::copy(points.begin(), points.end(), v);
  rtcCommitGeometry(g);
  return g;
}

// Each capsule is its own one-segment curve: vertices 2i and 2i+1, no neighbours.
RTCGeometry new_capsules(RTCDevice device, const std::vector<glm::vec4>& vertices) {
  const size_t segments = vertices.size() / 2;
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
  auto* v = static_cast<glm::vec4*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(glm::vec4), vertices.size()));
  std::copy(vertices.begin(), vertices.end(), v);
  auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), segments));
  auto* flags = static_cast<unsigned char*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, sizeof(unsigned char), segments));
  for (size_t i = 0; i < segments; ++i) {
    index[i] = static_cast<unsigned>(2 * i);
    flags[i] = 0;  // neither RTC_CURVE_FLAG_NEIGHBOR_LEFT nor _RIGHT: both ends capped
  }
  rtcCommitGeometry(g);
  return g;
}

RTCScene new_scene(RTCDevice device) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  return scene;
}

// A scene holding one geometry: the prototype an instance places.
RTCScene new_prototype(RTCDevice device, RTCGeometry geometry) {
  RTCScene scene = new_scene(device);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  return scene;
}

RTCQuaternionDecomposition decomposition(const Placement& p) {
  RTCQuaternionDecomposition qd;
  rtcInitQuaternionDecomposition(&qd);
  rtcQuaternionDecompositionSetQuaternion(&qd, p.rotation.w, p.rotation.x, p.rotation.y,
                                          p.rotation.z);
  rtcQuaternionDecompositionSetScale(&qd, 1.0f, p.scale_y, 1.0f);
  rtcQuaternionDecompositionSetTranslation(&qd, p.translation.x, p.translation.y, p.translation.z);
  return qd;
}

}  // namespace

EmbreeDevice::EmbreeDevice() : device_(rtcNewDevice(nullptr)) {
  if (!device_) throw std::runtime_error("cannot create an Embree device");
}
EmbreeDevice::~EmbreeDevice() {
  rtcReleaseDevice(device_);
}

Scene::Scene(const EmbreeDevice& device, const SceneDesc& desc)
    : desc_(desc),
      device_(device.get()),
      scene_(new_scene(device_)),
      packet_width_(rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) ? 16
                                                                                              : 8) {
  if (desc_.poses.empty()) desc_.poses.emplace_back();
  for (const MaterialDesc& m : desc_.materials) bsdfs_.emplace_back(m.kind, m.color, m.roughness);
  if (desc_.ground.enabled && !desc_.materials.empty()) {
    // Footprints: the ground's first material, darkened.
    const MaterialDesc& g = desc_.materials.at(desc_.ground.material_a);
    bsdfs_.emplace_back(g.kind, g.color * desc_.ground.footprint_tint, g.roughness);
  }
  if (desc_.blurred()) {
    add_blurred_figure();
  } else {
    add_sharp_figure(desc_.poses.front());
  }
  if (desc_.ground.enabled) add_ground();
  for (size_t i = 0; i < desc_.rect_lights.size(); ++i) {
    const RectLight& r = desc_.rect_lights[i];
    add_quad(r.corner, r.corner + r.edge_u, r.corner + r.edge_u + r.edge_v, r.corner + r.edge_v,
             GeometryRole::Light, static_cast<int>(i));
  }
  rtcCommitScene(scene_);
  check_device(device_, "building the scene");
}

Scene::~Scene() {
  rtcReleaseScene(scene_);
  for (RTCScene s : prototypes_) rtcReleaseScene(s);
}

unsigned Scene::attach(RTCGeometry geometry, GeometryRole role, int index) {
  const unsigned id = rtcAttachGeometry(scene_, geometry);
  if (geometries_.size() <= id) geometries_.resize(id + 1);
  geometries_[id] = {role, index, geometry};
  rtcReleaseGeometry(geometry);  // the scene holds it from here on
  return id;
}

void Scene::add_sharp_figure(const PoseDesc& pose) {
  if (!pose.spheres.empty()) {
    std::vector<glm::vec4> points;
    for (const SphereDesc& s : pose.spheres) points.emplace_back(s.center, s.radius);
    attach(new_sphere_points(device_, points), GeometryRole::Spheres, 0);
  }
  if (!pose.capsules.empty()) {
    std::vector<glm::vec4> vertices;
    for (const CapsuleDesc& c : pose.capsules) {
      vertices.emplace_back(c.a, c.radius);
      vertices.emplace_back(c.b, c.radius);
    }
    attach(new_capsules(device_, vertices), GeometryRole::Capsules, 0);
  }
}

void Scene::add_blurred_figure() {
  const std::vector<PoseDesc>& poses = desc_.poses;
  const auto steps = static_cast<unsigned>(poses.size());
  auto add_instance = [&](RTCScene prototype, GeometryRole role, int index,
                          const std::vector<Placement>& placements) {
    prototypes_.push_back(prototype);
    RTCGeometry instance = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, prototype);
    rtcSetGeometryTimeStepCount(instance, steps);
    for (unsigned k = 0; k < steps; ++k) {
      const RTCQuaternionDecomposition qd = decomposition(placements[k]);
      rtcSetGeometryTransformQuaternion(instance, k, &qd);
    }
    rtcCommitGeometry(instance);
    attach(instance, role, index);
  };
  for (size_t i = 0; i < poses.front().spheres.size(); ++i) {
    const float radius = poses.front().spheres[i].radius;
    RTCScene prototype =
        new_prototype(device_, new_sphere_points(device_, {glm::vec4(0.0f, 0.0f, 0.0f, radius)}));
    std::vector<Placement> placements;
    for (const PoseDesc& pose : poses) {
      placements.push_back({pose.spheres[i].center, glm::quat(1, 0, 0, 0), 1.0f});
    }
    add_instance(prototype, GeometryRole::SphereInstance, static_cast<int>(i), placements);
  }
  for (size_t i = 0; i < poses.front().capsules.size(); ++i) {
    const CapsulePrototype shape = capsule_prototype(poses, static_cast<int>(i));
    RTCScene prototype = new_prototype(
        device_, new_capsules(device_, {glm::vec4(0.0f, 0.0f, 0.0f, shape.radius),
                                        glm::vec4(0.0f, shape.length, 0.0f, shape.radius)}));
    add_instance(prototype, GeometryRole::CapsuleInstance, static_cast<int>(i),
                 capsule_placements(poses, static_cast<int>(i)));
  }
}

void Scene::add_quad(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, const Vec3f& p3,
                     GeometryRole role, int index) {
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_QUAD);
  auto* v = static_cast<Vec3f*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(Vec3f), 4));
  v[0] = p0;
  v[1] = p1;
  v[2] = p2;
  v[3] = p3;
  auto* i = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), 1));
  i[0] = 0;
  i[1] = 1;
  i[2] = 2;
  i[3] = 3;
  rtcCommitGeometry(g);
  attach(g, role, index);
}

void Scene::add_ground() {
  const float h = desc_.ground.height, e = kGroundExtent;
  add_quad({-e, h, -e}, {-e, h, e}, {e, h, e}, {e, h, -e}, GeometryRole::Ground, 0);
}

namespace {
// The fraction of "odd" squares of a unit checkerboard inside a box of width w around p
// (Quílez's analytic box-filtered checker); 0 or 1 as w → 0.
float filtered_checker(float px, float pz, float w) {
  auto edge = [w](float x) {
    auto tri = [](float v) { return std::abs(v - std::floor(v) - 0.5f); };
    return 2.0f * (tri((x - 0.5f * w) * 0.5f) - tri((x + 0.5f * w) * 0.5f)) / w;
  };
  return 0.5f - 0.5f * edge(px) * edge(pz);
}
}  // namespace

void Scene::shade_ground(const Ray& ray, SurfaceHit& hit) const {
  const GroundDesc& g = desc_.ground;
  const Vec3f& p = hit.position;
  hit.index = g.material_a;
  hit.blend = 0.0f;
  for (const Footprint& f : g.footprints) {
    const float dx = p.x - f.x, dz = p.z - f.z;
    if (dx * dx + dz * dz < f.radius * f.radius) {
      hit.index = static_cast<int>(desc_.materials.size());
      return;
    }
  }
  if (g.checker_size <= 0.0f) return;
  // The footprint stretches as the ground turns away from the ray.
  const float cos_theta = std::max(std::abs(ray.direction.y), 0.1f);
  const float footprint = ray.footprint + hit.t * ray.spread;
  const float width = std::max(footprint / cos_theta / g.checker_size, 1e-4f);
  hit.blend = filtered_checker(p.x / g.checker_size, p.z / g.checker_size, width);
}

Bsdf Scene::checker_bsdf(float blend) const {
  const GroundDesc& g = desc_.ground;
  const MaterialDesc& a = desc_.materials[g.material_a];
  const MaterialDesc& b = desc_.materials[g.material_b];
  if (blend >= 1.0f) return bsdfs_[g.material_b];
  if (a.kind == BsdfKind::Diffuse && b.kind == BsdfKind::Diffuse) {
    return Bsdf(BsdfKind::Diffuse, glm::mix(a.color, b.color, blend), 1.0f);
  }
  return bsdfs_[blend < 0.5f ? g.material_a : g.material_b];
}

int Scene::material_of(const RTCHit& hit) const {
  const bool instanced = hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
  const GeometryInfo& info = geometries_[instanced ? hit.instID[0] : hit.geomID];
  const PoseDesc& pose = desc_.poses.front();
  switch (info.role) {
    case GeometryRole::Spheres:
      return pose.spheres[hit.primID].material;
    case GeometryRole::Capsules:
      return pose.capsules[hit.primID].material;
    case GeometryRole::SphereInstance:
      return pose.spheres[info.index].material;
    case GeometryRole::CapsuleInstance:
      return pose.capsules[info.index].material;
    default:
      return info.index;
  }
}

std::optional<SurfaceHit> Scene::intersect(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray = to_rtc(ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  std::optional<SurfaceHit> hit;
  surface_at(ray, rh, hit);
  return hit;
}

void Scene::surface_at(const Ray& ray, const RTCRayHit& rh, std::optional<SurfaceHit>& out) const {
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
    out.reset();
    return;
  }
  // Filled where it lives: a SurfaceHit returned by value and copied in would be read
  // back in wider pieces than it was written, and stall on store forwarding.
  SurfaceHit& hit = out.emplace();
  hit.t = rh.ray.tfar;
  hit.position = ray.origin + hit.t * ray.direction;
  Vec3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  const bool instanced = rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
  const GeometryInfo& info = geometries_[instanced ? rh.hit.instID[0] : rh.hit.geomID];
  if (instanced) {
    // Embree reports instanced normals in object space: take them out by the
    // inverse transpose of the instance's transform at this ray's time.
    float m[12];
    rtcGetGeometryTransform(info.geometry, ray.time, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m);
    const glm::mat3 linear(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
    n = glm::transpose(glm::inverse(linear)) * n;
  }
  n = glm::normalize(n);
  hit.normal = glm::dot(n, ray.direction) > 0.0f ? -n : n;
  switch (info.role) {
    case GeometryRole::Ground:
      hit.kind = SurfaceKind::Ground;
      shade_ground(ray, hit);
      break;
    case GeometryRole::Light:
      hit.kind = SurfaceKind::Light;
      hit.index = info.index;
      break;
    default:
      hit.kind = SurfaceKind::Figure;
      hit.index = material_of(rh.hit);
  }
}

bool Scene::occluded(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = to_rtc(ray);
  rtcOccluded1(scene_, &context, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to −inf on a hit
}

namespace {

// Embree's packet calls for the packet widths we use.
void trace_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                  RTCRayHitNt<8>& packet) {
  rtcIntersect8(valid, scene, context, reinterpret_cast<RTCRayHit8*>(&packet));
}
void trace_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                  RTCRayHitNt<16>& packet) {
  rtcIntersect16(valid, scene, context, reinterpret_cast<RTCRayHit16*>(&packet));
}
void occlude_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                    RTCRayNt<8>& packet) {
  rtcOccluded8(valid, scene, context, reinterpret_cast<RTCRay8*>(&packet));
}
void occlude_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                    RTCRayNt<16>& packet) {
  rtcOccluded16(valid, scene, context, reinterpret_cast<RTCRay16*>(&packet));
}

// Lane k of a packet from one ray, as to_rtc makes a single one. Unused lanes get a copy
// of a used lane's ray, so the packet holds no garbage even where Embree ignores it.
template <int N>
void set_lane(RTCRayNt<N>& packet, int k, const Ray& ray) {
  const RTCRay r = to_rtc(ray);
  packet.org_x[k] = r.org_x, packet.org_y[k] = r.org_y, packet.org_z[k] = r.org_z;
  packet.tnear[k] = r.tnear;
  packet.dir_x[k] = r.dir_x, packet.dir_y[k] = r.dir_y, packet.dir_z[k] = r.dir_z;
  packet.time[k] = r.time, packet.tfar[k] = r.tfar;
  packet.mask[k] = r.mask, packet.id[k] = r.id, packet.flags[k] = r.flags;
}

// The context for packets: Embree's traversal tuned for coherent rays. Measured, it beats
// the default (tuned for incoherent rays) on this small scene for every kind of ray, even
// bounce and sky shadow rays: about 4 % less CPU for a still (/usr/bin/time, A/B).
RTCIntersectContext packet_context() {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  return context;
}

}  // namespace

template <int N>
void Scene::intersect_packets(std::span<const Ray> rays,
                              std::span<std::optional<SurfaceHit>> hits) const {
  RTCIntersectContext context = packet_context();
  for (size_t base = 0; base < rays.size(); base += N) {
    const int lanes = static_cast<int>(std::min<size_t>(N, rays.size() - base));
    alignas(64) RTCRayHitNt<N> packet;
    alignas(64) int valid[N];
    for (int k = 0; k < N; ++k) {
      valid[k] = k < lanes ? -1 : 0;
      set_lane(packet.ray, k, rays[base + (k < lanes ? k : 0)]);
      packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    trace_packet(valid, scene_, &context, packet);
    if (hits.empty()) continue;  // bare traversal (the benchmark's baseline)
    for (int k = 0; k < lanes; ++k) {
      RTCRayHit rh;
      rh.ray.tfar = packet.ray.tfar[k];
      rh.hit.Ng_x = packet.hit.Ng_x[k], rh.hit.Ng_y = packet.hit.Ng_y[k];
      rh.hit.Ng_z = packet.hit.Ng_z[k];
      rh.hit.u = packet.hit.u[k], rh.hit.v = packet.hit.v[k];
      rh.hit.primID = packet.hit.primID[k], rh.hit.geomID = packet.hit.geomID[k];
      rh.hit.instID[0] = packet.hit.instID[0][k];
      surface_at(rays[base + k], rh, hits[base + k]);
    }
  }
}

template <int N>
void Scene::occluded_packets(std::span<const Ray> rays, std::span<uint8_t> blocked) const {
  RTCIntersectContext context = packet_context();
  for (size_t base = 0; base < rays.size(); base += N) {
    const int lanes = static_cast<int>(std::min<size_t>(N, rays.size() - base));
    alignas(64) RTCRayNt<N> packet;
    alignas(64) int valid[N];
    for (int k = 0; k < N; ++k) {
      valid[k] = k < lanes ? -1 : 0;
      set_lane(packet, k, rays[base + (k < lanes ? k : 0)]);
    }
    occlude_packet(valid, scene_, &context, packet);
    if (blocked.empty()) continue;
    for (int k = 0; k < lanes; ++k) blocked[base + k] = packet.tfar[k] < 0.0f;
  }
}

void Scene::intersect(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits) const {
  if (packet_width_ == 16) {
    intersect_packets<16>(rays, hits);
  } else {
    intersect_packets<8>(rays, hits);
  }
}

void Scene::occluded(std::span<const Ray> rays, std::span<uint8_t> blocked) const {
  if (packet_width_ == 16) {
    occluded_packets<16>(rays, blocked);
  } else {
    occluded_packets<8>(rays, blocked);
  }
}

}  // namespace walk::rt
