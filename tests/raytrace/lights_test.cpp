// The sun's disc warp, checked against its closed forms: it stays within the cone, maps the
// square's centre to the sun's centre and its edge to the rim, and is uniform in solid angle
// (its Jacobian, by finite differences, is the cone's solid angle 2π (1 − cos_max)
// everywhere), so the sun's pdf stays 1 / (2π (1 − cos_max)).
#include <catch2/catch.hpp>
#include <cmath>

#include "raytrace/lights.h"
#include "raytrace/sampler.h"

using namespace walk::rt;

TEST_CASE("the sun's concentric cone warp stays in the cone and is uniform in solid angle") {
  for (float cos_max : {std::cos(0.021f), std::cos(0.3f), 0.0f}) {
    const double solid_angle = 2.0 * 3.14159265358979323846 * (1.0 - cos_max);
    const Vec3f centre = sample_cone_concentric({0.5f, 0.5f}, cos_max);
    CHECK(centre.z == Approx(1.0f));
    // The square's edge is the disc's rim.
    for (const Vec2f u : {Vec2f(1.0f, 0.5f), Vec2f(0.0f, 0.3f), Vec2f(0.7f, 1.0f)}) {
      CHECK(sample_cone_concentric(u, cos_max).z == Approx(cos_max).margin(1e-5));
    }
    const double h = 1e-3;
    for (int i = 1; i < 20; ++i) {
      for (int j = 1; j < 20; ++j) {
        const Vec2f u{(float(i) + 0.31f) / 20.0f, (float(j) + 0.57f) / 20.0f};
        if (std::abs(std::abs(u.x - 0.5f) - std::abs(u.y - 0.5f)) < 2e-3f) continue;  // a seam
        const glm::dvec3 w = glm::dvec3(sample_cone_concentric(u, cos_max));
        REQUIRE(glm::length(w) == Approx(1.0).margin(1e-5));
        REQUIRE(w.z >= cos_max - 1e-6);
        auto at = [&](double du, double dv) {
          return glm::dvec3(sample_cone_concentric(
              {static_cast<float>(u.x + du), static_cast<float>(u.y + dv)}, cos_max));
        };
        const glm::dvec3 wu = (at(h, 0) - at(-h, 0)) / (2.0 * h);
        const glm::dvec3 wv = (at(0, h) - at(0, -h)) / (2.0 * h);
        INFO("cos_max " << cos_max << " u " << u.x << "," << u.y);
        // dω = |∂ω/∂u × ∂ω/∂v| du dv, and uniform means dω / (du dv) = the cone's solid angle.
        CHECK(glm::length(glm::cross(wu, wv)) == Approx(solid_angle).epsilon(2e-2));
      }
    }
  }
}
