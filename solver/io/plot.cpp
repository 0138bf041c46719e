#include "solver/io/plot.h"

#include "solver/base/enum_names.h"
#include "solver/base/utf8.h"
#include "solver/base/xml.h"
#include "solver/io/export.h"
#include "solver/model/palette.h"

#include <fmt/printf.h>
#include <algorithm>
#include <cmath>
#include <functional>

namespace walk {

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo) || count < 1) return {lo};
  const double raw = (hi - lo) / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * magnitude;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  std::vector<double> ticks;
  const double eps = 1e-9 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    ticks.push_back(k * step == 0.0 ? 0.0 : k * step);
  }
  return ticks;
}

AngleAxis angle_axis(const Timeline& tl, const std::vector<AngleCurve>& curves, int count) {
  double lo = 0.0, hi = 0.0;
  for (const Frame& f : tl.frames) {
    for (const AngleCurve& c : curves) {
      const double degrees = c.degrees_at(f);
      lo = std::min(lo, degrees);
      hi = std::max(hi, degrees);
    }
  }
  const std::vector<double> rough = nice_ticks(lo, hi, count);
  const double step = rough.size() > 1 ? rough[1] - rough[0] : 10.0;
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  if (hi <= lo) hi = lo + step;
  return {lo, hi, nice_ticks(lo, hi, count)};
}

std::vector<StateBand> state_bands(const Timeline& tl) {
  const double dt = tl.spec.params.dt;
  std::vector<StateBand> bands;
  for (const StateSpan& span : tl.spans) {
    const double ta = tl.frames[static_cast<size_t>(span.first)].time;
    const double tb = tl.frames[static_cast<size_t>(span.last)].time;
    if (state_info(span.state).hold) {
      bands.push_back({span.state, ta, ta});
    } else {
      bands.push_back({span.state, ta - 0.5 * dt, tb + 0.5 * dt});
    }
  }
  return bands;
}

// Each limb in its colour of the one palette (solver/model/palette.h: right warm, left
// cool): hips solid, knees dashed, arms dotted; α, no limb, dark grey dash-dot.
std::vector<AngleCurve> angle_curves(FigureKind figure, Gait gait) {
  const FigureTraits& t = traits(figure);
  auto colour = [figure](Material m) { return material_colour(figure, m).hex(); };
  const Rgb right = colour(Material::LegRight), left = colour(Material::LegLeft);
  const Rgb arm_right = colour(Material::ArmRight), arm_left = colour(Material::ArmLeft);
  const std::vector<double> dashed = {9, 5}, dotted = {2.5, 4}, dash_dot = {10, 4, 2.5, 4};
  std::vector<AngleCurve> c = {
      {"θ right hip", right, 2.4, {}, [](const Frame& f) { return degrees(f.pose.right.theta); }},
      {"ζ right knee", right, 2.0, dashed,
       [](const Frame& f) { return degrees(f.pose.right.zeta); }},
      {"θ left hip", left, 2.4, {}, [](const Frame& f) { return degrees(f.pose.left.theta); }},
  };
  // The phase-1 left leg is a knee-less stick: its ζ is 0 throughout and says nothing.
  if (t.left_knee) {
    c.push_back({"ζ left knee", left, 2.0, dashed,
                 [](const Frame& f) { return degrees(f.pose.left.zeta); }});
  }
  // A natural walk's CSV has the arms of every figure (a figure without arms swings none).
  if (t.arms || gait == Gait::Natural) {
    c.push_back({"arm swing right", arm_right, 2.0, dotted,
                 [](const Frame& f) { return degrees(f.pose.arm_right.swing); }});
    c.push_back({"arm swing left", arm_left, 2.0, dotted,
                 [](const Frame& f) { return degrees(f.pose.arm_left.swing); }});
  }
  c.push_back({"α stance leg to ground", 0x333333, 1.8, dash_dot,
               [](const Frame& f) { return degrees(f.alpha); }});
  if (gait == Gait::Natural) {
    const std::vector<double> long_dash = {14, 5};
    c.push_back({"ankle right", right, 1.6, long_dash,
                 [](const Frame& f) { return degrees(ankle_angle(f.pose.right, f.pose.pitch)); }});
    c.push_back({"ankle left", left, 1.6, long_dash,
                 [](const Frame& f) { return degrees(ankle_angle(f.pose.left, f.pose.pitch)); }});
    c.push_back({"trunk pitch", 0x777777, 1.6, dotted,
                 [](const Frame& f) { return degrees(f.pose.pitch); }});
  }
  return c;
}

// Light fills for the states' spans and a darker ink for their labels (state_info.h).
StateLook state_look(StateKind state) {
  const StateInfo& row = state_info(state);
  return {row.fill, row.ink, row.word};
}

namespace {

// Adult walking's peaks (issue 12's ranges; centres as Perry & Burnfield, Gait Analysis,
// 2nd ed., 2010, ch. 9 knee, ch. 10 hip): where in the cycle (share after heel strike) and
// how large (degrees) each is. The knee's two humps, the thigh's flexion and extension.
struct NormBand {
  const char* what;
  double from, to;  // share of the gait cycle
  double lo, hi;    // degrees
};
constexpr NormBand kNormBands[] = {
    {"knee in loading", 0.08, 0.22, 10, 25},
    {"knee in swing", 0.66, 0.80, 55, 70},
    {"hip flexion", 0.85, 1.0, 20, 35},
    {"hip extension", 0.42, 0.58, -20, -5},
};

Rgb mix_with_white(Rgb colour, double white) {
  auto channel = [&](int shift) {
    const double c = (colour >> shift) & 0xff;
    return static_cast<Rgb>(std::lround(c + (255 - c) * white)) << shift;
  };
  return channel(16) | channel(8) | channel(0);
}

std::string number(const char* format, double v) {
  return fmt::sprintf(format, v);
}

// A rough text width for layout decisions (labels that do not fit are left out).
double text_width(const std::string& s, double size) {
  return 0.6 * size * static_cast<double>(display_width(s));
}

}  // namespace

Drawing plot_scene(const Timeline& tl, int width, int height) {
  Drawing drawing;
  drawing.width = width;
  drawing.height = height;
  if (tl.frames.empty()) return drawing;
  PaintLayers scene;
  const Params& p = tl.spec.params;
  const FigureKind figure = tl.spec.figure;
  const std::vector<AngleCurve> curves = angle_curves(figure, tl.spec.gait);

  // The plot area, leaving room for the title above, the legend to the right.
  const double left = 78, right = width - 250.0, top = 104, bottom = height - 62.0;
  const double t0 = tl.frames.front().time, t1 = std::max(tl.frames.back().time, t0 + p.dt);
  const AngleAxis degrees_axis = angle_axis(tl, curves, 8);
  const double lo = degrees_axis.lo, hi = degrees_axis.hi;
  const std::vector<double>& yticks = degrees_axis.ticks;
  const PlotAxes axes{left, right, top, bottom, t0, t1, lo, hi};
  auto X = [&](double t) { return axes.x(t); };
  auto Y = [&](double v) { return axes.y(v); };

  // Title and subtitle: what is plotted, for which walk.
  scene.texts.push_back({{left, 36},
                         "Joint angles of the " + std::string(traits(figure).title) + " walking " +
                             std::to_string(tl.spec.steps) +
                             (tl.spec.steps == 1 ? " step" : " steps"),
                         22,
                         0x1a1a1a,
                         TextAnchor::Start,
                         true});
  const bool natural = tl.spec.gait == Gait::Natural;
  const std::string walk_line =
      natural
          ? "natural gait · L = " + number("%.3g", p.L) + " m, Fr = " + number("%.3g", p.froude) +
                (p.speed > 0 ? " (speed " + number("%.3g", p.speed) + " m/s)" : std::string()) +
                ", duty = " + number("%.3g", p.duty) + ", dt = " + number("%.3g", p.dt) + " s"
          : std::string(ik_mode_name(tl.spec.ik)) + " IK, " + fall_model_name(tl.spec.fall) +
                " fall · L = " + number("%.3g", p.L) + " m, s = " + number("%.3g", p.s) +
                " m, θ₁ = " + number("%.3g", degrees(p.theta1)) + "°, N = " + std::to_string(p.N) +
                ", dt = " + number("%.3g", p.dt) + " s";
  scene.texts.push_back(
      {{left, 60}, walk_line + " · " + std::to_string(tl.frames.size()) + " frames", 13, 0x555555});

  // The states' spans: shaded bands for States 2–4, a grey line for each rest (one frame).
  for (const StateBand& span : state_bands(tl)) {
    const StateLook l = state_look(span.state);
    if (state_info(span.state).hold) {
      scene.lines.push_back({{{X(span.from), top}, {X(span.from), bottom}}, l.fill, 1.2, {3, 3}});
      continue;
    }
    const double x0 = std::max(left, X(span.from)), x1 = std::min(right, X(span.to));
    scene.rects.push_back({x0, top, x1 - x0, bottom - top, l.fill});
    if (x1 - x0 >= text_width(l.label, 12) + 6) {
      scene.texts.push_back({{0.5 * (x0 + x1), top + 17}, l.label, 12, l.ink, TextAnchor::Middle});
    }
  }
  // A natural walk: adult ranges of the right leg's peaks, in each of its gait cycles.
  if (natural) {
    const Rgb band = mix_with_white(material_colour(figure, Material::LegRight).hex(), 0.72);
    std::vector<double> strikes;
    for (size_t i = 1; i < tl.frames.size(); ++i) {
      if (tl.frames[i - 1].contact_right == Contact::Swing &&
          tl.frames[i].contact_right != Contact::Swing) {
        strikes.push_back(tl.frames[i].time);
      }
    }
    for (size_t k = 0; k + 1 < strikes.size(); ++k) {
      const double c0 = strikes[k], c1 = strikes[k + 1];
      for (const NormBand& b : kNormBands) {
        const double x0 = X(c0 + b.from * (c1 - c0)), x1 = X(c0 + b.to * (c1 - c0));
        const double y0 = Y(std::min(b.hi, hi)), y1 = Y(std::max(b.lo, lo));
        if (y1 <= y0) continue;
        scene.rects.push_back({x0, y0, x1 - x0, y1 - y0, band});
      }
    }
  }
  // Each step labelled above the plot with its swing leg.
  for (int k = 0; k < tl.spec.steps; ++k) {
    double x0 = right, x1 = left;
    Side swing = Side::Right;
    for (const StateSpan& span : tl.spans) {
      if (span.step != k || state_info(span.state).hold) continue;
      x0 = std::min(x0, X(tl.frames[static_cast<size_t>(span.first)].time));
      x1 = std::max(x1, X(tl.frames[static_cast<size_t>(span.last)].time));
      swing = span.swing;
    }
    const std::string label = "step " + std::to_string(k + 1) + " · " +
                              (swing == Side::Right ? "right" : "left") + " leg";
    if (x1 - x0 >= text_width(label, 13) + 8) {
      scene.texts.push_back({{0.5 * (x0 + x1), top - 9}, label, 13, 0x333333, TextAnchor::Middle});
    }
  }

  // Grid, zero line and the frame.
  for (double v : yticks) {
    const bool zero = std::abs(v) < 1e-9;
    scene.lines.push_back({{{left, Y(v)}, {right, Y(v)}},
                           zero ? Rgb{0x9a9a9a} : Rgb{0xd9d9d9},
                           zero ? 1.3 : 1.0,
                           {}});
  }
  const Rgb axis = 0x444444;
  scene.lines.push_back({{{left, top}, {right, top}, {right, bottom}}, 0xbbbbbb, 1.0, {}});
  scene.lines.push_back({{{left, top}, {left, bottom}, {right, bottom}}, axis, 1.4, {}});

  // The curves.
  for (const AngleCurve& c : curves) {
    Polyline line{{}, c.colour, c.width, c.dash};
    line.points.reserve(tl.frames.size());
    for (const Frame& f : tl.frames) line.points.emplace_back(X(f.time), Y(c.degrees_at(f)));
    scene.lines.push_back(std::move(line));
  }

  // Ticks and their labels.
  for (double v : yticks) {
    scene.lines.push_back({{{left - 6, Y(v)}, {left, Y(v)}}, axis, 1.2, {}});
    scene.texts.push_back({{left - 10, Y(v) + 4.5}, number("%g", v), 12, axis, TextAnchor::End});
  }
  for (double t : nice_ticks(t0, t1, 12)) {
    scene.lines.push_back({{{X(t), bottom}, {X(t), bottom + 6}}, axis, 1.2, {}});
    scene.texts.push_back({{X(t), bottom + 21}, number("%g", t), 12, axis, TextAnchor::Middle});
  }
  scene.texts.push_back(
      {{0.5 * (left + right), height - 16.0}, "time (s)", 14, 0x222222, TextAnchor::Middle});
  scene.texts.push_back({{left - 10, top - 30}, "angle (°)", 14, 0x222222, TextAnchor::Start});

  // Legend: the curves, then the states' shading.
  const double lx = right + 26, lw = 212;
  double ly = top + 6;
  const double rows =
      static_cast<double>(curves.size()) + 5.5;  // + the states (or phases and the adult band)
  scene.rects.push_back({lx - 12, top - 4, lw, 24 * rows + 12, 0xf6f6f6});
  scene.texts.push_back({{lx, ly + 10}, "curves (degrees)", 13, 0x222222, TextAnchor::Start, true});
  ly += 24;
  for (const AngleCurve& c : curves) {
    scene.lines.push_back({{{lx, ly + 6}, {lx + 34, ly + 6}}, c.colour, c.width, c.dash});
    scene.texts.push_back({{lx + 44, ly + 10}, c.label, 13});
    ly += 24;
  }
  ly += 8;
  scene.texts.push_back({{lx, ly + 10},
                         natural ? "phases (docs/natural.md)" : "states (seed §3.1)",
                         13,
                         0x222222,
                         TextAnchor::Start,
                         true});
  ly += 24;
  // The gait's states as the table lists them, the moving ones first, then the holds.
  std::vector<const StateInfo*> legend = gait_states(tl.spec.gait);
  std::stable_partition(legend.begin(), legend.end(),
                        [](const StateInfo* row) { return !row->hold; });
  for (const StateInfo* row : legend) {
    if (row->hold) {
      scene.lines.push_back({{{lx + 17, ly - 2}, {lx + 17, ly + 14}}, row->fill, 1.2, {3, 3}});
    } else {
      scene.rects.push_back({lx, ly - 2, 34, 16, row->fill});
    }
    const std::string label = natural && row->hold ? "standing" : row->label;
    scene.texts.push_back({{lx + 44, ly + 10}, std::string(row->word) + " (" + label + ")", 13});
    ly += 24;
  }
  if (natural) {
    scene.rects.push_back(
        {lx, ly - 2, 34, 16,
         mix_with_white(material_colour(figure, Material::LegRight).hex(), 0.72)});
    scene.texts.push_back({{lx + 44, ly + 10}, "adult peaks, right leg [P]", 13});
    ly += 24;
  }
  std::move(scene).paint_onto(drawing);
  return drawing;
}

}  // namespace walk
