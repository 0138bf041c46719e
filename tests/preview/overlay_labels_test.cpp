// The IK overlay's labels (the class view's α and target): α's stays by its own fan at the
// support foot and the target's stands above its point, neither over the other, none on the
// knee's fan (α's, pushed up by the target's, sat there and read as the knee's angle), and
// none over the figure: where its place would cover a limb, a label stands beside the
// figure with a leader line to its point (drawn 60 px tall, the figure was mostly legs under
// its labels).
#include <catch2/catch.hpp>

#include <cmath>

#include "preview/hud_text.h"
#include "preview/overlay_labels.h"
#include "preview/screen_layout.h"
#include "solver/base/utf8.h"
#include "solver/cli/walk_options.h"
#include "solver/model/pose.h"
#include "solver/model/shapes.h"
#include "solver/model/state_machine.h"

using namespace preview;

namespace {

const SizedMeasure kMono = [](std::string_view t, double px) {
  return 0.602 * px * double(walk::code_point_count(t));
};

ViewState walk_of(const char* figure) {
  walk::WalkOptions options;
  options.figure = figure;
  return ViewState{Session(walk::make_walk_spec(options))};
}

double point_segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double t =
      glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

}  // namespace

TEST_CASE("α's label stays by its fan, the target's gives way above its point", "[overlay]") {
  for (const char* figure : {"monster", "monster2", "stick"}) {
    ViewState state = walk_of(figure);
    for (int frame = 0; frame < static_cast<int>(state.timeline().frames.size()); frame += 3) {
      state.player.seek(frame);
      const walk::Frame& f = state.frame();
      INFO(figure << " frame " << frame << " " << walk::state_name(f.state));
      const Layout layout = layout_for(state, 1280, 720, kMono);
      const SceneView& view = layout.views.front();
      const ViewMatrices m = matrices_of(state, view);
      const auto pixel = [&](const walk::Vec3& p) {
        return project_to_pixel(m, view.viewport, 720, p);
      };
      const std::vector<SceneLabel> labels = overlay_labels(state.timeline(), f);
      REQUIRE(labels.front().text.rfind("\u03b1 ", 0) == 0);
      const std::vector<PlacedLabel> placed = view_labels(state, view, layout, 720, kMono);
      REQUIRE(placed.size() == (f.state == walk::StateKind::Rest ? 1u : 2u));
      // α's label names the point 1.25 fan radii out along α's bisector: there, or beside
      // the figure with its leader line to there.
      const PlacedLabel& alpha = placed.front();
      REQUIRE(alpha.text == labels.front().text);
      const double L = state.timeline().spec.params.L;
      const walk::Side side = alpha_side(f);
      const walk::Vec3 foot =
          walk::at(f.joints, side == walk::Side::Right ? walk::Joint::FootR : walk::Joint::FootL);
      const double fan_px =
          glm::length(pixel(foot + walk::Vec3(kAlphaFanRadius * L, 0, 0)) - pixel(foot));
      CHECK(glm::length(alpha.anchor - pixel(foot)) == Approx(1.25 * fan_px).epsilon(1e-6));
      if (!alpha.leader) {
        CHECK(alpha.x == Approx(alpha.anchor.x));
        CHECK(alpha.y == Approx(alpha.anchor.y));
      }
      if (placed.size() < 2) continue;
      // The target's label names the target's point: above it, or with a leader to it.
      const PlacedLabel& target = placed.back();
      const glm::dvec2 point = pixel(walk::lift_to_3d(f.ik.target, 0.0));
      CHECK(target.anchor.x == Approx(point.x));
      CHECK(target.anchor.y == Approx(point.y));
      if (!target.leader) CHECK(target.y < target.anchor.y);
      const bool apart = std::abs(alpha.x - target.x) >= 0.5 * (alpha.width + target.width) ||
                         std::abs(alpha.y - target.y) >= alpha.height;
      CHECK(apart);
    }
  }
}

TEST_CASE("no label covers the figure or the target, at a projector's sizes and side by side",
          "[overlay]") {
  struct Window {
    int width, height;
    bool compare, panel, plot;
  };
  // The figure 60-80 px tall (640x480 and 800x600 with b, the panel and the plot) up to
  // 1280x720 alone, where the labels sat on the swing shin too.
  const Window windows[] = {{640, 480, true, true, true},
                            {640, 480, false, false, false},
                            {800, 600, true, true, true},
                            {1280, 720, false, false, false},
                            {1280, 720, true, true, true}};
  for (const char* figure : {"monster", "monster2", "snowman", "stick"}) {
    ViewState state = walk_of(figure);
    for (const Window& w : windows) {
      state.compare = w.compare;
      state.params.open = w.panel;
      state.plot = w.plot;
      int frames = 0, with_alpha = 0;
      for (int frame = 0; frame < static_cast<int>(state.timeline().frames.size()); frame += 3) {
        state.player.seek(frame);
        const Layout layout = layout_for(state, w.width, w.height, kMono);
        for (const SceneView& view : layout.views) {
          const walk::Frame& f = state.session.frame_at(view.mode, frame);
          INFO(figure << " at " << w.width << "x" << w.height << (w.compare ? " with b" : "")
                      << ", view " << walk::ik_mode_name(view.mode) << ", frame " << frame << " "
                      << walk::state_name(f.state));
          const ViewMatrices m = matrices_of(state, view);
          const auto pixel = [&](const walk::Vec3& p) {
            return project_to_pixel(m, view.viewport, w.height, p);
          };
          // The figure's limbs, spheres and capsules, as the side view draws them: its
          // pixels a metre (y is up on the screen) times each radius.
          const double per_metre = glm::length(pixel({0, 1, 0}) - pixel({0, 0, 0}));
          const walk::Shapes shapes =
              walk::make_shapes(state.session.timeline(view.mode).spec.figure,
                                state.session.timeline(view.mode).spec.params, f);
          std::vector<std::tuple<glm::dvec2, glm::dvec2, double>> limbs;
          for (const walk::Sphere& s : shapes.spheres) {
            limbs.emplace_back(pixel(s.center), pixel(s.center), s.radius * per_metre);
          }
          for (const walk::Capsule& c : shapes.capsules) {
            limbs.emplace_back(pixel(c.a), pixel(c.b), c.radius * per_metre);
          }
          // And the target's square, which the labels leave to be seen.
          if (f.state != walk::StateKind::Rest) {
            const glm::dvec2 target = pixel(walk::lift_to_3d(f.ik.target, 0.0));
            limbs.emplace_back(target, target, 0.5 * kTargetPointPx);
          }
          const std::vector<PlacedLabel> placed = view_labels(state, view, layout, w.height, kMono);
          ++frames;
          with_alpha += !placed.empty() && placed.front().text.rfind("\u03b1", 0) == 0 ? 1 : 0;
          for (size_t i = 0; i < placed.size(); ++i) {
            const PlacedLabel& l = placed[i];
            INFO(l.text << " at " << l.x << ", " << l.y << (l.leader ? " (leader)" : ""));
            const double x0 = l.x - l.width / 2, y0 = l.y - l.height / 2;
            CHECK(x0 >= view.area.x - 1e-9);
            CHECK(x0 + l.width <= view.area.x + view.area.width + 1e-9);
            CHECK(y0 >= view.area.y - 1e-9);
            CHECK(y0 + l.height <= view.area.bottom() + 1e-9);
            // Every pixel of its box off every limb.
            double nearest = 1e9;
            for (double y = y0; y <= y0 + l.height; y += 1) {
              for (double x = x0; x <= x0 + l.width; x += 1) {
                for (const auto& [a, b, r] : limbs) {
                  nearest = std::min(nearest, point_segment_distance({x, y}, a, b) - r);
                }
              }
            }
            CHECK(nearest >= 0);
            for (size_t j = i + 1; j < placed.size(); ++j) {
              const PlacedLabel& o = placed[j];
              CHECK((std::abs(l.x - o.x) >= 0.5 * (l.width + o.width) ||
                     std::abs(l.y - o.y) >= 0.5 * (l.height + o.height)));
            }
          }
        }
      }
      // Moved beside the figure rather than left out: α is named in nearly every frame.
      INFO(figure << " at " << w.width << "x" << w.height);
      CHECK(with_alpha >= 0.9 * frames);
    }
    // The front view sees α's fan and the target edge on: no labels there.
    state.camera.mode = ViewMode::Front;
    state.player.seek(static_cast<int>(state.timeline().frames.size()) / 2);
    const Layout layout = layout_for(state, 800, 600, kMono);
    CHECK(view_labels(state, layout.views.front(), layout, 600, kMono).empty());
    state.camera.mode = ViewMode::Side;
  }
}
