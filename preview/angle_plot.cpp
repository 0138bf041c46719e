#include "preview/angle_plot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/io/plot.h"

namespace preview {

namespace {

// A light panel, as the handouts' plot: the palette's curves read on it as they do there.
constexpr walk::Colour kPaper{0.97f, 0.97f, 0.96f};
constexpr walk::Colour kInk{0.13f, 0.13f, 0.13f};
constexpr walk::Colour kAxis{0.27f, 0.27f, 0.27f};
constexpr walk::Colour kGrid{0.85f, 0.85f, 0.85f};
constexpr walk::Colour kZero{0.60f, 0.60f, 0.60f};
constexpr walk::Colour kPlayhead{0.85f, 0.10f, 0.10f};

// With a minus sign, not a hyphen, as the HUD and the ruler write negative numbers.
std::string degrees_text(double v) {
  const std::string number = fmt::format("{:g}\u00b0", std::abs(v));
  return v < 0 ? "\u2212" + number : number;
}

}  // namespace

std::string short_curve_label(std::string_view label) {
  std::string text(label);
  // Longest first: "stance leg to ground" goes whole before any shorter word of it.
  for (const auto& [words, short_words] : {std::pair{" stance leg to ground", ""},
                                           {" swing", ""},
                                           {" pitch", ""},
                                           {"right", "R"},
                                           {"left", "L"}}) {
    for (size_t at = text.find(words); at != std::string::npos; at = text.find(words)) {
      text.replace(at, std::string_view(words).size(), short_words);
    }
  }
  return text;
}

std::pair<double, double> time_window(const walk::Timeline& tl, double now) {
  const double start = tl.frames.front().time;
  const double end = std::max(tl.frames.back().time, start + tl.spec.params.dt);
  // Two steps' time, as the camera frames two steps' width of a long walk.
  double two_steps = 0;
  for (const walk::StateSpan& span : tl.spans) {
    if (span.step < 2) two_steps = std::max(two_steps, tl.frames[size_t(span.last)].time - start);
  }
  if (two_steps <= 0 || end - start <= 1.25 * two_steps) return {start, end};
  const double half = 0.5 * two_steps;
  const double centre = std::clamp(now, start + half, end - half);
  return {centre - half, centre + half};
}

AnglePlot angle_plot(const walk::Timeline& tl, size_t frame, double rx, double ry, double rw,
                     double rh, double px,
                     const std::function<double(std::string_view, double)>& measure) {
  AnglePlot plot;
  if (tl.frames.empty() || rw <= 0 || rh <= 0) return plot;
  walk::PaintLayers d;
  frame = std::min(frame, tl.frames.size() - 1);
  const std::vector<walk::AngleCurve> curves = walk::angle_curves(tl.spec.figure, tl.spec.gait);
  plot.curves = static_cast<int>(curves.size());
  d.rects.push_back({rx, ry, rw, rh, kPaper, 0.96f});

  const double margin = 0.5 * px, row = 1.25 * px;
  double swatch = 2.2 * px;
  // The range of every curve over the whole walk, widened to whole ticks.
  double top = ry + margin + 2.0 * px;                // under the title line (and legend)
  const double bottom = ry + rh - margin - 1.4 * px;  // over the time ticks' labels
  const int count = std::clamp(static_cast<int>((bottom - top) / (1.6 * px)), 2, 8);
  const walk::AngleAxis axis = walk::angle_axis(tl, curves, count);
  const double lo = axis.lo, hi = axis.hi;
  std::vector<double> yticks = axis.ticks;

  // The legend: right of the axes in as many columns as its rows need, with the full names
  // while the curves keep kMinCurvesShare of the width, else with the short names; where
  // even those leave the curves less, in rows over them (in the title's place).
  std::vector<std::string> labels;
  for (const walk::AngleCurve& c : curves) labels.emplace_back(c.label);
  double tick_label = 0;
  for (double v : yticks) tick_label = std::max(tick_label, measure(degrees_text(v), px));
  const double axes_left = rx + margin + tick_label + 0.6 * px;
  const int per_column = std::max(1, static_cast<int>((rh - 2 * margin) / row));
  const int columns = (plot.curves + per_column - 1) / per_column;
  const auto item_width = [&](const std::string& label) {
    return swatch + 0.5 * px + measure(label, px) + margin;
  };
  const auto column_width = [&] {
    double widest = 0;
    for (const std::string& label : labels) widest = std::max(widest, item_width(label));
    return widest;
  };
  const auto curves_width = [&](double legend_width) {
    return rx + rw - margin - legend_width - margin - axes_left;
  };
  // The legend over the curves: each name at its own width, in rows across the panel.
  const double legend_top = ry + margin;
  std::vector<std::pair<double, double>> over_at;
  const auto flow = [&] {
    over_at.clear();
    double x = rx + margin, y = legend_top + 0.5 * row;
    for (const std::string& label : labels) {
      if (x + item_width(label) > rx + rw - margin && x > rx + margin) {
        x = rx + margin;
        y += row;
      }
      over_at.emplace_back(x, y);
      x += item_width(label) + 0.5 * px;
    }
    return over_at.empty() ? legend_top : over_at.back().second + 0.5 * row + 0.6 * px;
  };
  if (curves_width(columns * column_width()) < kMinCurvesShare * rw) {
    for (std::string& label : labels) label = short_curve_label(label);
    plot.short_labels = true;
    swatch = std::max(1.4 * px, 21.0);  // one whole period of the longest stipple (20.5 px)
    plot.legend_over = curves_width(columns * column_width()) < kMinCurvesShare * rw;
  }
  const double legend_x = plot.legend_over ? rx + rw : rx + rw - margin - columns * column_width();
  if (plot.legend_over) {
    // The axes under the legend's rows, with as many degree ticks as still fit.
    top = flow();
    yticks =
        walk::nice_ticks(lo, hi, std::clamp(static_cast<int>((bottom - top) / (1.6 * px)), 2, 8));
  }
  // Where each name goes: down the columns right of the axes, or along the rows over them.
  const double legend_column = column_width();
  const auto legend_at = [&](int i) {
    if (plot.legend_over) return over_at[static_cast<size_t>(i)];
    return std::pair{legend_x + (i / per_column) * legend_column,
                     ry + margin + (i % per_column) * row + 0.5 * row};
  };

  const double left = axes_left;
  const double right = std::max(left + 1, legend_x - margin);
  plot.area_left = left;
  plot.area_right = right;
  plot.area_top = top;
  plot.area_bottom = bottom;
  const walk::Frame& now = tl.frames[frame];
  // Not a structured binding: clang's lambdas cannot capture one.
  const std::pair<double, double> window = time_window(tl, now.time);
  const double t0 = window.first, t1 = window.second;
  const walk::PlotAxes axes{left, right, top, bottom, t0, t1, lo, hi};
  const auto X = [&](double t) { return axes.x(t); };
  const auto shown = [&](double t) { return t >= t0 - 1e-9 && t <= t1 + 1e-9; };
  const auto Y = [&](double v) { return axes.y(v); };

  // The title, shortened where the legend leaves it less room.
  std::string title = "joint angles (\u00b0) against time (s), the states behind them";
  if (measure(title, 0.9 * px) > legend_x - rx - 2 * margin) title = "joint angles (\u00b0)";
  if (!plot.legend_over)
    d.texts.push_back({{rx + margin, ry + margin + 0.9 * px}, title, 0.9 * px, kInk});
  // The states' bands (state_bands: half a frame either side); a rest is a dashed line.
  for (const walk::StateBand& span : walk::state_bands(tl)) {
    const walk::StateLook look = walk::state_look(span.state);
    if (span.state == walk::StateKind::Rest) {
      if (!shown(span.from)) continue;
      d.lines.push_back({{{X(span.from), top}, {X(span.from), bottom}}, look.fill, 1.2, {3, 3}});
      continue;
    }
    const double x0 = std::max(left, X(span.from)), x1 = std::min(right, X(span.to));
    if (x1 <= x0) continue;
    d.rects.push_back({x0, top, x1 - x0, bottom - top, look.fill});
    if (x1 - x0 >= measure(look.label, 0.8 * px) + 0.4 * px) {
      d.texts.push_back({{0.5 * (x0 + x1), top + 0.95 * px},
                         look.label,
                         0.8 * px,
                         look.ink,
                         walk::TextAnchor::Middle});
    }
  }
  // Grid and axes, degrees on the left.
  for (double v : yticks) {
    const bool zero = std::abs(v) < 1e-9;
    d.lines.push_back({{{left, Y(v)}, {right, Y(v)}}, zero ? kZero : kGrid, zero ? 1.3 : 1.0});
    d.lines.push_back({{{left - 0.3 * px, Y(v)}, {left, Y(v)}}, kAxis, 1.2});
    d.texts.push_back(
        {{left - 0.4 * px, Y(v) + 0.35 * px}, degrees_text(v), px, kAxis, walk::TextAnchor::End});
  }
  d.lines.push_back({{{left, top}, {left, bottom}, {right, bottom}}, kAxis, 1.4});
  // Seconds along the bottom, as many as fit without touching.
  const double widest_time = measure("00.0 s", px) + px;
  const int time_count = std::max(1, static_cast<int>((right - left) / widest_time));
  for (double t : walk::nice_ticks(t0, t1, time_count)) {
    d.lines.push_back({{{X(t), bottom}, {X(t), bottom + 0.3 * px}}, kAxis, 1.2});
    // The first label starts at the axis instead of reaching under the degrees.
    const std::string text = fmt::format("{:g} s", t);
    const bool at_axis = X(t) - 0.5 * measure(text, px) < left;
    d.texts.push_back({{at_axis ? left : X(t), bottom + 1.2 * px},
                       text,
                       px,
                       kAxis,
                       at_axis ? walk::TextAnchor::Start : walk::TextAnchor::Middle});
  }
  // The curves, then the playhead over them with each curve's value marked on it.
  plot.playhead_x = X(now.time);
  for (const walk::AngleCurve& c : curves) {
    walk::Polyline line{{}, c.colour, c.width, c.dash};
    line.points.reserve(tl.frames.size());
    for (const walk::Frame& f : tl.frames) {
      if (shown(f.time)) line.points.emplace_back(X(f.time), Y(c.degrees_at(f)));
    }
    d.lines.push_back(std::move(line));
  }
  d.lines.push_back({{{plot.playhead_x, top}, {plot.playhead_x, bottom}}, kPlayhead, 2.0});
  for (const walk::AngleCurve& c : curves) {
    const double y = Y(c.degrees_at(now)), r = 0.2 * px;
    d.lines.push_back({{{plot.playhead_x - r, y}, {plot.playhead_x + r, y}}, c.colour, 2 * r});
  }
  // The legend: each curve's stroke and name.
  for (int i = 0; i < plot.curves; ++i) {
    const walk::AngleCurve& c = curves[static_cast<size_t>(i)];
    const auto [x, y] = legend_at(i);
    d.lines.push_back({{{x, y}, {x + swatch, y}}, c.colour, c.width, c.dash});
    d.texts.push_back(
        {{x + swatch + 0.5 * px, y + 0.35 * px}, labels[static_cast<size_t>(i)], px, kInk});
  }
  std::move(d).paint_onto(plot.drawing);
  return plot;
}

}  // namespace preview
