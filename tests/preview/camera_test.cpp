// The class view's cameras: the side view keeps the ground where it is on the screen when
// it zooms (the feet, the ruler and the footprints stay in view), and the unzoomed views
// frame the whole box.
#include <catch2/catch.hpp>

#include "preview/camera.h"
#include "preview/session.h"

namespace {

// A walk's box: 3 m along x, a figure 1.8 m tall, 0.4 m across.
preview::SceneBox walk_box() {
  preview::SceneBox box;
  box.min = walk::Vec3(-0.5, 0.0, -0.2);
  box.max = walk::Vec3(2.5, 1.8, 0.2);
  return box;
}

// Pixel (from the top) of a point in a 1280 x 720 viewport.
glm::dvec2 pixel(const preview::Camera& camera, const walk::Vec3& p, double room = 0.2) {
  const preview::ViewMatrices m = preview::view_matrices(camera, walk_box(), 1280.0 / 720.0, room);
  return preview::project_to_pixel(m, {0, 0, 1280, 720}, 720, p);
}

}  // namespace

TEST_CASE("side view: zooming keeps the ground's row and grows the figure upward") {
  preview::Camera camera;  // the side view
  REQUIRE(camera.mode == preview::ViewMode::Side);
  const walk::Vec3 foot(1.0, 0.0, 0.0), head(1.0, 1.8, 0.0);
  const glm::dvec2 foot1 = pixel(camera, foot), head1 = pixel(camera, head);
  // Unzoomed: the whole figure in view, a fifth of the height (the room) under the ground.
  CHECK(head1.y > 0.0);
  CHECK(foot1.y < 720.0 * (1.0 - 0.2) + 1.0);
  for (const double zoom : {1.5, 2.5, 4.0}) {
    INFO("zoom " << zoom);
    camera.zoom = zoom;
    const glm::dvec2 foot2 = pixel(camera, foot), head2 = pixel(camera, head);
    CHECK(foot2.y == Approx(foot1.y).margin(1e-6));  // the ground stays on its row
    // Heights on the screen scale by the zoom exactly (an orthographic camera).
    CHECK(foot2.y - head2.y == Approx(zoom * (foot1.y - head1.y)));
    // And across, about the box's middle column.
    const double middle = pixel(camera, walk::Vec3(1.0, 0.0, 0.0)).x;
    CHECK(middle == Approx(640.0));
    CHECK(pixel(camera, walk::Vec3(1.5, 0.0, 0.0)).x - middle ==
          Approx(zoom * (pixel(preview::Camera{}, walk::Vec3(1.5, 0.0, 0.0)).x - 640.0)));
  }
}

TEST_CASE("front view: zooming stays centred on the box") {
  preview::Camera camera;
  camera.mode = preview::ViewMode::Front;
  const walk::Vec3 middle = walk_box().center();
  for (const double zoom : {1.0, 2.0, 5.0}) {
    camera.zoom = zoom;
    const glm::dvec2 p = pixel(camera, middle, 0.0);
    CHECK(p.x == Approx(640.0));
    CHECK(p.y == Approx(360.0));
  }
}
