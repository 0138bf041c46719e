#include "preview/session.h"

#include "solver/base/input_error.h"
#include "solver/model/state_machine.h"

namespace preview {

namespace {
struct Solved {
  walk::Timeline exact, seed;
  std::string companion_refused;
};

// The walk and what it is shown beside: the seed's walk in exact and in seed IK; a natural
// walk (which needs exact IK) beside the seed's walk of the same figure and parameters.
// Only the walk asked for must solve, as walk-solve would solve it: the one beside it may be
// refused where it is not (seed IK with damping = 1 misses its touch-down, the seed's walk
// beside a natural one with dt = 0.04 s overshoots its step). Then its slot holds the walk
// itself, and the reason is kept for m and b to say.
Solved solve_both(const walk::WalkSpec& spec) {
  walk::WalkSpec exact = spec, seed = spec;
  exact.ik = walk::IkMode::Exact;
  seed.ik = walk::IkMode::Seed;
  if (spec.gait == walk::Gait::Natural) {
    seed.ik = walk::IkMode::Exact;
    seed.gait = walk::Gait::Seed;
  }
  const bool exact_asked = spec.gait == walk::Gait::Natural || spec.ik == walk::IkMode::Exact;
  Solved solved;
  walk::Timeline& asked = exact_asked ? solved.exact : solved.seed;
  walk::Timeline& beside = exact_asked ? solved.seed : solved.exact;
  asked = walk::solve_walk(exact_asked ? exact : seed);
  try {
    beside = walk::solve_walk(exact_asked ? seed : exact);
  } catch (const walk::InputError& error) {
    beside = asked;
    solved.companion_refused = error.what();
  }
  return solved;
}
// Two steps and the margin of half a step either side: the camera follows a longer walk.
double follow_width_of(const walk::Timeline& timeline) {
  const SceneBox two = scene_box_of(timeline, 2);
  return two.max.x() - two.min.x() + timeline.spec.params.s;
}
}  // namespace

SceneBox scene_box_of(const walk::Timeline& timeline, int steps) {
  SceneBox box;
  box.min = walk::Vec3::Constant(1e300);
  box.max = walk::Vec3::Constant(-1e300);
  for (const walk::Frame& frame : timeline.frames) {
    if (frame.step >= steps) continue;
    const auto shapes = walk::make_shapes(timeline.spec.figure, timeline.spec.params, frame);
    const auto [lo, hi] = walk::bounds(shapes);
    box.min = box.min.cwiseMin(lo);
    box.max = box.max.cwiseMax(hi);
  }
  box.min.y() = std::min(box.min.y(), 0.0);  // the ground is part of the picture
  return box;
}

Session::Session(const walk::WalkSpec& spec) : spec_(spec) {
  Solved solved = solve_both(spec_);
  exact_ = std::move(solved.exact);
  seed_ = std::move(solved.seed);
  companion_refused_ = std::move(solved.companion_refused);
  box_ = scene_box_of(exact_);
  follow_width_ = follow_width_of(exact_);
}

std::string Session::companion_name() const {
  if (spec_.gait == walk::Gait::Natural) return "the seed's walk";
  return spec_.ik == walk::IkMode::Exact ? "seed IK" : "exact IK";
}

const walk::Timeline& Session::timeline(walk::IkMode mode) const {
  return mode == walk::IkMode::Exact ? exact_ : seed_;
}

std::optional<std::string> Session::change(const std::function<void(walk::WalkSpec&)>& edit) {
  walk::WalkSpec next = spec_;
  try {
    edit(next);
    Solved solved = solve_both(next);
    exact_ = std::move(solved.exact);
    seed_ = std::move(solved.seed);
    companion_refused_ = std::move(solved.companion_refused);
  } catch (const walk::InputError& error) {
    return std::string(error.what());
  }
  spec_ = next;
  box_ = scene_box_of(exact_);
  follow_width_ = follow_width_of(exact_);
  return std::nullopt;
}

}  // namespace preview
