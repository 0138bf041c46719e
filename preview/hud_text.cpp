#include "preview/hud_text.h"

#include <cmath>

#include <fmt/format.h>

#include "solver/model/figure.h"

namespace preview {

namespace {

// A value as the HUD prints it to `decimals`: what rounds to zero is shown as 0, never as
// "-0.000" (a tiny negative entry of J at the straight knee read as a sign to explain).
double shown(double value, int decimals) {
  return std::abs(value) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : value;
}

const walk::LegAngles& swing_leg(const walk::Frame& frame) {
  return frame.swing == walk::Side::Right ? frame.pose.right : frame.pose.left;
}

std::string ik_line(const walk::Timeline& timeline, const walk::Frame& frame) {
  std::string line = std::string("IK ") + walk::ik_mode_name(timeline.spec.ik);
  if (walk::state_info(frame.state).hold) return line;
  line += fmt::format(", {} iteration{}", frame.ik.iterations, frame.ik.iterations == 1 ? "" : "s");
  if (frame.ik.branch) line += ", knee-back branch";
  if (frame.ik.limited) line += ", knee limit";
  return line;
}

// "3 step" (the seed's states by their number), the natural gait's phases by name.
std::string state_line(const walk::Frame& frame) {
  const walk::StateInfo& row = walk::state_info(frame.state);
  return row.seed_number > 0 ? fmt::format("{} {}", row.seed_number, row.name)
                             : std::string(row.label);
}

std::string frame_line(const walk::Frame& frame) {
  return walk::state_info(frame.state).hold
             ? std::string("at rest (one frame)")
             : fmt::format("frame {} of {}", frame.frame_in_state, frame.frames_in_state);
}

}  // namespace

walk::Side alpha_side(const walk::Frame& frame) {
  return walk::state_info(frame.state).swing_supports ? frame.swing : walk::other(frame.swing);
}

std::vector<HudLine> hud_lines(const walk::Timeline& timeline, const walk::Frame& frame) {
  using walk::degrees;
  const walk::WalkSpec& spec = timeline.spec;
  const walk::FigureTraits& figure = walk::traits(spec.figure);
  const walk::IkReport& ik = frame.ik;
  std::vector<HudLine> lines;
  const bool natural = spec.gait == walk::Gait::Natural;
  lines.push_back({natural ? fmt::format("{} \u00b7 natural gait", figure.name)
                           : fmt::format("{} \u00b7 phase {}", figure.name, figure.phase),
                   LineStyle::Title});
  // Steps count from 0, as --at STATE:FRACTION:STEP, the CSV and the status JSON count them.
  const std::string steps =
      spec.steps == 1 ? std::string("(the only one)") : fmt::format("of 0\u2013{}", spec.steps - 1);
  lines.push_back({fmt::format("step {} {} \u00b7 swing {}", frame.step, steps,
                               frame.swing == walk::Side::Right ? "right" : "left"),
                   LineStyle::Body});
  lines.push_back({state_line(frame), LineStyle::Heading});
  lines.push_back({walk::state_equations(frame.state), LineStyle::Dim});
  if (frame.equation && *frame.equation) {
    lines.push_back({std::string("target from ") + frame.equation, LineStyle::Dim});
  }
  lines.push_back({frame_line(frame), LineStyle::Body});
  lines.push_back(
      {fmt::format("t = {:.2f} s   (walk {:.2f} s)", frame.t, frame.time), LineStyle::Body});
  lines.push_back({fmt::format("\u03b1 = {:.1f}\u00b0", degrees(frame.alpha)), LineStyle::Body});
  const walk::LegAngles& leg = swing_leg(frame);
  lines.push_back({fmt::format("\u03b8 = {:.1f}\u00b0   \u03b6 = {:.1f}\u00b0",
                               shown(degrees(leg.theta), 1), shown(degrees(leg.zeta), 1)),
                   LineStyle::Body});
  if (walk::state_info(frame.state).swing_supports) {
    lines.push_back({fmt::format("\u03b2 = {:.1f}\u00b0", degrees(frame.beta)), LineStyle::Body});
  }
  if (!walk::state_info(frame.state).hold) {
    lines.push_back(
        {fmt::format("J = \u23a1{:7.3f} {:7.3f}\u23a4", shown(ik.J(0, 0), 3), shown(ik.J(0, 1), 3)),
         LineStyle::Body});
    lines.push_back(
        {fmt::format("    \u23a3{:7.3f} {:7.3f}\u23a6", shown(ik.J(1, 0), 3), shown(ik.J(1, 1), 3)),
         LineStyle::Body});
    lines.push_back(
        {fmt::format("\u03c3 = {:.3f}, {:.3f}", ik.sigma[0], ik.sigma[1]), LineStyle::Body});
    const std::string kappa = ik.condition >= 1e12 ? std::string("\u221e (singular)")
                                                   : fmt::format("{:.1f}", ik.condition);
    lines.push_back({"\u03ba = " + kappa, LineStyle::Body});
    lines.push_back({fmt::format("residual {:.1e} m", ik.residual), LineStyle::Body});
  }
  lines.push_back({ik_line(timeline, frame), LineStyle::Dim});
  if (natural) {
    lines.push_back(
        {fmt::format("Fr {:.2f}  duty {:.2f}  knee {:.0f}\u00b0  g: gait", spec.params.froude,
                     spec.params.duty, degrees(spec.params.knee_swing)),
         LineStyle::Dim});
  } else {
    lines.push_back(
        {fmt::format("\u03b8\u2081 {:.0f}\u00b0  s {:.2f} m  N {}  {}", degrees(spec.params.theta1),
                     spec.params.s, spec.params.N, walk::fall_model_name(spec.fall)),
         LineStyle::Dim});
  }
  return lines;
}

std::vector<HudLine> hud_strip_lines(const walk::Frame& frame) {
  std::vector<HudLine> lines;
  lines.push_back({walk::state_info(frame.state).hold
                       ? state_line(frame)
                       : state_line(frame) + " \u00b7 " + frame_line(frame),
                   LineStyle::Heading});
  lines.push_back({frame.equation && *frame.equation ? std::string("target from ") + frame.equation
                                                     : walk::state_equations(frame.state),
                   LineStyle::Body});
  return lines;
}

}  // namespace preview
