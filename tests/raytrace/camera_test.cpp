// The camera against a hand-computed projection: a point projected by the pinhole model
// (x = w/2 (1 + (p·r)/(p·f)/tan_h), y = h/2 (1 − (p·u)/(p·f)/tan_v)) lies on the ray
// through that film position; a thin lens's rays through one film point all meet on the
// focal plane; and frame_box keeps a box's corners inside the frame.
#include <catch2/catch.hpp>
#include <random>

#include "raytrace/camera.h"

using namespace walk::rt;

namespace {
constexpr int kWidth = 320, kHeight = 180;

struct Projection {
  Vec3f eye, forward, right, up;
  float tan_v, tan_h;

  explicit Projection(const CameraDesc& c)
      : eye(c.eye),
        forward(glm::normalize(c.target - c.eye)),
        right(glm::normalize(glm::cross(forward, c.up))),
        up(glm::cross(right, forward)),
        tan_v(std::tan(glm::radians(c.vfov_degrees) / 2.0f)),
        tan_h(tan_v * kWidth / kHeight) {}
  Vec2f film(const Vec3f& p) const {
    const Vec3f q = p - eye;
    const float depth = glm::dot(q, forward);
    return {0.5f * kWidth * (1.0f + glm::dot(q, right) / depth / tan_h),
            0.5f * kHeight * (1.0f - glm::dot(q, up) / depth / tan_v)};
  }
};

float distance_to_ray(const Ray& ray, const Vec3f& p) {
  const Vec3f q = p - ray.origin;
  return glm::length(q - glm::dot(q, ray.direction) * ray.direction);
}

CameraDesc oblique_camera() {
  CameraDesc c;
  c.eye = {2.0f, 1.5f, 4.0f};
  c.target = {0.2f, 0.8f, 0.0f};
  c.vfov_degrees = 35.0f;
  return c;
}
}  // namespace

TEST_CASE("camera: the centre ray looks at the target, the corner ray is hand-computed") {
  CameraDesc c;
  c.eye = {0.0f, 1.0f, 5.0f};
  c.target = {0.0f, 1.0f, 0.0f};
  c.vfov_degrees = 30.0f;
  const Camera camera(c, kWidth, kHeight);
  const Ray centre = camera.generate({kWidth / 2.0f, kHeight / 2.0f}, {0.5f, 0.5f}, 0.25f);
  CHECK(centre.origin == c.eye);
  CHECK(centre.direction.z == Approx(-1.0f));
  CHECK(centre.time == 0.25f);
  // Looking down −z with y up, right is +x: the top-left corner is (−tan_h, tan_v, −1).
  const float tan_v = std::tan(glm::radians(15.0f)), tan_h = tan_v * kWidth / kHeight;
  const Vec3f corner = glm::normalize(Vec3f(-tan_h, tan_v, -1.0f));
  const Ray top_left = camera.generate({0.0f, 0.0f}, {0.5f, 0.5f}, 0.0f);
  CHECK(glm::length(top_left.direction - corner) < 1e-5f);
  CHECK(top_left.spread == Approx(2.0f * tan_v / kHeight));
}

TEST_CASE("camera: a pinhole ray passes through the point whose projection it was given") {
  const CameraDesc c = oblique_camera();
  const Camera camera(c, kWidth, kHeight);
  const Projection projection(c);
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (int k = 0; k < 200; ++k) {
    const Vec3f p = c.target + Vec3f(uniform(rng), uniform(rng), uniform(rng));
    const Ray ray = camera.generate(projection.film(p), {0.3f, 0.7f}, 0.0f);
    CHECK(glm::length(ray.direction) == Approx(1.0f));
    CHECK(distance_to_ray(ray, p) < 1e-4f * glm::length(p - c.eye));
    CHECK(glm::dot(p - ray.origin, ray.direction) > 0.0f);
  }
}

TEST_CASE("camera: thin-lens rays start on the aperture and meet on the focal plane") {
  CameraDesc c = oblique_camera();
  c.aperture_radius = 0.05f;
  c.focus_distance = 3.0f;
  const Camera camera(c, kWidth, kHeight);
  CHECK(camera.has_lens());
  const Projection projection(c);
  // A point on the focal plane (depth 3 along the view axis) is in focus: every lens
  // sample's ray through its projection passes through it.
  const Vec3f in_focus =
      c.eye + 3.0f * projection.forward + 0.4f * projection.right - 0.2f * projection.up;
  const Vec2f film = projection.film(in_focus);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  float widest = 0.0f;
  for (int k = 0; k < 200; ++k) {
    const Ray ray = camera.generate(film, {uniform(rng), uniform(rng)}, 0.0f);
    const Vec3f offset = ray.origin - c.eye;
    CHECK(std::abs(glm::dot(offset, projection.forward)) < 1e-5f);  // on the lens plane
    CHECK(glm::length(offset) <= 0.05f + 1e-5f);
    widest = std::max(widest, glm::length(offset));
    CHECK(distance_to_ray(ray, in_focus) < 1e-4f);
  }
  CHECK(widest > 0.04f);  // the lens is used, not just its centre
  // A point off the focal plane is blurred: some lens rays miss it by a visible amount.
  const Vec3f near_point = c.eye + 1.5f * projection.forward;
  float worst = 0.0f;
  for (int k = 0; k < 50; ++k) {
    const Ray ray =
        camera.generate(projection.film(near_point), {uniform(rng), uniform(rng)}, 0.0f);
    worst = std::max(worst, distance_to_ray(ray, near_point));
  }
  CHECK(worst > 0.01f);
}

TEST_CASE("camera: frame_box keeps every corner of the box in the frame, tightly") {
  const std::array<Vec3f, 2> box = {Vec3f(-0.3f, 0.0f, -0.2f), Vec3f(0.5f, 1.8f, 0.25f)};
  const float aspect = float(kWidth) / kHeight;
  const CameraDesc c = frame_box(box, ViewAngles{30.0f, 15.0f}, aspect, 40.0f, 1.15f);
  const Projection projection(c);
  float closest_to_edge = 1e9f;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3f p{box[corner & 1].x, box[(corner >> 1) & 1].y, box[(corner >> 2) & 1].z};
    const Vec2f f = projection.film(p);
    CHECK(f.x >= 0.0f);
    CHECK(f.x <= kWidth);
    CHECK(f.y >= 0.0f);
    CHECK(f.y <= kHeight);
    // Distance to the frame's edge in units of the half-frame (0 at the edge, 1 at centre).
    closest_to_edge = std::min({closest_to_edge, 1.0f - std::abs(f.x / (0.5f * kWidth) - 1.0f),
                                1.0f - std::abs(f.y / (0.5f * kHeight) - 1.0f)});
  }
  // The margin of 1.15 leaves 1 − 1/1.15 ≈ 0.13 of the half-frame free on the tightest side.
  CHECK(closest_to_edge == Approx(1.0f - 1.0f / 1.15f).margin(2e-3));
  // From 30° azimuth, 15° elevation: the eye is to the right (+z), ahead (+x) and above.
  const Vec3f back = glm::normalize(c.eye - c.target);
  CHECK(back.y == Approx(std::sin(glm::radians(15.0f))).margin(1e-5));
  CHECK(back.x / back.z == Approx(std::tan(glm::radians(30.0f))).margin(1e-5));
}

TEST_CASE("camera: travel moves the whole camera over the shutter, piecewise linearly") {
  CameraDesc c = oblique_camera();
  c.travel = {{-0.2f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.1f, 0.05f, 0.0f}};
  const Camera moving(c, kWidth, kHeight);
  c.travel.clear();
  const Camera still(c, kWidth, kHeight);
  const Vec2f film(100.0f, 40.0f);
  const Ray reference = still.generate(film, {0.5f, 0.5f}, 0.5f);
  // The shutter's ends and middle, and halfway between them: a translation only.
  const std::pair<float, Vec3f> expected[] = {{0.0f, {-0.2f, 0.0f, 0.0f}},
                                              {0.25f, {-0.1f, 0.0f, 0.0f}},
                                              {0.5f, {0.0f, 0.0f, 0.0f}},
                                              {0.75f, {0.05f, 0.025f, 0.0f}},
                                              {1.0f, {0.1f, 0.05f, 0.0f}}};
  for (const auto& [time, shift] : expected) {
    INFO("time " << time);
    const Ray ray = moving.generate(film, {0.5f, 0.5f}, time);
    CHECK(glm::length(ray.origin - (reference.origin + shift)) < 1e-6f);
    CHECK(glm::length(ray.direction - reference.direction) < 1e-6f);
    CHECK(ray.time == time);
  }
}

TEST_CASE("camera: an orthographic camera's rays are parallel, from a film of ortho_height") {
  CameraDesc c;
  c.eye = {0.0f, 1.0f, 5.0f};
  c.target = {0.0f, 1.0f, 0.0f};
  c.ortho_height = 2.0f;  // 2 m tall, 2·320/180 m wide, centred on the eye
  const Camera camera(c, kWidth, kHeight);
  CHECK_FALSE(camera.has_lens());
  const float half_w = 1.0f * kWidth / kHeight;
  const Ray top_left = camera.generate({0.0f, 0.0f}, {0.5f, 0.5f}, 0.0f);
  const Ray bottom_right = camera.generate({float(kWidth), float(kHeight)}, {0.5f, 0.5f}, 0.0f);
  const Ray centre = camera.generate({kWidth / 2.0f, kHeight / 2.0f}, {0.5f, 0.5f}, 0.0f);
  for (const Ray& r : {top_left, bottom_right, centre}) {
    CHECK(glm::length(r.direction - Vec3f(0.0f, 0.0f, -1.0f)) < 1e-6f);
  }
  CHECK(glm::length(top_left.origin - Vec3f(-half_w, 2.0f, 5.0f)) < 1e-5f);
  CHECK(glm::length(bottom_right.origin - Vec3f(half_w, 0.0f, 5.0f)) < 1e-5f);
  CHECK(glm::length(centre.origin - c.eye) < 1e-5f);
  // A pixel's footprint is its width, 2 m / 180, at every distance (it was that width only
  // at the target's distance, 5 m, and grew with distance like a pinhole's).
  for (const Ray& r : {top_left, bottom_right, centre}) {
    CHECK(r.footprint == Approx(2.0f / kHeight));
    CHECK(r.spread == 0.0f);
  }
}
