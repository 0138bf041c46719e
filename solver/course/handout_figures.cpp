#include "solver/course/handout_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "solver/base/input_error.h"
#include "solver/base/xml.h"
#include "solver/io/drawing.h"
#include "solver/io/plot.h"
#include "solver/io/ruler.h"
#include "solver/io/svg_writer.h"
#include "solver/model/fall.h"
#include "solver/model/palette.h"
#include "solver/model/shapes.h"
#include "solver/model/state_machine.h"

namespace walk {

namespace {

// ---- the figures as Drawings, spelt as the handout's SVG has always been -------------------

constexpr Rgb kInk = 0x222222;

Drawing handout_drawing(double width, double height) {
  Drawing drawing;
  drawing.width = width;
  drawing.height = height;
  drawing.spelling = kHandoutSpelling;
  return drawing;
}

// The side view: world (x, y) in metres to the page (y down).
struct SideView {
  Vec2 origin;   // the page point of world (0, 0)
  double scale;  // pixels per metre
  Vec2 operator()(const Vec3& p) const {
    return {origin.x() + p.x() * scale, origin.y() - p.y() * scale};
  }
  Vec2 operator()(const Vec2& p) const {
    return {origin.x() + p.x() * scale, origin.y() - p.y() * scale};
  }
};

// The figure's spheres and capsules seen from its right (+z): the far side first.
void draw_figure(Drawing& drawing, const SideView& view, FigureKind figure, const Shapes& shapes,
                 float opacity) {
  std::vector<std::pair<double, Mark>> pieces;  // each with its depth
  for (const Capsule& c : shapes.capsules) {
    pieces.emplace_back(0.5 * (c.a.z() + c.b.z()), Line{view(c.a),
                                                        view(c.b),
                                                        material_colour(figure, c.material).hex(),
                                                        2.0 * c.radius * view.scale,
                                                        {},
                                                        true,
                                                        opacity});
  }
  for (const Sphere& s : shapes.spheres) {
    pieces.emplace_back(s.center.z(), Circle{view(s.center), s.radius * view.scale,
                                             material_colour(figure, s.material).hex(), opacity});
  }
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& piece : pieces) drawing.marks.push_back(std::move(piece.second));
}

// The figure's height above the ground and its reach either side of the hips, over a
// set of frames (shapes included), in metres.
struct Extent {
  double top = 0.0, behind = 0.0, ahead = 0.0;
};
Extent figure_extent(const Timeline& timeline, const std::vector<int>& frames) {
  Extent e;
  for (const int i : frames) {
    const Frame& f = timeline.frames[static_cast<size_t>(i)];
    const Shapes shapes = make_shapes(timeline.spec.figure, timeline.spec.params, f);
    const double hip = f.pose.hip.x();
    const auto grow = [&](const Vec3& p, double r) {
      e.top = std::max(e.top, p.y() + r);
      e.behind = std::max(e.behind, hip - (p.x() - r));
      e.ahead = std::max(e.ahead, p.x() + r - hip);
    };
    for (const Sphere& s : shapes.spheres) grow(s.center, s.radius);
    for (const Capsule& c : shapes.capsules) grow(c.a, c.radius), grow(c.b, c.radius);
  }
  return e;
}

// "the step (State 3)", or the natural gait's "single support".
std::string state_title(StateKind state) {
  return seed_state_number(state) > 0
             ? fmt::format("the {} (State {})", state_name(state), seed_state_number(state))
             : state_label(state);
}

std::string degrees_text(double radians_value) {
  return fmt::format("{:.1f}°", degrees(radians_value));
}

// The page direction of a world direction (y flips).
Vec2 page_direction(Vec2 world) {
  return Vec2(world.x(), -world.y()).normalized();
}

// The direction half-way between two unit directions (for an angle's label).
Vec2 bisector(Vec2 a, Vec2 b) {
  const Vec2 sum = a + b;
  return sum.norm() > 1e-9 ? sum.normalized() : Vec2(-a.y(), a.x());
}

// An angle's arc, and its label at `label_at` (where the figure leaves room) joined to
// the arc's middle by a thin leader, so no label sits on a limb or another label.
void angle_mark(Drawing& drawing, Vec2 centre, double radius, Vec2 from, Vec2 to,
                const std::string& label, Rgb colour, const std::string& cls, Vec2 label_at,
                TextAnchor anchor) {
  drawing.add(Arc{centre, radius, from, to, colour, 2.0, "arc " + cls});
  const Vec2 middle = centre + radius * bisector(from, to);
  drawing.add(Line{middle, label_at, colour, 1.0, {}, false, 0.7f});
  drawing.add(Text{label_at + Vec2(anchor == TextAnchor::End ? -4 : 4, 6), label, 17, colour,
                   anchor, false, false, true, "label " + cls});
}

// A hinge: a ring at a joint, with its name.
void hinge(Drawing& drawing, Vec2 at, const std::string& name, Vec2 offset) {
  drawing.add(Circle{at, 5.5, Rgb{0xffffff}, 1.0f, Rgb{0x222222}, 2.0, "hinge"});
  drawing.add(Text{at + offset, name, 15, Rgb{0x444444},
                   offset.x() < 0 ? TextAnchor::End : TextAnchor::Start, false, true, true});
}

}  // namespace

int span_key_frame(const StateSpan& span) {
  const int count = span.last - span.first;
  return span.first + static_cast<int>(state_info(span.state).key_frame * count);
}

int diagram_frame(const Timeline& timeline) {
  for (const StateKind wanted : {StateKind::Step, StateKind::Single, StateKind::Lift}) {
    for (const StateSpan& span : timeline.spans) {
      if (span.state == wanted) return span_key_frame(span);
    }
  }
  return 0;
}

std::string figure_diagram_svg(const Timeline& timeline, int frame_index) {
  const Frame& frame = timeline.frames.at(static_cast<size_t>(frame_index));
  const Params& p = timeline.spec.params;
  const FigureKind figure = timeline.spec.figure;
  const Extent extent = figure_extent(timeline, {frame_index});
  // The figure about 420 px tall, whatever its size; room for labels either side.
  const double scale = 420.0 / std::max(extent.top, 2.0 * p.L);
  const double width = 760, height = 560;
  const double ground_y = height - 70;
  const double hip_x = frame.pose.hip.x();
  const SideView view{{width * 0.42 - hip_x * scale, ground_y}, scale};
  Drawing svg = handout_drawing(width, height);

  // The ground, hatched below.
  svg.add(Line{{20, ground_y}, {width - 20, ground_y}, kInk, 2});
  for (double x = 30; x < width - 20; x += 18) {
    svg.add(Line{{x, ground_y}, {x - 10, ground_y + 10}, Rgb{0x888888}, 1});
  }
  draw_figure(svg, view, figure, make_shapes(figure, p, frame), 0.35f);

  const bool right = frame.swing == Side::Right;
  const Joints& j = frame.joints;
  const Vec2 hip = view(at(j, right ? Joint::HipR : Joint::HipL));
  const Vec2 knee = view(at(j, right ? Joint::KneeR : Joint::KneeL));
  const Vec2 foot = view(at(j, right ? Joint::FootR : Joint::FootL));
  const Vec2 stance_hip = view(at(j, right ? Joint::HipL : Joint::HipR));
  const Vec2 stance_knee = view(at(j, right ? Joint::KneeL : Joint::KneeR));
  const Vec2 stance_foot = view(at(j, right ? Joint::FootL : Joint::FootR));
  const LegAngles& swing = right ? frame.pose.right : frame.pose.left;

  // The stance leg (grey), then the swing leg as thigh and shin, both L long.
  svg.add(Polyline{{stance_hip, stance_knee, stance_foot}, Rgb{0x777777}, 3.5, {}, 1.0f, "stance"});
  svg.add(Line{hip, knee, kInk, 3.5, {}, true, 1.0f, "thigh"});
  svg.add(Line{knee, foot, kInk, 3.5, {}, true, 1.0f, "shin"});

  // θ: from the body's down axis (pitched forward by 90° − α with the body) to the thigh.
  const double pitch = frame.pose.pitch;
  const Vec2 down = page_direction({-std::sin(pitch), -std::cos(pitch)});
  const double axis_length = 1.25 * p.L * scale;
  svg.add(
      Line{hip, hip + axis_length * down, Rgb{0x666666}, 1.5, {6, 4}, false, 1.0f, "body-axis"});
  svg.add(Text{hip + axis_length * down + Vec2(-6, 4), "body's down axis", 13, Rgb{0x666666},
               TextAnchor::End});
  const Vec2 thigh_dir = (knee - hip).normalized();
  const Vec2 shin_dir = (foot - knee).normalized();
  // θ's label behind the hips, ζ's ahead of the knee, α's under the ground ahead of the
  // stance foot: the three places a side view of a walk leaves empty.
  const double r_theta = 0.45 * p.L * scale, r_zeta = 0.3 * p.L * scale;
  const double r_alpha = 0.5 * p.L * scale;
  angle_mark(svg, hip, r_theta, down, thigh_dir, "θ = " + degrees_text(swing.theta), 0xc0392b,
             "theta", hip + Vec2(-r_theta - 40, 0.9 * r_theta), TextAnchor::End);
  // ζ: from the thigh's line carried on through the knee to the shin.
  if (swing.zeta > 1e-6) {
    svg.add(Line{knee,
                 knee + 0.45 * p.L * scale * thigh_dir,
                 Rgb{0x999999},
                 1.2,
                 {4, 4},
                 false,
                 1.0f,
                 "thigh-extension"});
    angle_mark(svg, knee, r_zeta, thigh_dir, shin_dir, "ζ = " + degrees_text(swing.zeta), 0x1f6fb2,
               "zeta", knee + Vec2(r_zeta + 50, 0.8 * r_zeta), TextAnchor::Start);
  }
  // α: the stance leg's angle with the ground ahead of its foot.
  const Vec2 ahead(1.0, 0.0);
  const Vec2 up_leg = (stance_hip - stance_foot).normalized();
  svg.add(Line{stance_foot, stance_foot + 0.7 * p.L * scale * ahead, Rgb{0x999999}, 1.2});
  angle_mark(svg, stance_foot, r_alpha, ahead, up_leg, "α = " + degrees_text(frame.alpha), 0xb8338a,
             "alpha", {stance_foot.x() + r_alpha + 10, ground_y + 34}, TextAnchor::Start);

  // L on the thigh and the shin, beside their middles (on the side away from the knee's bend).
  // L beside each link's middle, on the side away from the angle drawn at its end (θ for
  // the thigh, ζ for the shin), so the labels never sit on an arc.
  const auto length_label = [&](Vec2 a, Vec2 b, Vec2 away) {
    const Vec2 dir = (b - a).normalized();
    const Vec2 normal(dir.y(), -dir.x());
    const Vec2 outward = normal.dot(away) > 0 ? Vec2(-normal) : normal;
    const Vec2 mid = 0.5 * (a + b) + 16.0 * outward;
    svg.add(
        Text{mid + Vec2(0, 6), "L", 17, kInk, TextAnchor::Middle, false, true, true, "label L"});
  };
  length_label(hip, knee, down);
  length_label(knee, foot, thigh_dir);

  hinge(svg, hip, right ? "right hip" : "left hip", {10, -8});
  hinge(svg, knee, "knee", {10, 4});
  hinge(svg, foot, "foot", {10, 18});
  hinge(svg, stance_foot, "stance foot", {-10, 22});
  if (traits(figure).left_knee || !right) hinge(svg, stance_knee, "", {0, 0});

  // A ruler of L, and what the picture is.
  const Vec2 ruler_start(30, height - 28);
  const Vec2 ruler_end = ruler_start + Vec2(p.L * scale, 0);
  svg.add(Line{ruler_start, ruler_end, kInk, 2, {}, false, 1.0f, "ruler"});
  svg.add(Line{ruler_start + Vec2(0, -5), ruler_start + Vec2(0, 5), kInk, 2});
  svg.add(Line{ruler_end + Vec2(0, -5), ruler_end + Vec2(0, 5), kInk, 2});
  svg.add(Text{ruler_end + Vec2(8, 5), fmt::format("L = {:.3g} m", p.L), 15, kInk,
               TextAnchor::Start, false, false, false, "ruler-label"});
  svg.add(Text{
      {width - 20, 28},
      fmt::format("the {}, {} of step {}: frame {}, t = {:.2f} s", std::string(figure_name(figure)),
                  state_title(frame.state), frame.step, frame.index, frame.time),
      15,
      Rgb{0x444444},
      TextAnchor::End});
  svg.add(Text{{width - 20, 48},
               "thigh = shin = L; θ from the body's down axis, ζ the knee's bend",
               13,
               Rgb{0x666666},
               TextAnchor::End});
  return to_svg(svg);
}

std::string key_frame_plate_svg(const Timeline& timeline, int columns) {
  const Params& p = timeline.spec.params;
  const FigureKind figure = timeline.spec.figure;
  std::vector<int> frames;
  for (const StateSpan& span : timeline.spans) frames.push_back(span_key_frame(span));
  const int count = static_cast<int>(frames.size());
  columns = std::clamp(columns, 1, std::max(count, 1));
  const int rows = (count + columns - 1) / columns;
  const Extent extent = figure_extent(timeline, frames);
  const double panel_w = 200, panel_h = 260, gap = 10, label_h = 50, margin = 20;
  // Every panel at one scale: the tallest pose fits, and the widest reach either side.
  const double reach = std::max({extent.behind, extent.ahead, 0.5 * p.L});
  const double scale = std::min((panel_h - label_h - 30) / extent.top, (panel_w / 2 - 8) / reach);
  const double width = 2 * margin + columns * panel_w + (columns - 1) * gap;
  const double height = 2 * margin + rows * panel_h + (rows - 1) * gap;
  Drawing svg = handout_drawing(width, height);
  for (int k = 0; k < count; ++k) {
    const Frame& frame = timeline.frames[static_cast<size_t>(frames[static_cast<size_t>(k)])];
    const double x0 = margin + (k % columns) * (panel_w + gap);
    const double y0 = margin + (k / columns) * (panel_h + gap);
    const double ground_y = y0 + panel_h - 28;
    const SideView view{{x0 + panel_w / 2 - frame.pose.hip.x() * scale, ground_y}, scale};
    const std::string clip = "panel" + std::to_string(k + 1);
    svg.add(GroupStart{{{"class", "panel"},
                        {"data-state", std::string(state_name(frame.state))},
                        {"data-frame", std::to_string(frame.index)}}});
    svg.add(ClipRect{clip, x0, y0, panel_w, panel_h});
    svg.add(Rect{x0, y0, panel_w, panel_h, Rgb{0xf7f7f4}, 1.0f, Rgb{0x999999}, 1.0});
    svg.add(GroupStart{{{"clip-path", "url(#" + clip + ")"}}});
    // The ground, with a tick every 0.1 m and a longer one every metre from the walk's start
    // (as Muybridge's background grid), so the figure's progress reads across the plate.
    svg.add(Line{{x0, ground_y}, {x0 + panel_w, ground_y}, Rgb{0x555555}, 1.5});
    // From the tenth left of the panel's edge (the panel clips it), numbered every metre.
    const double first = std::floor((frame.pose.hip.x() - panel_w / 2 / scale) * 10.0) / 10.0;
    const MetricRuler ruler = metric_ruler(first, frame.pose.hip.x() + panel_w / 2 / scale, 1.0,
                                           [](const MetricRuler&) { return false; });
    for (long tenth = ruler.first; tenth <= ruler.last; ++tenth) {
      const bool metre = ruler.numbered(tenth);
      const Vec2 at = view(Vec2(MetricRuler::metres(tenth), 0.0));
      svg.add(Line{at, at + Vec2(0, metre ? 10 : 5), Rgb{0x777777}, metre ? 1.5 : 1});
      if (metre && at.x() < x0 + panel_w - 24) {  // a label the panel's edge would cut: none
        const long metres = tenth / 10;
        svg.add(Text{at + Vec2(3, 18), fmt::format("{} m", metres), 10, Rgb{0x777777}});
      }
    }
    draw_figure(svg, view, figure, make_shapes(figure, p, frame), 1.0f);
    svg.add(GroupEnd{});
    // The number and the state, and under them the time (and the step in a longer walk).
    svg.add(Text{{x0 + 8, y0 + 22},
                 std::to_string(k + 1),
                 19,
                 kInk,
                 TextAnchor::Start,
                 true,
                 false,
                 false,
                 "number"});
    const std::string state =
        seed_state_number(frame.state) > 0
            ? fmt::format("{} (State {})", state_name(frame.state), seed_state_number(frame.state))
            : state_label(frame.state);
    svg.add(
        Text{{x0 + 34, y0 + 21}, state, 15, kInk, TextAnchor::Start, false, false, false, "state"});
    const std::string when = timeline.spec.steps > 1
                                 ? fmt::format("t = {:.2f} s · step {}", frame.time, frame.step)
                                 : fmt::format("t = {:.2f} s", frame.time);
    svg.add(Text{{x0 + 34, y0 + 39},
                 when,
                 13,
                 Rgb{0x444444},
                 TextAnchor::Start,
                 false,
                 false,
                 false,
                 "time"});
    svg.add(GroupEnd{});
  }
  return to_svg(svg);
}

namespace {

// ---- two-axis plots ------------------------------------------------------------------------

struct Series {
  std::string name;
  std::vector<Vec2> points;  // data coordinates
  Rgb colour;
  bool dashed = false;
  bool markers = false;
};

struct Axis {
  std::string label;
  double lo, hi;
  bool log = false;
};

// Ticks over [lo, hi]: the plot's nice_ticks (1, 2 or 5 × 10ᵏ apart, about `count`); on a log axis,
// the 1, 2, 5 of each decade.
std::vector<double> axis_ticks(const Axis& axis, int count) {
  std::vector<double> ticks;
  if (axis.log) {
    for (int k = static_cast<int>(std::floor(std::log10(axis.lo)));
         k <= static_cast<int>(std::ceil(std::log10(axis.hi))); ++k) {
      for (const double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, k);
        if (v >= axis.lo * (1 - 1e-9) && v <= axis.hi * (1 + 1e-9)) ticks.push_back(v);
      }
    }
    return ticks;
  }
  return nice_ticks(axis.lo, axis.hi, count);
}

std::string tick_text(double v) {
  return fmt::format("{:g}", v);
}

std::string plot_svg(const std::string& title, const Axis& x_axis, const Axis& y_axis,
                     const std::vector<Series>& series) {
  const double width = 760, height = 440;
  const double left = 80, right = 20, top = 50, bottom = 60;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  const auto map = [](const Axis& a, double v) {
    return a.log ? (std::log10(v) - std::log10(a.lo)) / (std::log10(a.hi) - std::log10(a.lo))
                 : (v - a.lo) / (a.hi - a.lo);
  };
  const auto page = [&](Vec2 d) {
    return Vec2(left + map(x_axis, d.x()) * plot_w, top + (1.0 - map(y_axis, d.y())) * plot_h);
  };
  Drawing svg = handout_drawing(width, height);
  svg.add(Text{{width / 2, 28}, title, 17, kInk, TextAnchor::Middle, true});
  for (const double t : axis_ticks(x_axis, 8)) {
    const double x = page({t, y_axis.lo}).x();
    svg.add(Line{{x, top}, {x, top + plot_h}, Rgb{0xe4e4e4}, 1});
    svg.add(Text{{x, top + plot_h + 18}, tick_text(t), 13, kInk, TextAnchor::Middle});
  }
  for (const double t : axis_ticks(y_axis, 6)) {
    const double y = page({x_axis.lo, t}).y();
    svg.add(Line{{left, y}, {left + plot_w, y}, Rgb{0xe4e4e4}, 1});
    svg.add(Text{{left - 8, y + 4}, tick_text(t), 13, kInk, TextAnchor::End});
  }
  svg.add(Rect{left, top, plot_w, plot_h, std::nullopt, 1.0f, Rgb{0x444444}, 1.2});
  svg.add(Text{{left + plot_w / 2, height - 16}, x_axis.label, 15, kInk, TextAnchor::Middle});
  // Rotated, as only an SVG draws it.
  svg.add(SvgMarkup{
      fmt::format("<text x=\"18\" y=\"{:.2f}\" font-size=\"15\" text-anchor=\"middle\" fill=\"{}\" "
                  "transform=\"rotate(-90 18 {:.2f})\">{}</text>\n",
                  top + plot_h / 2, "#222222", top + plot_h / 2, xml_escape(y_axis.label))});
  // The legend in the lower left, where both plots' curves leave room.
  double legend_y = top + plot_h - 14 - 20.0 * static_cast<double>(series.size() - 1);
  for (const Series& s : series) {
    std::vector<Vec2> points;
    for (const Vec2& d : s.points) points.push_back(page(d));
    const Dashes dash = s.dashed ? Dashes{7, 5} : Dashes{};
    svg.add(Polyline{points, s.colour, 2.5, dash, 1.0f, "series"});
    if (s.markers) {
      for (const Vec2& at : points) svg.add(Circle{at, 4, s.colour});
    }
    svg.add(Line{{left + 14, legend_y - 5}, {left + 44, legend_y - 5}, s.colour, 2.5, dash});
    svg.add(Text{{left + 52, legend_y}, s.name, 13, kInk});
    legend_y += 20;
  }
  return to_svg(svg);
}

bool mentions(const std::string& text, const std::string& word) {
  return text.find(word) != std::string::npos;
}

}  // namespace

std::string fall_comparison_svg(const WalkSpec& spec) {
  const Params& p = spec.params;
  std::vector<double> quadratic, pendulum;
  try {
    quadratic = fall_angles(p, FallModel::Quadratic);
    pendulum = fall_angles(p, FallModel::Pendulum);
  } catch (const InputError&) {
    return "";  // a pendulum that cannot fall (c1 = 0)
  }
  Series q{"quadratic, eq. (8): α = c₂t² + c₁t + c₀", {}, 0xd55e00};
  Series g{"pendulum: gravity, from α = c₀, α′ = c₁", {}, 0x0072b2};
  double lo = 90.0;
  for (size_t i = 0; i < quadratic.size(); ++i) {
    const double t = static_cast<double>(i) * p.dt;
    q.points.emplace_back(t, degrees(quadratic[i]));
    if (i < pendulum.size()) g.points.emplace_back(t, degrees(pendulum[i]));
    lo = std::min({lo, degrees(quadratic[i]), i < pendulum.size() ? degrees(pendulum[i]) : lo});
  }
  const double t_end = static_cast<double>(quadratic.size() - 1) * p.dt;
  const Axis x{"t in the step (s)", 0.0, t_end};
  const Axis y{"α, the stance leg's angle with the ground (°)", std::floor(lo / 5.0) * 5.0, 90.0};
  q.name += fmt::format("; α₁ = {:.1f}°", degrees(quadratic.back()));
  g.name += fmt::format("; α₁ = {:.1f}°", degrees(pendulum.back()));
  const std::string title = fmt::format(
      "The fall in State 3, t = 0 … N·dt = {:.2f} s: quadratic against pendulum", t_end);
  return plot_svg(title, x, y, {q, g});
}

std::vector<DriftAtN> drift_against_n(const WalkSpec& spec, const std::vector<int>& ns) {
  const double state_time = spec.params.N * spec.params.dt;
  std::vector<DriftAtN> drifts;
  for (const int n : ns) {
    WalkSpec s = spec;
    s.ik = IkMode::Seed;
    s.steps = 1;
    s.params.N = n;
    s.params.dt = state_time / n;
    try {
      const Timeline timeline = solve_walk(s);
      DriftAtN d{n, 0.0, 0.0, 0.0};
      for (const StateSpan& span : timeline.spans) {
        if (span.state == StateKind::Lift) d.lift = std::max(d.lift, span.drift);
        if (span.state == StateKind::Step) d.step = std::max(d.step, span.drift);
        if (span.state == StateKind::Pullup) d.pullup = std::max(d.pullup, span.drift);
      }
      drifts.push_back(d);
    } catch (const InputError&) {
      // refused at this N (a step out of reach): left out of the plot
    }
  }
  return drifts;
}

std::string drift_plot_svg(const std::vector<DriftAtN>& drifts) {
  if (drifts.empty()) return "";
  Series lift{"lift (State 2)", {}, 0xd55e00, false, true};
  Series step{"step (State 3)", {}, 0x009e73, false, true};
  Series pullup{"pull-up (State 4)", {}, 0x0072b2, false, true};
  double lo = 1e300, hi = 0.0;
  for (const DriftAtN& d : drifts) {
    for (const auto& [series, value] :
         {std::pair{&lift, d.lift}, std::pair{&step, d.step}, std::pair{&pullup, d.pullup}}) {
      if (value <= 0.0) continue;  // nothing to draw on a log axis
      series->points.emplace_back(d.n, value);
      lo = std::min(lo, value);
      hi = std::max(hi, value);
    }
  }
  std::vector<Series> series;
  for (const Series* s : {&lift, &step, &pullup}) {
    if (!s->points.empty()) series.push_back(*s);
  }
  if (series.empty()) return "";
  if (!lift.points.empty()) {
    // C/N through the lift's first point: the slope the lesson derives.
    const Vec2 first = lift.points.front();
    Series law{"∝ 1/N", {}, 0x555555, true};
    for (const DriftAtN& d : drifts) law.points.emplace_back(d.n, first.y() * first.x() / d.n);
    lo = std::min(lo, law.points.back().y());
    hi = std::max(hi, law.points.front().y());
    series.push_back(law);
  }
  const Axis x{"N, frames per state (N·dt kept, so each state lasts as long)",
               std::pow(10.0, std::floor(std::log10(drifts.front().n))),
               std::pow(10.0, std::ceil(std::log10(drifts.back().n))), true};
  const Axis y{"drift, the largest miss of the targets (in L)",
               std::pow(10.0, std::floor(std::log10(lo))),
               std::pow(10.0, std::ceil(std::log10(hi))), true};
  return plot_svg("Seed mode's open-loop drift against N, one step", x, y, series);
}

bool promises_fall_comparison(const Lesson& lesson) {
  if (lesson.walk.gait != Gait::Seed) return false;
  if (mentions(lesson.summary, "pendulum")) return true;
  return std::any_of(lesson.states.begin(), lesson.states.end(),
                     [](const LessonState& s) { return mentions(s.narrative, "pendulum"); });
}

bool promises_drift_plot(const Lesson& lesson) {
  return mentions(lesson.summary, "drift") && mentions(lesson.summary, "N");
}

}  // namespace walk
