// The handout's pictures that teach by picture, drawn as SVG from the solved walk (so they
// print crisply and always show the lesson's own figure and parameters):
// - the labelled figure after the seed's Fig. 1: hinges, L, θ, ζ and α on a solved pose;
// - a Muybridge plate: one numbered side-view panel per state the walk goes through, each
//   labelled with its state and time;
// - the comparison plots the lesson texts promise: the quadratic fall of eq. (8) against
//   the pendulum, and seed mode's drift against N.
#pragma once

#include <string>
#include <vector>

#include "solver/course/lesson.h"
#include "solver/model/timeline.h"

namespace walk {

// The frame that shows a state best: a rest's only frame, the lift's top, the step
// mid-stride, the pull-up under way.
int span_key_frame(const StateSpan& span);

// The pose the diagram labels: the first step mid-stride (the natural gait's first single
// support), where θ, ζ and α are all away from their rest values.
int diagram_frame(const Timeline& timeline);

// The figure at `frame` in side view (x right, y up, 1 m = `kDiagramPixelsPerMetre`·L/0.5
// pixels, so every figure fills the picture), with the swing leg's thigh, shin and the
// body's down axis as lines of class "thigh", "shin", "body-axis", the stance leg as
// "stance", a ruler of class "ruler", and the labels as texts: "θ = 41.4°" and so on,
// each value the frame's own.
std::string figure_diagram_svg(const Timeline& timeline, int frame);

// One panel (a <g class="panel" data-state=… data-frame=…>) per span of the timeline, in
// order, numbered from 1, on a grid `columns` wide; every panel at the same scale, its
// ground marked every 0.1 m from the walk's start.
std::string key_frame_plate_svg(const Timeline& timeline, int columns = 5);

// α against t over the step (t = 0 … N·dt), both fall models with the lesson's
// parameters; "" when the pendulum cannot fall with them (c1 = 0).
std::string fall_comparison_svg(const WalkSpec& spec);

// Seed mode's largest drift per state (in L) for each N, with N·dt kept at the walk's, so
// the fall lasts as long; a walk the solver refuses at some N leaves that N out.
struct DriftAtN {
  int n;
  double lift, step, pullup;
};
std::vector<DriftAtN> drift_against_n(const WalkSpec& spec, const std::vector<int>& ns);
// Those drifts on log–log axes, with a dashed 1/N line through the lift's first point.
std::string drift_plot_svg(const std::vector<DriftAtN>& drifts);

// What a lesson's text promises (its summary and state narratives): a comparison of the
// falls when it talks about the pendulum in a seed-gait walk, a drift plot when its
// summary is about the drift against N.
bool promises_fall_comparison(const Lesson& lesson);
bool promises_drift_plot(const Lesson& lesson);

}  // namespace walk
