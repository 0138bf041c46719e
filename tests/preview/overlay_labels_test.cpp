// The IK overlay's labels (the class view's α and target): α's stays by its own fan at the
// support foot and the target's stands above its point, neither over the other, none on the
// knee's fan (α's, pushed up by the target's, sat there and read as the knee's angle).
#include <catch2/catch.hpp>

#include <cmath>

#include "preview/hud_text.h"
#include "preview/overlay_labels.h"
#include "preview/screen_layout.h"
#include "solver/cli/walk_options.h"
#include "solver/io/utf8.h"
#include "solver/model/pose.h"

using namespace preview;

namespace {

const SizedMeasure kMono = [](std::string_view t, double px) {
  return 0.602 * px * double(walk::code_point_count(t));
};

}  // namespace

TEST_CASE("α's label stays by its fan; the target's gives way above its point", "[overlay]") {
  for (const char* figure : {"monster", "monster2", "stick"}) {
    walk::WalkOptions options;
    options.figure = figure;
    ViewState state{Session(walk::make_walk_spec(options))};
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
      std::vector<std::pair<SceneLabel, glm::dvec2>> labels;
      for (SceneLabel& label : overlay_labels(state.timeline(), f)) {
        const glm::dvec2 at = pixel(label.at);
        labels.emplace_back(std::move(label), at);
      }
      REQUIRE(labels.front().first.text.rfind("\u03b1 ", 0) == 0);
      const std::vector<PlacedLabel> placed = place_labels(labels, layout.px, kMono);
      REQUIRE(placed.size() == (f.state == walk::StateKind::Rest ? 1u : 2u));
      // α's label where overlay_labels put it, 1.25 fan radii out along α's bisector.
      const PlacedLabel& alpha = placed.front();
      CHECK(alpha.y == Approx(labels.front().second.y));
      const double L = state.timeline().spec.params.L;
      const walk::Side side = alpha_side(f);
      const walk::Vec3 foot =
          walk::at(f.joints, side == walk::Side::Right ? walk::Joint::FootR : walk::Joint::FootL);
      const double fan_px =
          glm::length(pixel(foot + walk::Vec3(kAlphaFanRadius * L, 0, 0)) - pixel(foot));
      CHECK(glm::length(glm::dvec2(alpha.x, alpha.y) - pixel(foot)) ==
            Approx(1.25 * fan_px).epsilon(1e-6));
      if (placed.size() < 2) continue;
      // The target's label above its point, clear of α's.
      const PlacedLabel& target = placed.back();
      CHECK(target.y < labels.back().second.y);
      const bool apart = std::abs(alpha.x - target.x) >= 0.5 * (alpha.width + target.width) ||
                         std::abs(alpha.y - target.y) >= alpha.height;
      CHECK(apart);
    }
  }
}
