// Where the class view puts things (issue 13): the lesson's text whole and scrollable, a
// notice that never covers the figure, panels inside narrow windows, a camera that follows
// a long walk. The layout is measured as DejaVu Sans Mono draws: 0.602 of the size a glyph.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <tuple>

#include "preview/keys.h"
#include "preview/param_panel.h"
#include "preview/screen_layout.h"
#include "solver/base/utf8.h"
#include "solver/cli/walk_options.h"
#include "solver/model/pose.h"
#include "solver/model/state_machine.h"
#include "tests/support/text_file.h"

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
  while (state.frame().state != kind) press(state, "n");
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
  for (int i = 0; i < 40; ++i) press(state, "pagedown");
  const Layout end = layout_for(state, 1280, 720, kMono);
  CHECK_FALSE(end.lesson.scroll.more_below());
  CHECK(end.lesson.scroll.more_above());
  CHECK(end.lesson.lines.back().text.find("pitched forward by 90\u00b0 \u2212 \u03b1.") !=
        std::string::npos);
  // A new state starts at the top of its own text.
  press(state, "n");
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
        press(state, "n");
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
  press(state, "n");
  for (int i = 0; i < 30; ++i) press(state, "f4");  // far beyond the legs' reach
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
    // The panel ends above it, or (at 640x480, too wide beside the views) is over the HUD.
    if (layout.params.over_hud) {
      CHECK(width == 640);
      CHECK(layout.params.rect.x + layout.params.rect.width <= layout.plot_rect.x);
    } else {
      CHECK(layout.params.rect.bottom() <= layout.plot_rect.y);
    }
    CHECK(layout.plot_rect.width >= layout.scene.width - layout.px);
    // Every text of the plot (its legend too) inside the plot, none over the HUD.
    for (const walk::Text* t : walk::marks_of<walk::Text>(layout.plot.drawing)) {
      const double tw = kMono(t->text, t->size);
      const double x0 = walk::start_x(*t, tw);
      INFO(t->text);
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
      press(state, "n");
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

namespace {

// Whether two rectangles share more than a hair of area.
bool overlap(const PixelRect& a, const PixelRect& b) {
  const double w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
  const double h = std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y);
  return w > 0.5 && h > 0.5;
}

bool inside(const PixelRect& r, double width, double height) {
  return r.x >= -1e-9 && r.y >= -1e-9 && r.x + r.width <= width + 1e-9 &&
         r.bottom() <= height + 1e-9;
}

// The box a plot text covers, as the monospaced font draws it (ascent 0.8, descent 0.25).
PixelRect text_box(const walk::Text& t) {
  const double tw = kMono(t.text, t.size);
  return {walk::start_x(t, tw), t.at.y() - 0.8 * t.size, tw, 1.05 * t.size};
}

// The parts of the window a layout shows, by name (the HUD only where it is not covered).
std::vector<std::pair<std::string, PixelRect>> parts_of(const Layout& layout) {
  std::vector<std::pair<std::string, PixelRect>> parts;
  if (!layout.params.over_hud) parts.emplace_back("HUD", layout.hud);
  if (layout.hud_strip.rect.height > 0) parts.emplace_back("HUD strip", layout.hud_strip.rect);
  if (layout.notice.rect.height > 0) parts.emplace_back("notice", layout.notice.rect);
  if (layout.params.rect.width > 0) parts.emplace_back("parameters", layout.params.rect);
  if (layout.plot_rect.height > 0) parts.emplace_back("plot", layout.plot_rect);
  if (layout.lesson.rect.height > 0) parts.emplace_back("lesson", layout.lesson.rect);
  for (size_t i = 0; i < layout.views.size(); ++i) {
    parts.emplace_back("view " + std::to_string(i), layout.views[i].area);
  }
  return parts;
}

// Every part the layout shows lies inside the window, and no two overlap.
void check_parts_inside_and_apart(const Layout& layout, int width, int height) {
  const auto parts = parts_of(layout);
  for (size_t i = 0; i < parts.size(); ++i) {
    INFO(parts[i].first);
    CHECK(inside(parts[i].second, width, height));
    for (size_t j = i + 1; j < parts.size(); ++j) {
      INFO("and " << parts[j].first);
      CHECK_FALSE(overlap(parts[i].second, parts[j].second));
    }
  }
}

}  // namespace

TEST_CASE("a projector's window with everything on: every part inside, apart, and useful",
          "[layout][small]") {
  // A lesson, the plot, the parameter panel and seed | exact side by side, for the seed's
  // monster (4 curves) and the natural stick person (10 curves, the widest legend).
  for (const char* lesson : {"03-step.toml", "09-natural.toml"}) {
    for (const auto& [width, height] :
         {std::pair{640, 480}, {800, 600}, {1024, 768}, {1280, 720}, {1920, 1080}}) {
      for (const bool panel : {true, false}) {
        ViewState state = lesson_state(lesson);
        state.plot = true;
        state.compare = true;
        state.params.open = panel;
        for (int s = 0; s < 5; ++s, press(state, "n")) {
          INFO(lesson << " at " << width << "x" << height << (panel ? ", panel open" : "")
                      << ", state " << walk::state_name(state.frame().state));
          const Layout layout = layout_for(state, width, height, kMono);
          check_parts_inside_and_apart(layout, width, height);
          // Each part above its minimum: the HUD's font (where the panel does not cover it),
          // both views side by side at kMinViewWidth, the overlay's labels.
          if (!layout.params.over_hud) {
            CHECK(kMono(std::string(kHudColumns, 'M'), kMinHudPx) + 1.2 * kMinHudPx <=
                  layout.hud.width + 1e-9);
          }
          CHECK(layout.label_px >= marks_px(layout.px) - 1e-9);
          CHECK(layout.label_px <= 0.8 * layout.px + 1e-9);
          REQUIRE(layout.views.size() == 2);
          CHECK_FALSE(layout.stacked);
          for (const SceneView& view : layout.views) {
            CHECK(view.area.width >= kMinViewWidth);
            CHECK(view.area.height >= kMinViewHeight);
            CHECK(view.title_px >= marks_px(layout.px) - 1e-9);  // readable, not 4 px
            for (const std::string& line : view.title) {
              INFO(line);
              CHECK(kMono(line, view.title_px) <= view.area.width - layout.px);
            }
          }
          CHECK(layout.views[0].area.x + layout.views[0].area.width <= layout.views[1].area.x);
          if (panel) CHECK(layout.params.rows.shown >= 6);  // it scrolls around the selected row
          const TextPanel& text = layout.lesson;
          REQUIRE(text.rect.height > 0);
          CHECK(text.scroll.shown >= std::min(kMinLessonLines, text.scroll.total));
          CHECK(text.rect.y >= layout.lesson_area.y);
          // The plot: its height, its curves' share of its width, and every text inside it,
          // none over another or over the curves.
          REQUIRE(layout.plot_rect.height > 0);
          CHECK(layout.plot_rect.height >= kMinPlotHeight - layout.px);
          const AnglePlot& plot = layout.plot;
          CHECK(plot.area_right - plot.area_left >= kMinCurvesShare * layout.plot_rect.width);
          CHECK(plot.area_bottom - plot.area_top >= 2 * marks_px(layout.px));
          const PixelRect curves{plot.area_left, plot.area_top, plot.area_right - plot.area_left,
                                 plot.area_bottom - plot.area_top};
          const std::vector<const walk::Text*> texts = walk::marks_of<walk::Text>(plot.drawing);
          for (size_t i = 0; i < texts.size(); ++i) {
            INFO(texts[i]->text);
            const PixelRect box = text_box(*texts[i]);
            CHECK(box.x >= layout.plot_rect.x - 1e-9);
            CHECK(box.x + box.width <= layout.plot_rect.x + layout.plot_rect.width + 1e-9);
            CHECK(box.y >= layout.plot_rect.y - 1e-9);
            CHECK(box.bottom() <= layout.plot_rect.bottom() + 1e-9);
            // The legend's names (right of the axes or over them) stay off the curves.
            const bool legend = box.x >= plot.area_right || box.bottom() <= plot.area_top;
            if (box.x >= plot.area_right - 1e-9) CHECK_FALSE(overlap(box, curves));
            for (size_t j = i + 1; j < texts.size(); ++j) {
              INFO("and " << texts[j]->text);
              if (legend) CHECK_FALSE(overlap(box, text_box(*texts[j])));
            }
          }
        }
      }
    }
  }
}

TEST_CASE("a panel over the HUD's column leaves the HUD's state, frame and equation under it",
          "[layout][small]") {
  // At 640x480 the open panel hid the whole HUD: the class lost which state and frame it
  // was looking at, and the equation.
  for (const char* lesson : {"03-step.toml", "09-natural.toml"}) {
    for (const auto& [width, height, compare] :
         {std::tuple{640, 480, false}, {640, 480, true}, {800, 600, true}, {1024, 768, true}}) {
      ViewState state = lesson_state(lesson);
      state.compare = compare;
      state.plot = true;
      state.params.open = true;
      for (int s = 0; s < 5; ++s, press(state, "n")) {
        const walk::Frame& f = state.frame();
        INFO(lesson << " at " << width << "x" << height << (compare ? " with b" : "") << ", state "
                    << walk::state_name(f.state));
        const Layout layout = layout_for(state, width, height, kMono);
        REQUIRE(layout.params.over_hud);
        const TextPanel& strip = layout.hud_strip;
        REQUIRE(strip.rect.height > 0);
        check_parts_inside_and_apart(layout, width, height);
        // Under the panel, across the HUD's column, every line whole inside it.
        CHECK(strip.rect.y >= layout.params.rect.bottom() - 1e-9);
        CHECK(strip.rect.bottom() <= height + 1e-9);
        CHECK(strip.rect.width == layout.hud.width);
        CHECK(strip.rect.height >=
              double(strip.lines.size()) * strip.lines.front().px * kLineSpacing);
        std::string text;
        for (const PanelLine& line : strip.lines) {
          INFO(line.text);
          CHECK(kMono(line.text, line.px) <= strip.rect.width - 2 * strip.margin + 1e-9);
          CHECK(line.px >= kMinHudPx - 1e-9);
          text += line.text + " ";
        }
        // The state as the HUD names it, its frame, and the equation of its target.
        const int number = walk::seed_state_number(f.state);
        const std::string name = number > 0
                                     ? std::to_string(number) + " " + walk::state_name(f.state)
                                     : walk::state_label(f.state);
        CHECK(text.find(name) != std::string::npos);
        if (f.state != walk::StateKind::Rest) {
          CHECK(text.find("frame " + std::to_string(f.frame_in_state) + " of " +
                          std::to_string(f.frames_in_state)) != std::string::npos);
        }
        CHECK(text.find(*f.equation ? f.equation : walk::state_equations(f.state)) !=
              std::string::npos);
        // The panel keeps rows to scroll through, and its "more" mark stays above the strip.
        CHECK(layout.params.rows.shown >= 6);
        const ParamPanelLayout& panel = layout.params;
        CHECK(panel.first_row_y + panel.rows.shown * panel.row_height + 0.75 * panel.px <=
              strip.rect.y + 1e-9);
      }
      // Closed, there is no strip: the whole HUD is back.
      state.params.open = false;
      CHECK(layout_for(state, width, height, kMono).hud_strip.rect.height == 0);
    }
  }
}

TEST_CASE("the plot's legend shortens its names, then moves over the curves, as room runs out",
          "[layout][plot][small]") {
  CHECK(short_curve_label("\u03b8 right hip") == "\u03b8 R hip");
  CHECK(short_curve_label("\u03b1 stance leg to ground") == "\u03b1");
  CHECK(short_curve_label("arm swing left") == "arm L");
  CHECK(short_curve_label("trunk pitch") == "trunk");
  walk::WalkOptions options;
  options.figure = "stick";
  options.gait = "natural";
  const walk::Timeline tl = walk::solve_walk(walk::make_walk_spec(options));
  const auto legend_names = [](const AnglePlot& plot) {
    std::vector<std::string> names;
    for (const walk::Text* t : walk::marks_of<walk::Text>(plot.drawing)) names.push_back(t->text);
    return names;
  };
  const double px = 15;
  // Wide: the full names right of the axes. Narrower: the short names. Narrowest: over.
  const AnglePlot wide = angle_plot(tl, 10, 0, 0, 1800, 250, px, kMono);
  CHECK_FALSE(wide.short_labels);
  const AnglePlot middle = angle_plot(tl, 10, 0, 0, 600, 150, px, kMono);
  CHECK(middle.short_labels);
  CHECK_FALSE(middle.legend_over);
  const AnglePlot narrow = angle_plot(tl, 10, 0, 0, 330, 150, px, kMono);
  CHECK(narrow.legend_over);
  for (const AnglePlot* plot : {&wide, &middle, &narrow}) {
    INFO(plot->area_right - plot->area_left);
    CHECK(plot->curves == 10);
    const auto names = legend_names(*plot);
    CHECK(std::count(names.begin(), names.end(),
                     plot->short_labels ? "\u03b8 R hip" : "\u03b8 right hip") == 1);
  }
  CHECK(middle.area_right - middle.area_left >= kMinCurvesShare * 600);
  CHECK(narrow.area_right - narrow.area_left >= 0.8 * 330);
}

TEST_CASE("the lesson's panel and the plot share the height at every height down to 480",
          "[layout][small]") {
  // The panel's one-line minimum (and its status line) ran onto the plot where the lesson
  // had ~160 px; every lesson, every state, 1:1 to 16:9 windows 480 to 1080 px tall.
  for (const auto& file : walk::testing::lesson_files()) {
    for (int height = 480; height <= 1080; height += 40) {
      for (const int width : {height, height * 5 / 4, height * 4 / 3, height * 16 / 9}) {
        ViewState state = lesson_state(file.filename().string().c_str());
        state.plot = true;
        const int last = static_cast<int>(state.timeline().frames.size()) - 1;
        for (int s = 0; s < 12 && state.player.frame() < last; ++s) {
          INFO(file.filename().string() << " at " << width << "x" << height << ", state "
                                        << walk::state_name(state.frame().state));
          const Layout layout = layout_for(state, width, height, kMono);
          const TextPanel& text = layout.lesson;
          if (text.rect.height > 0) {
            CHECK(text.rect.y >= layout.lesson_area.y);
            CHECK(text.rect.bottom() <= height);
            CHECK(text.scroll.shown >= std::min(kMinLessonLines, text.scroll.total));
            REQUIRE(layout.plot_rect.height > 0);
            CHECK(text.rect.y >= layout.plot_rect.bottom());
          }
          CHECK(layout.plot_rect.y >= layout.views.front().area.bottom());
          press(state, "n");
        }
      }
    }
  }
}

TEST_CASE("narrower than a projector: seed | exact stacked, or the walk asked for alone",
          "[layout][small]") {
  ViewState state = lesson_state("03-step.toml");
  state.compare = true;
  state.lesson.reset();
  const Layout stacked = layout_for(state, 400, 480, kMono);
  REQUIRE(stacked.views.size() == 2);
  CHECK(stacked.stacked);
  CHECK(stacked.views[0].area.bottom() <= stacked.views[1].area.y);
  for (const SceneView& view : stacked.views) {
    CHECK(view.area.height >= kMinViewHeight);
    CHECK(view.title_y < view.area.y);  // each view's title over it
    CHECK(inside(view.area, 400, 480));
  }
  // With the plot and a lesson under them too, two views would be too small either way.
  state.plot = true;
  state.lesson = LessonPanel::load(lesson_path("03-step.toml"));
  const Layout one = layout_for(state, 400, 480, kMono);
  REQUIRE(one.views.size() == 1);
  CHECK(one.compare_dropped);
  CHECK(one.views.front().mode == state.session.spec().ik);
  CHECK(one.views.front().title.front().find("too narrow") != std::string::npos);
}

TEST_CASE("in a portrait window the parameter panel takes at most half the width",
          "[layout][small]") {
  // At 600x800 the panel's rows at the window's font were 455 px wide: over the HUD's column
  // they left the views 145 px (under kMinViewWidth) and cut their titles mid-number.
  for (const auto& [width, height] :
       {std::pair{600, 800}, {480, 800}, {480, 640}, {720, 1280}, {768, 1024}, {1080, 1920}}) {
    for (const bool compare : {false, true}) {
      ViewState state = lesson_state("03-step.toml");
      state.compare = compare;
      state.params.open = true;
      INFO(width << "x" << height << (compare ? " with b" : ""));
      const Layout layout = layout_for(state, width, height, kMono);
      check_parts_inside_and_apart(layout, width, height);
      const ParamPanelLayout& panel = layout.params;
      REQUIRE(panel.rect.width > 0);
      // Readable: the body font never under the HUD's least, and the rows inside the panel.
      CHECK(panel.px >= kMinHudPx - 1e-9);
      CHECK(panel.px <= kParamPanelFontShare * layout.px + 1e-9);
      for (int i = 0; i < state.params.count(); ++i) {
        const std::string row = param_row(state.params, i, state.session.spec().params);
        INFO(row);
        CHECK(panel.rect.x + panel.margin + kMono(row, panel.px) <= panel.minus_x + 1e-9);
      }
      // Half the width, unless the least font needs a little more; the views keep theirs.
      if (panel.px > kMinHudPx + 1e-9) CHECK(panel.rect.width <= 0.5 * width + 1.0);
      REQUIRE_FALSE(layout.views.empty());
      for (const SceneView& view : layout.views) {
        CHECK(view.area.width >= kMinViewWidth);
        CHECK(view.area.x >= panel.rect.x + panel.rect.width - 1e-9);
        for (const std::string& line : view.title) {
          INFO(line);
          CHECK(kMono(line, view.title_px) <= view.area.width - layout.px);
        }
      }
      CHECK(panel.rows.shown >= 6);
    }
  }
  // A landscape window keeps the panel at the window's font.
  for (const auto& [width, height] : {std::pair{640, 480}, {800, 600}, {1280, 720}}) {
    ViewState state = lesson_state("03-step.toml");
    state.params.open = true;
    const Layout layout = layout_for(state, width, height, kMono);
    CHECK(layout.params.px == Approx(kParamPanelFontShare * layout.px));
  }
}

TEST_CASE("a long refusal at a projector's size leaves the views their minimum height",
          "[layout][small]") {
  // Six lines at 640x480 over seed | exact, the plot and a lesson squeezed the views to
  // 10 px: the figure was gone and its α labels lay over the titles.
  for (const auto& [width, height] : {std::pair{640, 480}, {800, 600}, {1024, 768}}) {
    ViewState state = lesson_state("07-phase2.toml");
    state.plot = true;
    state.compare = true;
    for (int i = 0; i < 12; ++i) press(state, "f4");  // beyond the legs' reach
    REQUIRE(state.notice.rfind("refused: ", 0) == 0);
    INFO(width << "x" << height << ": " << state.notice);
    const Layout layout = layout_for(state, width, height, kMono);
    REQUIRE(layout.notice.lines.size() >= 3);
    check_parts_inside_and_apart(layout, width, height);
    for (const SceneView& view : layout.views) {
      CHECK(view.area.y >= layout.notice.rect.bottom());
      CHECK(view.area.height >= kMinViewHeight);
    }
    CHECK(layout.lesson.scroll.shown >= kMinLessonLines);
  }
}

TEST_CASE("the help card at a projector's size: every key and its words inside, apart, readable",
          "[layout][small]") {
  for (const auto& [width, height] :
       {std::pair{640, 480}, {800, 600}, {1024, 768}, {1280, 720}, {1920, 1080}}) {
    INFO(width << "x" << height);
    const HelpLayout help = help_layout(width, height, kMono);
    CHECK(inside(help.panel, width, height));
    // Unwrapped, the longest text set both columns: 7.9 px at 640x480; wrapped, 0.6 of the
    // body font at least.
    CHECK(help.px >= 0.6 * font_px(width, height));
    std::string all;
    std::vector<PixelRect> boxes;
    for (const HelpLayout::Line& line : help.lines) {
      const PixelRect box{line.x, line.y - 0.8 * help.px, kMono(line.text, help.px), help.px};
      INFO(line.text);
      CHECK(box.x >= help.panel.x);
      CHECK(box.x + box.width <= help.panel.x + help.panel.width);
      CHECK(box.y >= help.panel.y);
      CHECK(box.bottom() <= help.panel.bottom());
      for (const PixelRect& other : boxes) CHECK_FALSE(overlap(box, other));
      boxes.push_back(box);
      if (!line.key) all += line.text + " ";
    }
    // Every key's words, whole and in order.
    std::string expected;
    for (const KeyBinding& key : key_bindings()) expected += std::string(key.help) + " ";
    CHECK(all == expected);
  }
}
