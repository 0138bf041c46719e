// The side view's ground (issue 13, missing 2): a ruler whose numbers never touch from
// 640×480 to 4K, a footprint for each plant where the foot stood, this frame's contacts.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "preview/screen_layout.h"
#include "preview/side_marks.h"
#include "solver/base/utf8.h"
#include "solver/cli/walk_options.h"
#include "solver/model/pose.h"

using namespace preview;

namespace {

const SizedMeasure kMono = [](std::string_view t, double px) {
  return 0.602 * px * double(walk::code_point_count(t));
};

ViewState state_of(walk::FigureKind figure, int steps = 2, walk::Gait gait = walk::Gait::Seed) {
  walk::WalkOptions options;
  options.figure = std::string(walk::figure_name(figure));
  options.steps = steps;
  walk::WalkSpec spec = walk::make_walk_spec(options);
  spec.gait = gait;
  return ViewState{Session(spec)};
}

double foot_radius(const ViewState& state) {
  const walk::Timeline& tl = state.timeline();
  return -walk::make_shapes(tl.spec.figure, tl.spec.params, tl.frames[0]).ground.height;
}

SideMarks marks_of(const ViewState& state, int width, int height) {
  const Layout layout = layout_for(state, width, height, kMono);
  const SceneView& view = layout.views.front();
  return side_marks(state.timeline(), state.player.frame(), matrices_of(state, view), view.viewport,
                    height, -foot_radius(state), marks_px(layout.px), kMono);
}

}  // namespace

TEST_CASE("the ruler numbers every 0.5 m or 1 m and its numbers never overlap", "[side]") {
  // Analytic cases: 0.5 m is 100 px, room for a 40 px number and a 10 px gap; at 60 px a
  // metre 0.5 m is 30 px, too little, so every metre.
  const RulerTicks wide = ruler_ticks(-0.05, 1.05, 200, 40, 10);
  CHECK(wide.label_step == 0.5);
  CHECK(wide.numbered == std::vector<double>{0, 0.5, 1});
  CHECK(wide.minor.size() == 8);  // 0.1 … 0.9 but 0.5
  CHECK(ruler_ticks(0, 3, 60, 40, 10).label_step == 1.0);
  CHECK(ruler_label(-0.5) == "\u22120.5 m");
  CHECK(ruler_label(1) == "1 m");

  for (const auto figure : {walk::FigureKind::Monster, walk::FigureKind::Monster2,
                            walk::FigureKind::Snowman, walk::FigureKind::Stick}) {
    for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 720}, std::pair{1920, 1080},
                               std::pair{3840, 2160}}) {
      for (const int steps : {2, 10}) {
        INFO(walk::figure_name(figure) << " " << w << "x" << h << " steps " << steps);
        ViewState state = state_of(figure, steps);
        state.player.seek(state.timeline().at_state(walk::StateKind::Lift, 0.5, steps / 2).index);
        const SideMarks marks = marks_of(state, w, h);
        CHECK((marks.ticks.label_step == 0.5 || marks.ticks.label_step == 1.0));
        REQUIRE(marks.number_boxes.size() >= 2);
        for (size_t i = 1; i < marks.number_boxes.size(); ++i) {
          const walk::Rect &a = marks.number_boxes[i - 1], &b = marks.number_boxes[i];
          CHECK(a.x + a.w < b.x);  // left to right, a gap between
        }
        // Tenths: 0.1 m apart on screen, and the numbers 0.5 m or 1 m apart.
        const double tenth = 0.1 * marks.px_per_metre;
        CHECK(tenth >= 3);
        const auto centre = [&](size_t i) {
          return marks.number_boxes[i].x + 0.5 * marks.number_boxes[i].w;
        };
        CHECK(centre(1) - centre(0) ==
              Approx(marks.ticks.label_step * marks.px_per_metre).margin(1e-6));
        // Everything it draws stays inside the view, under the ground line.
        const Layout layout = layout_for(state, w, h, kMono);
        const PixelRect& area = layout.views.front().area;
        for (const walk::Text* t : walk::marks_of<walk::Text>(marks.drawing)) {
          CHECK(t->at.y() <= area.bottom());
          CHECK(t->at.y() > marks.ground_y);
        }
        // … and inside its sides, though a long walk's camera shows part of the ground.
        for (const walk::Rect* r : walk::marks_of<walk::Rect>(marks.drawing)) {
          CHECK(r->x >= area.x);
          CHECK(r->x + r->w <= area.x + area.width + 1e-9);
        }
        for (const walk::Rect& b : marks.number_boxes) {
          CHECK(b.x >= area.x);
          CHECK(b.x + b.w <= area.x + area.width + 1e-9);
        }
      }
    }
  }
}

TEST_CASE("each foot leaves one footprint per plant, where it stood", "[side]") {
  // The seed's step-together walk: both feet start under the hips (x = 0), and each step
  // ends with both at k·s, so a 2-step walk plants each foot at 0, s and 2s.
  for (const auto figure : {walk::FigureKind::Monster2, walk::FigureKind::Stick}) {
    INFO(walk::figure_name(figure));
    const ViewState state = state_of(figure, 2);
    const double s = state.session.spec().params.s, r = foot_radius(state);
    const std::vector<Footprint> prints = footprints(state.timeline(), r);
    for (const walk::Side side : {walk::Side::Right, walk::Side::Left}) {
      std::vector<double> centres;
      for (const Footprint& p : prints) {
        if (p.side != side) continue;
        centres.push_back(0.5 * (p.x_from + p.x_to));
        CHECK(p.x_to - p.x_from == Approx(2 * r));
        // The foot is on the ground at every frame of the plant, and at its first frame
        // exactly where the print is.
        const walk::Frame& first = state.timeline().frames[static_cast<size_t>(p.first)];
        const walk::Joint foot =
            side == walk::Side::Right ? walk::Joint::FootR : walk::Joint::FootL;
        CHECK(walk::at(first.joints, foot).x() == Approx(centres.back()).margin(1e-9));
        CHECK(walk::at(first.joints, foot).y() == Approx(0).margin(1e-9));
      }
      REQUIRE(centres.size() == 3);
      CHECK(centres[0] == Approx(0).margin(1e-9));
      CHECK(centres[1] == Approx(s));
      CHECK(centres[2] == Approx(2 * s));
    }
  }
}

TEST_CASE("contacts: both feet flat at rest, the swing foot none, a natural heel strike",
          "[side]") {
  ViewState state = state_of(walk::FigureKind::Stick);
  const double r = foot_radius(state);
  CHECK(contact_marks(state.timeline(), state.frame(), r).size() == 2);
  const walk::Frame& lift = state.timeline().at_state(walk::StateKind::Lift, 0.5);
  const auto marks = contact_marks(state.timeline(), lift, r);
  REQUIRE(marks.size() == 1);
  CHECK(marks[0].side != lift.swing);
  CHECK(marks[0].contact == walk::Contact::Flat);

  // A natural walk's rockers: some frame has a heel contact marked at the heel's x.
  const ViewState natural = state_of(walk::FigureKind::Stick, 3, walk::Gait::Natural);
  bool heel = false;
  for (const walk::Frame& f : natural.timeline().frames) {
    for (const ContactMark& m : contact_marks(natural.timeline(), f, r)) {
      if (m.contact != walk::Contact::Heel) continue;
      const walk::Joint j = m.side == walk::Side::Right ? walk::Joint::HeelR : walk::Joint::HeelL;
      CHECK(0.5 * (m.x_from + m.x_to) == Approx(walk::at(f.joints, j).x()));
      heel = true;
    }
  }
  CHECK(heel);
  // Footprints of a natural walk cover the flat foot, heel to toe.
  for (const Footprint& p : footprints(natural.timeline(), r)) {
    CHECK(p.x_to - p.x_from == Approx(natural.session.spec().params.foot_length).epsilon(0.02));
  }
}

TEST_CASE("the side view keeps room under the ground for its marks, above the plot",
          "[side][layout]") {
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 720}, std::pair{3840, 2160}}) {
    for (const bool plot : {false, true}) {
      INFO(w << "x" << h << (plot ? " with the plot" : ""));
      ViewState state = state_of(walk::FigureKind::Stick);
      state.plot = plot;
      const Layout layout = layout_for(state, w, h, kMono);
      const SideMarks marks = marks_of(state, w, h);
      const double last_baseline = walk::marks_of<walk::Text>(marks.drawing).back()->at.y();
      CHECK(last_baseline + 0.25 * marks_px(layout.px) <= layout.views.front().area.bottom());
      if (plot) CHECK(layout.views.front().area.bottom() <= layout.plot_rect.y);
    }
  }
}
