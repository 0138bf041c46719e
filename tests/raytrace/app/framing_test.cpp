// Framing that keeps the shadow (issue 29): turntables, stills and sequence frames hold
// the figure's box and its shadow on the ground, cast along the sun, with a margin. The
// test projects the corners with the camera each scene carries, by the pinhole's own
// geometry, not through the framing code.
#include <catch2/catch.hpp>

#include <cmath>

#include "raytrace/app/drivers.h"
#include "raytrace/app/job.h"

using namespace walk::rt;

namespace {

constexpr int kWidth = 320, kHeight = 180;

// Where `p` lands on the film of `c`, in [-1, 1] across each side; nothing when behind it.
std::optional<std::array<float, 2>> film_position(const CameraDesc& c, const Vec3f& p) {
  const Vec3f forward = glm::normalize(c.target - c.eye);
  const Vec3f right = glm::normalize(glm::cross(forward, c.up));
  const Vec3f up = glm::cross(right, forward);
  const Vec3f q = p - c.eye;
  const float depth = glm::dot(q, forward);
  if (depth <= 0.0f) return std::nullopt;
  const float tan_v = std::tan(glm::radians(c.vfov_degrees) * 0.5f);
  const float aspect = float(kWidth) / float(kHeight);
  return std::array<float, 2>{glm::dot(q, right) / (depth * tan_v * aspect),
                              glm::dot(q, up) / (depth * tan_v)};
}

// The box's corners and their shadows on the ground, cast along the scene's sun.
std::vector<Vec3f> box_and_shadow(const std::array<Vec3f, 2>& box, const SceneDesc& desc) {
  REQUIRE(desc.sun.has_value());
  const Vec3f sun = desc.sun->direction;
  const float ground = desc.ground.height;
  std::vector<Vec3f> points;
  for (int c = 0; c < 8; ++c) {
    const Vec3f p{box[c & 1].x, box[(c >> 1) & 1].y, box[(c >> 2) & 1].z};
    points.push_back(p);
    points.push_back(p - sun * ((p.y - ground) / sun.y));
  }
  return points;
}

// Every point in the frame, at least `margin` of the frame's side from each edge.
void check_inside(const CameraDesc& camera, const std::vector<Vec3f>& points, float margin) {
  for (const Vec3f& p : points) {
    INFO("point " << p.x << " " << p.y << " " << p.z);
    const auto at = film_position(camera, p);
    REQUIRE(at.has_value());
    CHECK(std::abs((*at)[0]) <= 1.0f - 2.0f * margin);
    CHECK(std::abs((*at)[1]) <= 1.0f - 2.0f * margin);
  }
}

}  // namespace

TEST_CASE("framing: the shadow's corners are cast along the sun, a low sun's capped") {
  LookSettings look;
  look.sun_azimuth_degrees = 0.0f;  // the sun towards +z, 45 degrees up
  look.sun_elevation_degrees = 45.0f;
  const std::array<Vec3f, 2> box{Vec3f(-0.2f, 0.0f, -0.1f), Vec3f(0.2f, 1.0f, 0.1f)};
  const std::vector<Vec3f> points = figure_and_shadow(box, look, 0.0f);
  REQUIRE(points.size() == 16);
  // The top corner (0.2, 1, 0.1) falls 1 m towards -z, on the ground.
  const Vec3f cast = points[8 + 7];
  CHECK(cast.x == Approx(0.2f));
  CHECK(cast.y == Approx(0.0f).margin(1e-6));
  CHECK(cast.z == Approx(-0.9f));
  look.sun_elevation_degrees = 2.0f;  // 28.6 heights long, framed as kMaxFramedShadow
  CHECK(figure_and_shadow(box, look, 0.0f)[15].z == Approx(0.1f - kMaxFramedShadow));
  look.sun_irradiance = 0.0f;  // no sun, no shadow to frame
  CHECK(figure_and_shadow(box, look, 0.0f).size() == 8);
}

TEST_CASE("framing: every turntable frame, the still and each sequence frame hold the shadow") {
  RenderOptions options;
  options.turntable_frames = 8;
  const Walk walk = solve_for_render(options);
  const std::optional<SceneFile> none;
  const JobContext ctx{options, walk, none, kWidth, kHeight};
  // 4 % of the frame's side to spare: a foot, a corner of the figure's box, never closer.
  constexpr float kMargin = 0.04f;
  SECTION("turntable") {
    const int frame = ctx.chosen_frame();
    for (const ImageJob& job : turntable_jobs(ctx)) {
      INFO("turntable frame " << job.number);
      const SceneDesc desc = job.scene();
      check_inside(desc.camera, box_and_shadow(box_of(walk.shapes[size_t(frame)]), desc), kMargin);
    }
  }
  SECTION("still") {
    const SceneDesc desc = still_jobs(ctx).front().scene();
    check_inside(desc.camera, box_and_shadow(box_of(walk.shapes[size_t(ctx.chosen_frame())]), desc),
                 kMargin);
  }
  SECTION("sequence") {
    for (const ImageJob& job : sequence_jobs(ctx)) {
      INFO("sequence frame " << job.number);
      const SceneDesc desc = job.scene();
      check_inside(desc.camera, box_and_shadow(box_of(walk.shapes[size_t(job.number)]), desc),
                   kMargin);
    }
  }
}
