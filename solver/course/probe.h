// The probe language: how a worked example names the one number it checks against the
// solver. A probe is a dotted path, read left to right, or an arithmetic expression of such
// paths and numbers. lessons/README.md lists every name; in short:
//
//   probe    := term { (" + " | " - " | " * " | " / ") term }    (spaces around operators;
//                                                                  * and / bind tighter)
//   term     := NUMBER | [ "with(" NAME=VALUE,... ")." ] path
//   (with(...) overrides the walk for that term only, like an example's [inputs])
//   path     := segment { "." segment }
//   segment  := NAME [ "(" [NAME=]VALUE,... ")" ] { "[" INT "]" }
//
// Timeline probes solve the example's walk and read it:
//   lift.end.foot_r.x     step.frame(12).alpha_deg     pullup[1].at(0.5).hip.y
//   pullup.min.foot_l.y   step.drift   pullup.frames   walk.end.time   walk.max_drift
// (STATE[k] is state STATE of step k, default 0; `walk` is every frame; frame(i) counts
// from the state's first frame; at(f) is the frame a fraction f through it.)
//
// Equation probes call the equation functions directly, arguments in written units
// (degrees, metres, seconds), the rest from the walk's parameters:
//   lift_end.x (eq. 2)    lift_foot(theta=30,zeta=10).y (eq. 3)    step_foot(...).x (eq. 9)
//   pullup_start.y (eq. 11)   pullup_hip(beta=80,zeta=20).x (eq. 13)
//   jacobian.lift(theta=30,zeta=10)[0][1]    pinv.lift(theta=0,zeta=0)[1][0]
//   pinv_step.lift(theta=0,zeta=0,dx=0.01,dy=0).dzeta_deg    svd.step(...).sigma1
//   knee_back.pullup(x=0.4,y=0.9).beta_deg   fall.quadratic(t=0.5).alpha_deg
//   fall.pendulum(i=25).alpha_deg            pendulum.energy_drift
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "solver/course/lesson.h"
#include "solver/model/timeline.h"

namespace walk {

struct ProbeArg {
  std::string name;  // empty for a positional argument, as in frame(12)
  std::string value;
};

struct ProbeSegment {
  std::string name;
  std::vector<ProbeArg> args;
  bool called = false;       // written with parentheses
  std::vector<int> indices;  // [i][j]
};

struct ProbeTerm {
  char op = '+';  // the operator before this term ('+' for the first)
  bool constant = false;
  double value = 0.0;  // when constant
  WalkOverrides with;  // from a leading with(...)
  std::vector<ProbeSegment> path;
};

struct Probe {
  std::string text;
  std::vector<ProbeTerm> terms;
};

// Parses a probe and checks its first names; throws InputError naming the fault (and the
// nearest valid name for a misspelt one).
Probe parse_probe(const std::string& text);

// Whether a probe reads a solved timeline (so the walk's IK mode and fall model matter).
bool probe_reads_timeline(const Probe& probe);

// Solves a walk (the checker passes a caching solver).
using SolveWalk = std::function<const Timeline&(const WalkSpec&)>;

// The probe's value in written units, on the walk `spec`. Throws InputError for names the
// parse could not check (a misspelt quantity, a frame out of range, a missing argument).
double evaluate_probe(const Probe& probe, const WalkSpec& spec, const SolveWalk& solve);

}  // namespace walk
