// The live joint-angle plot (issue 13, missing 1): the curves and bands of walk-solve --plot,
// a playhead at the current frame's time, everything inside its panel.
#include <catch2/catch.hpp>

#include <string>

#include "preview/angle_plot.h"
#include "preview/stipple.h"
#include "solver/base/utf8.h"
#include "solver/io/plot.h"
#include "solver/model/state_machine.h"

using namespace preview;

namespace {

const auto kMono = [](std::string_view t, double px) {
  return 0.602 * px * double(walk::code_point_count(t));
};

walk::Timeline walk_of(walk::FigureKind figure, walk::Gait gait = walk::Gait::Seed) {
  walk::WalkSpec spec;
  spec.figure = figure;
  spec.params = walk::default_params(figure);
  spec.gait = gait;
  spec.steps = 2;
  return walk::solve_walk(spec);
}

bool has_text(const walk::Drawing& d, const std::string& text) {
  for (const walk::Text* t : walk::marks_of<walk::Text>(d)) {
    if (t->text == text) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("the playhead is at the current frame's time, linear between the axes", "[plot]") {
  const walk::Timeline tl = walk_of(walk::FigureKind::Stick);
  const size_t last = tl.frames.size() - 1;
  const auto at = [&](size_t frame) {
    return angle_plot(tl, frame, 400, 500, 860, 230, 15, kMono);
  };
  const AnglePlot first = at(0), end = at(last), quarter = at(last / 4);
  CHECK(first.playhead_x == Approx(first.area_left));
  CHECK(end.playhead_x == Approx(end.area_right));
  // time = index · dt, so the playhead's x is the frame's share of the walk.
  const double share = double(last / 4) / double(last);
  CHECK(quarter.playhead_x ==
        Approx(quarter.area_left + share * (quarter.area_right - quarter.area_left)));
  CHECK(at(10).playhead_x < at(11).playhead_x);
}

TEST_CASE("a long walk's plot shows two steps' time around the playhead", "[plot]") {
  walk::WalkSpec spec;
  spec.figure = walk::FigureKind::Stick;
  spec.params = walk::default_params(spec.figure);
  spec.steps = 10;
  const walk::Timeline tl = walk::solve_walk(spec);
  // A seed step is 1 + 3N frames (rest, lift, step, pull-up): two steps are frames 0 …
  // 2(1 + 3N) − 1, so they last (2(1 + 3N) − 1)·dt from the first frame to the last.
  const double dt = spec.params.dt, two = (2 * (1 + 3 * spec.params.N) - 1) * dt;
  const double middle = tl.frames[tl.frames.size() / 2].time;
  const auto [a, b] = time_window(tl, middle);
  CHECK(b - a == Approx(two));
  CHECK(0.5 * (a + b) == Approx(middle));
  const auto [s0, s1] = time_window(tl, 0);  // clamped at the start
  CHECK(s0 == 0);
  CHECK(s1 == Approx(two));
  const AnglePlot plot = angle_plot(tl, tl.frames.size() / 2, 0, 0, 1000, 300, 15, kMono);
  CHECK(plot.playhead_x == Approx(0.5 * (plot.area_left + plot.area_right)));
  for (const walk::Polyline* l : walk::marks_of<walk::Polyline>(plot.drawing)) {
    for (const walk::Vec2& p : l->points) {
      CHECK(p.x() >= plot.area_left - 0.3 * 15 - 1e-9);  // the degree ticks reach 0.3 px out
      CHECK(p.x() <= 1000);
    }
  }
  // A 2-step walk is shown whole.
  const walk::Timeline short_walk = walk_of(walk::FigureKind::Stick);
  CHECK(time_window(short_walk, 1.0).first == 0);
  CHECK(time_window(short_walk, 1.0).second == Approx(short_walk.frames.back().time));
}

TEST_CASE("the plot draws --plot's curves: the CSV's angles, and a natural walk's ankles",
          "[plot]") {
  for (const auto gait : {walk::Gait::Seed, walk::Gait::Natural}) {
    for (const auto figure : {walk::FigureKind::Monster2, walk::FigureKind::Stick}) {
      const walk::Timeline tl = walk_of(figure, gait);
      const AnglePlot plot = angle_plot(tl, 5, 0, 0, 1000, 300, 15, kMono);
      const std::vector<walk::AngleCurve> curves = walk::angle_curves(figure, gait);
      REQUIRE(plot.curves == static_cast<int>(curves.size()));
      // Each curve's full polyline (one point a frame), and its name in the legend.
      int full = 0;
      for (const walk::Polyline* l : walk::marks_of<walk::Polyline>(plot.drawing)) {
        full += l->points.size() == tl.frames.size();
      }
      CHECK(full == plot.curves);
      for (const walk::AngleCurve& c : curves) CHECK(has_text(plot.drawing, c.label));
      CHECK(has_text(plot.drawing, "ankle right") == (gait == walk::Gait::Natural));
      CHECK(has_text(plot.drawing, "θ right hip"));
      // A band for every state but rest, in state_look's colour.
      int bands = 0;
      for (const walk::StateSpan& span : tl.spans) bands += span.state != walk::StateKind::Rest;
      int coloured = 0;
      for (const walk::Rect* r : walk::marks_of<walk::Rect>(plot.drawing)) {
        for (const auto kind :
             {walk::StateKind::Lift, walk::StateKind::Step, walk::StateKind::Pullup,
              walk::StateKind::Double, walk::StateKind::Single}) {
          coloured += r->fill == walk::Colour(walk::state_look(kind).fill) &&
                      r->h == Approx(plot.area_bottom - plot.area_top);
        }
      }
      CHECK(coloured == bands);
    }
  }
}

TEST_CASE("the plot's texts stay in its panel and do not overlap", "[plot][layout]") {
  const walk::Timeline tl = walk_of(walk::FigureKind::Snowman, walk::Gait::Natural);
  for (const auto& [w, h, px] : {std::tuple{420.0, 150.0, 9.0}, std::tuple{860.0, 240.0, 15.0},
                                 std::tuple{2500.0, 730.0, 46.0}}) {
    INFO(w << "x" << h);
    const AnglePlot plot = angle_plot(tl, 0, 10, 20, w, h, px, kMono);
    struct Box {
      double x0, y0, x1, y1;
    };
    std::vector<Box> boxes;
    const std::vector<const walk::Text*> texts = walk::marks_of<walk::Text>(plot.drawing);
    for (const walk::Text* t : texts) {
      const double tw = kMono(t->text, t->size);
      const double x0 = walk::start_x(*t, tw);
      const Box b{x0, t->at.y() - 0.75 * t->size, x0 + tw, t->at.y() + 0.2 * t->size};
      INFO(t->text);
      CHECK(b.x0 >= 10 - 1e-9);
      CHECK(b.x1 <= 10 + w + 1e-9);
      CHECK(b.y0 >= 20);
      CHECK(b.y1 <= 20 + h);
      boxes.push_back(b);
    }
    for (size_t i = 0; i < boxes.size(); ++i) {
      for (size_t j = i + 1; j < boxes.size(); ++j) {
        const Box &a = boxes[i], &b = boxes[j];
        INFO(texts[i]->text << " | " << texts[j]->text);
        CHECK_FALSE((a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1));
      }
    }
  }
}

TEST_CASE("a dash array becomes the nearest 16-bit stipple", "[plot]") {
  CHECK(stipple_of({}).pattern == 0xffff);
  // {9, 5}: 14 px stretched over 16 one-pixel bits; bit b is on while (b + ½)·14/16 < 9,
  // so bits 0–9.
  const Stipple dashed = stipple_of({9, 5});
  CHECK(dashed.factor == 1);
  CHECK(dashed.pattern == 0x03ff);
  // {10, 4, 2.5, 4}: 20.5 px, factor 2: bits at (b + ½)·2·20.5/32 px; on below 10 and in
  // [14, 16.5): bits 0–7 and 11–12.
  const Stipple dash_dot = stipple_of({10, 4, 2.5, 4});
  CHECK(dash_dot.factor == 2);
  CHECK(dash_dot.pattern == 0x18ff);
}
