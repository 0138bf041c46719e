// Where the class view puts things (issue 13): the lesson's text whole and scrollable, a
// notice that never covers the figure, panels inside narrow windows, a camera that follows
// a long walk. The layout is measured as DejaVu Sans Mono draws: 0.602 of the size a glyph.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "preview/screen_layout.h"
#include "solver/cli/walk_options.h"
#include "solver/io/utf8.h"
#include "solver/model/pose.h"

using namespace preview;

namespace {

const SizedMeasure kMono = [](std::string_view t, double px) {
  return 0.602 * px * double(walk::code_point_count(t));
};

std::string lesson_path(const char* name) {
  return (std::filesystem::path(WALK_SOURCE_DIR) / "lessons" / name).string();
}

ViewState lesson_state(const char* name) {
  walk::WalkOptions options;
  options.lesson = lesson_path(name);
  ViewState state{Session(walk::make_walk_spec(options))};
  state.lesson = LessonPanel::load(options.lesson);
  return state;
}

void go_to_state(ViewState& state, walk::StateKind kind) {
  while (state.frame().state != kind) apply(state, Action::NextState);
}

}  // namespace

TEST_CASE("lesson 3's State 3 text is shown whole: PgDn reaches its last sentence", "[layout]") {
  ViewState state = lesson_state("03-step.toml");
  go_to_state(state, walk::StateKind::Step);
  const Layout first = layout_for(state, 1280, 720, kMono);
  REQUIRE(first.lesson.scroll.more_below());  // more text than room: it must scroll
  for (const PanelLine& line : first.lesson.lines) {
    CHECK(line.text.find("\u2026") == std::string::npos);
  }
  for (int i = 0; i < 40; ++i) apply(state, Action::LessonDown);
  const Layout end = layout_for(state, 1280, 720, kMono);
  CHECK_FALSE(end.lesson.scroll.more_below());
  CHECK(end.lesson.scroll.more_above());
  CHECK(end.lesson.lines.back().text.find("pitched forward by 90\u00b0 \u2212 \u03b1.") !=
        std::string::npos);
  // A new state starts at the top of its own text.
  apply(state, Action::NextState);
  CHECK(layout_for(state, 1280, 720, kMono).lesson.scroll.first == 0);
}

TEST_CASE("every lesson's panel stays inside the window, and every line inside the panel",
          "[layout]") {
  for (const char* name : {"03-step.toml", "05-singularity.toml", "07-phase2.toml"}) {
    for (const auto& [width, height] : {std::pair{640, 480}, {800, 600}, {1280, 720}}) {
      ViewState state = lesson_state(name);
      for (int s = 0; s < 4; ++s) {
        INFO(name << " at " << width << "x" << height << ", state " << s);
        const Layout layout = layout_for(state, width, height, kMono);
        const TextPanel& panel = layout.lesson;
        if (panel.rect.height > 0) {
          CHECK(panel.rect.x >= layout.scene.x);
          CHECK(panel.rect.x + panel.rect.width <= width);
          CHECK(panel.rect.bottom() <= height);
          for (const PanelLine& line : panel.lines) {
            CHECK(kMono(line.text, line.px) <= panel.rect.width - 2 * panel.margin);
          }
        }
        apply(state, Action::NextState);
      }
    }
  }
}

TEST_CASE("a long refusal is shown whole above the views and covers no part of the figure",
          "[layout]") {
  walk::WalkOptions options;
  options.figure = "stick";
  ViewState state{Session(walk::make_walk_spec(options))};
  state.compare = true;
  apply(state, Action::NextState);
  for (int i = 0; i < 30; ++i) apply(state, Action::StepUp);  // far beyond the legs' reach
  REQUIRE(state.notice.rfind("refused: ", 0) == 0);
  for (const auto& [width, height] : {std::pair{640, 480}, {1280, 720}}) {
    const Layout layout = layout_for(state, width, height, kMono);
    std::string shown;
    for (const PanelLine& line : layout.notice.lines) shown += line.text + " ";
    INFO(state.notice);
    CHECK(shown == state.notice + " ");  // every word of it, in order
    for (const SceneView& view : layout.views) {
      CHECK(view.area.y >= layout.notice.rect.bottom());  // the views start under the band
    }
    // Every joint of the figure, the head included, is inside its view.
    for (const auto& [name, pixel] : joint_pixels(state, layout, height)) {
      INFO(name);
      CHECK(pixel.y > layout.notice.rect.bottom());
      CHECK(pixel.y > layout.views.front().area.y);
    }
  }
}

TEST_CASE("with --steps 10 the camera follows the figure, which keeps its size", "[layout]") {
  const auto figure_height = [](int steps, double fraction) {
    walk::WalkOptions options;
    options.figure = "stick";
    options.steps = steps;
    ViewState state{Session(walk::make_walk_spec(options))};
    state.camera.mode = ViewMode::Side;
    state.player.seek(static_cast<int>(fraction * double(state.timeline().frames.size() - 1)));
    const Layout layout = layout_for(state, 1280, 720, kMono);
    const auto joints = joint_pixels(state, layout, 720);
    double top = 1e9, bottom = -1e9, left = 1e9, right = -1e9;
    for (const auto& [name, pixel] : joints) {
      top = std::min(top, pixel.y);
      bottom = std::max(bottom, pixel.y);
      left = std::min(left, pixel.x);
      right = std::max(right, pixel.x);
    }
    const SceneView& view = layout.views.front();
    CHECK(left >= view.area.x);
    CHECK(right <= view.area.x + view.area.width);
    return bottom - top;
  };
  const double two = figure_height(2, 0.0);
  CHECK(figure_height(10, 0.0) > 0.9 * two);
  CHECK(figure_height(10, 0.55) > 0.9 * two);
  CHECK(figure_height(10, 1.0) > 0.9 * two);
}

TEST_CASE("with a lesson and the plot the views keep room: the figure stays large and whole",
          "[layout]") {
  for (const auto& [width, height] : {std::pair{640, 480}, {1280, 720}, {1920, 1080}}) {
    INFO(width << "x" << height);
    ViewState state = lesson_state("03-step.toml");
    go_to_state(state, walk::StateKind::Step);
    state.plot = true;
    const Layout layout = layout_for(state, width, height, kMono);
    const SceneView& view = layout.views.front();
    CHECK(view.area.height >= 0.36 * height - 1);
    // Stacked top to bottom: the views, the plot, the lesson; all inside the window.
    CHECK(layout.plot_rect.y >= view.area.bottom());
    CHECK(layout.plot_rect.height >= 0.24 * height - 2 * layout.px);
    CHECK(layout.lesson.rect.y >= layout.plot_rect.bottom());
    CHECK(layout.lesson.rect.bottom() <= height);
    CHECK(layout.lesson.scroll.shown >= 2);
    // The monster's joints, foot to shoulder, span more than 0.15 of the window's height
    // (0.18 now; 0.07 with the lesson and the plot at their own shares).
    double top = 1e9, bottom = -1e9;
    for (const auto& [name, pixel] : joint_pixels(state, layout, height)) {
      INFO(name);
      CHECK(pixel.y > view.area.y);
      CHECK(pixel.y < view.area.bottom());
      top = std::min(top, pixel.y);
      bottom = std::max(bottom, pixel.y);
    }
    CHECK(bottom - top > 0.15 * height);
  }
}

TEST_CASE("the plot keeps the scene's width with the parameter panel open", "[layout][plot]") {
  walk::WalkOptions options;
  options.figure = "stick";
  options.gait = "natural";
  for (const auto& [width, height] : {std::pair{640, 480}, {1280, 720}}) {
    INFO(width << "x" << height);
    ViewState state{Session(walk::make_walk_spec(options))};
    state.plot = true;
    state.params.open = true;
    const Layout layout = layout_for(state, width, height, kMono);
    REQUIRE(layout.params.rect.width > 0);
    CHECK(layout.params.rect.bottom() <= layout.plot_rect.y);  // the panel ends above it
    CHECK(layout.plot_rect.width >= layout.scene.width - layout.px);
    // Every text of the plot (its legend too) inside the plot, none over the HUD.
    for (const ScreenText& t : layout.plot.drawing.texts) {
      const double tw = kMono(t.text, t.px);
      const double x0 = t.anchor == Anchor::Start    ? t.at.x
                        : t.anchor == Anchor::Middle ? t.at.x - tw / 2
                                                     : t.at.x - tw;
      INFO(t.text);
      CHECK(x0 >= layout.plot_rect.x - 1e-9);
      CHECK(x0 + tw <= layout.plot_rect.x + layout.plot_rect.width + 1e-9);
    }
  }
}

TEST_CASE("seed | exact titles fit their views whole words at a time, even narrow ones",
          "[layout]") {
  walk::WalkOptions options;
  options.figure = "stick";
  options.gait = "natural";
  for (const bool panel : {false, true}) {
    for (const auto& [width, height] : {std::pair{640, 480}, {1280, 720}, {1920, 1080}}) {
      INFO(width << "x" << height << (panel ? " with the parameter panel" : ""));
      ViewState state{Session(walk::make_walk_spec(options))};
      apply(state, Action::NextState);
      state.compare = true;
      state.params.open = panel;
      const Layout layout = layout_for(state, width, height, kMono);
      REQUIRE(layout.views.size() == 2);
      for (const SceneView& view : layout.views) {
        REQUIRE_FALSE(view.title.empty());
        CHECK(view.title.size() <= 2);  // the name and the residual at most
        CHECK(view.title.back().find("residual ") != std::string::npos);  // not split
        // Full size where the view has room for it (the panel beside two views at 640x480
        // leaves them 70 px: the titles shrink to fit, never break inside a word).
        if (view.area.width >= 300) CHECK(view.title_px >= 0.6 * layout.title_px);
        for (const std::string& line : view.title) {
          INFO(line);
          CHECK(kMono(line, view.title_px) <= view.area.width + 1 - 2 * layout.px);
        }
        // The titles leave the view most of the height above the plot and lesson.
        CHECK(view.area.height >= 0.6 * height);
      }
    }
  }
}
