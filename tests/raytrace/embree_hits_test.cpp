// Embree's spheres (sphere points) and capsules (round linear curves, no neighbours)
// must be the shapes the solver means: on 10,000 random rays each, Embree's nearest hit
// equals an exact ray–sphere / ray–capsule intersection computed in double precision,
// both one ray at a time and in the SIMD packets the integrator traces, and a shadow
// ray is blocked exactly when the exact hit is nearer than its end.
#include <catch2/catch.hpp>
#include <random>

#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {

using D3 = glm::dvec3;
constexpr double kMiss = std::numeric_limits<double>::infinity();

double hit_sphere(const D3& o, const D3& d, const D3& c, double r) {
  const D3 oc = o - c;
  const double b = glm::dot(oc, d), q = glm::dot(oc, oc) - r * r;
  const double h = b * b - q;
  if (h < 0.0) return kMiss;
  const double t = -b - std::sqrt(h);
  return t > 0.0 ? t : kMiss;
}

// The capsule as the union of a cylinder and its two end spheres (Quílez's form).
double hit_capsule(const D3& o, const D3& d, const D3& pa, const D3& pb, double r) {
  const D3 ba = pb - pa, oa = o - pa;
  const double baba = glm::dot(ba, ba), bard = glm::dot(ba, d), baoa = glm::dot(ba, oa);
  const double rdoa = glm::dot(d, oa), oaoa = glm::dot(oa, oa);
  const double a = baba - bard * bard;
  const double b = baba * rdoa - baoa * bard;
  const double c = baba * oaoa - baoa * baoa - r * r * baba;
  const double h = b * b - a * c;
  if (h < 0.0) return kMiss;
  const double t = (-b - std::sqrt(h)) / a;
  const double y = baoa + t * bard;
  if (y > 0.0 && y < baba) return t > 0.0 ? t : kMiss;
  const D3 oc = y <= 0.0 ? oa : o - pb;
  const double b2 = glm::dot(d, oc), c2 = glm::dot(oc, oc) - r * r;
  const double h2 = b2 * b2 - c2;
  if (h2 <= 0.0) return kMiss;
  const double t2 = -b2 - std::sqrt(h2);
  return t2 > 0.0 ? t2 : kMiss;
}

struct Agreement {
  int rays = 0, hits = 0, disagreements = 0;
  double worst_relative_t = 0.0;
  // The same rays in packets (Scene::intersect / occluded on a span).
  int packet_disagreements = 0, shadow_disagreements = 0;
  double worst_packet_relative_t = 0.0;
};

Agreement compare(const PoseDesc& pose, std::mt19937& rng) {
  SceneDesc desc;
  desc.poses = {pose};
  desc.materials = {diffuse(Color(0.5f))};
  desc.ground.enabled = false;
  const EmbreeDevice device;
  Scene scene(device, desc);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Agreement result;
  std::vector<Ray> rays, shadow_rays;
  std::vector<double> exacts;
  for (int i = 0; i < 10000; ++i) {
    const Vec3f origin = 4.0f * sample_uniform_sphere({u(rng), u(rng)});
    const Vec3f aim{2.0f * u(rng) - 1.0f, 2.0f * u(rng) - 1.0f, 2.0f * u(rng) - 1.0f};
    const Vec3f dir = glm::normalize(aim - origin);
    rays.push_back({origin, dir, std::numeric_limits<float>::infinity(), 0.0f});
    shadow_rays.push_back({origin, dir, 8.0f * u(rng), 0.0f});  // ends before or after the hit
    const D3 o(origin), d(dir);
    double exact = kMiss;
    for (const SphereDesc& s : pose.spheres)
      exact = std::min(exact, hit_sphere(o, d, D3(s.center), s.radius));
    for (const CapsuleDesc& c : pose.capsules) {
      exact = std::min(exact, hit_capsule(o, d, D3(c.a), D3(c.b), c.radius));
    }
    exacts.push_back(exact);
    const auto hit = scene.intersect(rays.back());
    ++result.rays;
    if (hit.has_value() != (exact < kMiss)) {
      ++result.disagreements;
      continue;
    }
    if (!hit) continue;
    ++result.hits;
    result.worst_relative_t = std::max(result.worst_relative_t, std::abs(hit->t - exact) / exact);
  }
  // Both packet widths, whichever this CPU prefers.
  for (const int width : {8, 16}) {
    scene.set_packet_width(width);
    std::vector<std::optional<SurfaceHit>> hits(rays.size());
    scene.intersect(rays, hits);
    std::vector<uint8_t> blocked(shadow_rays.size());
    scene.occluded(shadow_rays, blocked);
    for (size_t i = 0; i < rays.size(); ++i) {
      const double exact = exacts[i];
      if (hits[i].has_value() != (exact < kMiss)) {
        ++result.packet_disagreements;
      } else if (hits[i]) {
        result.worst_packet_relative_t =
            std::max(result.worst_packet_relative_t, std::abs(hits[i]->t - exact) / exact);
      }
      if ((blocked[i] != 0) != (exact < shadow_rays[i].t_max)) ++result.shadow_disagreements;
    }
  }
  return result;
}

}  // namespace

TEST_CASE("Embree sphere hits equal analytic ray-sphere hits on 10,000 rays") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-0.8f, 0.8f), r(0.05f, 0.35f);
  PoseDesc pose;
  for (int i = 0; i < 12; ++i) pose.spheres.push_back({{u(rng), u(rng), u(rng)}, r(rng), 0, i});
  const Agreement a = compare(pose, rng);
  INFO("hits " << a.hits << ", disagreements " << a.disagreements << ", worst |Δt|/t "
               << a.worst_relative_t);
  INFO("packets: disagreements " << a.packet_disagreements << ", worst |Δt|/t "
                                 << a.worst_packet_relative_t << "; shadow disagreements "
                                 << a.shadow_disagreements);
  CHECK(a.hits > 2000);         // enough rays hit for the comparison to mean something
  CHECK(a.disagreements <= 5);  // grazing rays only
  CHECK(a.worst_relative_t < 1e-4);
  CHECK(a.packet_disagreements <= 5);
  CHECK(a.worst_packet_relative_t < 1e-4);
  CHECK(a.shadow_disagreements <= 5);
}

TEST_CASE("Embree capsule hits equal analytic ray-capsule hits on 10,000 rays") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-0.8f, 0.8f), r(0.04f, 0.2f);
  PoseDesc pose;
  for (int i = 0; i < 10; ++i) {
    pose.capsules.push_back({{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, r(rng), 0, i});
  }
  const Agreement a = compare(pose, rng);
  INFO("hits " << a.hits << ", disagreements " << a.disagreements << ", worst |Δt|/t "
               << a.worst_relative_t);
  INFO("packets: disagreements " << a.packet_disagreements << ", worst |Δt|/t "
                                 << a.worst_packet_relative_t << "; shadow disagreements "
                                 << a.shadow_disagreements);
  CHECK(a.hits > 2000);
  CHECK(a.disagreements <= 5);
  CHECK(a.worst_relative_t < 1e-3);
  CHECK(a.packet_disagreements <= 5);
  CHECK(a.worst_packet_relative_t < 1e-3);
  CHECK(a.shadow_disagreements <= 5);
}
