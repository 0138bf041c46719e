// The state machine's worked examples (numbers derived by hand in the comments) and the
// invariants of every timeline over random parameter sets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "solver/model/state_machine.h"
#include "tests/support/invariants.h"

using namespace walk;

namespace {
const Frame& last_of(const Timeline& tl, StateKind state, int step = 0) {
  for (const StateSpan& s : tl.spans) {
    if (s.state == state && s.step == step) return tl.frames[static_cast<size_t>(s.last)];
  }
  FAIL("no such state");
  return tl.frames.front();
}
}  // namespace

TEST_CASE("worked example: the lift ends at theta = zeta = theta1 with the foot at eq. (2)") {
  // θ₁ = 40°, L = 0.5: x₁ = 0.5 sin 40° = 0.3213938, y₁ = 0.5 − 0.5 cos 40° = 0.1169778.
  // θ = ζ = θ₁ is the pose with the shin vertical: eq. (3) gives the same point.
  const Timeline tl = solve_walk(WalkSpec{});
  const Frame& f = last_of(tl, StateKind::Lift);
  CHECK(degrees(f.pose.right.theta) == Approx(40.0).epsilon(1e-9));
  CHECK(degrees(f.pose.right.zeta) == Approx(40.0).epsilon(1e-9));
  CHECK(at(f.joints, Joint::FootR).x() == Approx(0.3213938048).epsilon(1e-9));
  CHECK(at(f.joints, Joint::FootR).y() == Approx(0.1169777784).epsilon(1e-9));
  CHECK(f.frame_in_state == 25);
}

TEST_CASE("worked example: the step ends with the foot at (s, 0) and alpha = alpha1") {
  // α₁ = 72° (eq. 8, see fall_test); the hip is at 2L(cos 72°, sin 72°) = (0.309017, 0.951057).
  const Timeline tl = solve_walk(WalkSpec{});
  const Frame& f = last_of(tl, StateKind::Step);
  CHECK(degrees(f.alpha) == Approx(72.0).epsilon(1e-12));
  CHECK(at(f.joints, Joint::FootR).x() == Approx(0.5).epsilon(1e-10));
  CHECK(std::abs(at(f.joints, Joint::FootR).y()) < 1e-10);
  CHECK(f.pose.hip.x() == Approx(0.3090169944).epsilon(1e-9));
  CHECK(f.pose.hip.y() == Approx(0.9510565163).epsilon(1e-9));
  // The stance foot (the pivot) has not moved from (0, 0).
  CHECK(at(f.joints, Joint::FootL).head<2>().norm() < 1e-12);
}

TEST_CASE("worked example: the pull-up ends with the hip at (s, 2L) and both legs straight") {
  const Timeline tl = solve_walk(WalkSpec{});
  const Frame& f = last_of(tl, StateKind::Pullup);
  CHECK(f.pose.hip.x() == Approx(0.5).epsilon(1e-10));
  CHECK(f.pose.hip.y() == Approx(1.0).epsilon(1e-10));
  CHECK(std::abs(f.pose.right.zeta) < 1e-5);  // ζ → 0 at full reach: |error| ≈ Lζ²/4
  CHECK(std::abs(f.pose.right.theta) < 1e-5);
  CHECK(std::abs(f.pose.left.theta) < 1e-9);
  CHECK(degrees(f.beta) == Approx(90.0).epsilon(1e-6));
  // The dragged left foot has come forward to the planted one.
  CHECK(at(f.joints, Joint::FootL).x() == Approx(0.5).epsilon(1e-9));
}

TEST_CASE("worked example: K steps end at rest with the hips at x = K s") {
  for (int K : {1, 2, 5}) {
    WalkSpec spec;
    spec.steps = K;
    const Timeline tl = solve_walk(spec);
    const Frame& end = tl.frames.back();
    CHECK(end.state == StateKind::Rest);
    CHECK(end.pose.hip.x() == Approx(K * 0.5).epsilon(1e-10));
    CHECK(end.pose.hip.y() == Approx(1.0).epsilon(1e-10));
    // Step k starts with the hips at x = k·s.
    for (const StateSpan& s : tl.spans) {
      if (s.state != StateKind::Rest || s.first == 0) continue;
      const Frame& f = tl.frames[static_cast<size_t>(s.first)];
      if (f.index == end.index) continue;
      CHECK(f.pose.hip.x() == Approx(f.step * 0.5).epsilon(1e-10));
    }
  }
}

TEST_CASE("each state starts from the pose the last one ended in, emitted once") {
  for (IkMode ik : {IkMode::Exact, IkMode::Seed}) {
    WalkSpec spec;
    spec.ik = ik;
    spec.steps = 2;
    const Timeline tl = solve_walk(spec);
    for (size_t k = 1; k < tl.spans.size(); ++k) {
      const StateSpan& span = tl.spans[k];
      const Frame& before = tl.frames[static_cast<size_t>(span.first - 1)];
      const Frame& first = tl.frames[static_cast<size_t>(span.first)];
      double gap = 0, inside = 0;
      for (size_t j = 0; j < first.joints.size(); ++j) {
        gap = std::max(gap, (first.joints[j] - before.joints[j]).norm());
      }
      for (int i = span.first + 1; i <= span.last; ++i) {
        const Frame& f = tl.frames[static_cast<size_t>(i)];
        const Frame& g = tl.frames[static_cast<size_t>(i - 1)];
        for (size_t j = 0; j < f.joints.size(); ++j) {
          inside = std::max(inside, (f.joints[j] - g.joints[j]).norm());
        }
      }
      INFO(ik_mode_name(ik) << ": " << state_name(tl.spans[k - 1].state) << " -> "
                            << state_name(span.state));
      CHECK(gap == Approx(span.seam).margin(1e-15));
      if (span.state != StateKind::Rest) {
        // The state's i = 0 is the frame before it: its first frame moves on from there,
        // by no more than its frames move inside (the eased start), never repeating it.
        CHECK(first.frame_in_state == 1);
        CHECK(gap > 0);
        CHECK(gap <= inside);
      } else if (ik == IkMode::Exact) {
        CHECK(gap <= 1e-12);  // the pull-up ends in the rest pose
      } else {
        // Seed mode's open loop ends the pull-up off the rest pose: the figure jumps into
        // it, and the jump is the rest's drift. A hip left δ too low holds the phase-1 stick
        // at θ = acos(1 − δ/2L) ≈ √(δ/L), so its foot jumps by at most 2L·√(δ/L) (+ δ).
        const double delta = tl.spans[k - 1].drift * spec.params.L;
        CHECK(gap <= 2 * spec.params.L * std::sqrt(delta / spec.params.L) * 1.01 + delta);
        CHECK(gap > 0);
        CHECK(span.drift == Approx(gap / spec.params.L).epsilon(1e-12));
        CHECK(tl.max_drift >= span.drift);
      }
    }
  }
}

TEST_CASE("the phase-1 dragged foot never digs into the ground (erratum)") {
  // With dtheta4 = 5°, θ would reach 0 in 4 frames while the hip is still low: the plain
  // schedule puts the straight 2L stick's foot at y = y_hip − 2L < 0.
  WalkSpec spec;
  spec.params.dtheta4 = radians(5);
  const Timeline tl = solve_walk(spec);
  bool dragged = false;
  for (const Frame& f : tl.frames) {
    REQUIRE(at(f.joints, Joint::FootL).y() >= -1e-12);
    if (f.state == StateKind::Pullup && f.frame_in_state > 4 && f.frame_in_state < 20) {
      dragged = dragged || std::abs(at(f.joints, Joint::FootL).y()) < 1e-12;
    }
  }
  CHECK(dragged);  // the foot really drags along y = 0
}

TEST_CASE("a slow dtheta4 gives the pull-up extra frames until theta reaches 0") {
  // θ starts at 90° − α₁ = 18°; at 0.25°/frame it needs 72 frames > N = 25.
  WalkSpec spec;
  spec.params.dtheta4 = radians(0.25);
  spec.steps = 1;
  const Timeline tl = solve_walk(spec);
  const StateSpan& pull = tl.spans[3];
  REQUIRE(pull.state == StateKind::Pullup);
  CHECK(pull.last - pull.first + 1 == 72);  // frames i = 1 … 72
  CHECK(std::abs(tl.frames[static_cast<size_t>(pull.last)].pose.left.theta) < 1e-12);
}

TEST_CASE("every invariant holds over 200 random parameter sets, both falls, both IK modes") {
  std::mt19937 rng(2026);
  int walks = 0;
  for (IkMode ik : {IkMode::Exact, IkMode::Seed}) {
    for (FallModel fall : {FallModel::Quadratic, FallModel::Pendulum}) {
      for (int n = 0; n < 50; ++n) {
        const WalkSpec spec = testing::random_spec(rng, FigureKind::Monster, ik, fall);
        const Timeline tl = solve_walk(spec);
        INFO("walk " << walks << " N=" << spec.params.N << " s=" << spec.params.s);
        testing::check_invariants(tl);
        const Frame& end = tl.frames.back();
        if (ik == IkMode::Exact) {
          REQUIRE(end.pose.hip.x() == Approx(spec.steps * spec.params.s).epsilon(1e-9));
          REQUIRE(tl.max_drift <= 1e-9);
        }
        ++walks;
      }
    }
  }
  CHECK(walks == 200);
}

TEST_CASE(
    "a place by state (step:0.5, pullup:1:2) finds the frame in that step's state, or says what is "
    "allowed") {
  WalkSpec spec;
  spec.figure = FigureKind::Stick;
  spec.params = default_params(spec.figure);
  spec.steps = 3;
  const Timeline t = solve_walk(spec);
  const StateAt first = parse_state_at("step:0.5");
  CHECK(first.state == StateKind::Step);
  CHECK(first.fraction == 0.5);
  CHECK(first.step == 0);
  const StateAt third = parse_state_at("pullup:1:2");
  CHECK(third.step == 2);
  // The frame lies inside the span of that step's state, at the fraction's place.
  for (const StateAt& at : {first, third}) {
    const Frame& f = t.at_state(at.state, at.fraction, at.step);
    bool inside = false;
    for (const StateSpan& span : t.spans) {
      if (span.state != at.state || span.step != at.step) continue;
      inside = f.index >= span.first && f.index <= span.last;
      CHECK(f.index ==
            span.first + static_cast<int>(std::lround(at.fraction * (span.last - span.first))));
    }
    CHECK(inside);
  }
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message([] { parse_state_at("step"); }), Catch::Contains("STATE:FRACTION"));
  CHECK_THAT(message([] { parse_state_at("step:1.5"); }), Catch::Contains("[0, 1]"));
  CHECK_THAT(message([] { parse_state_at("step:0.5x"); }), Catch::Contains("[0, 1]"));
  CHECK_THAT(message([] { parse_state_at("step:0.5:1.5"); }), Catch::Contains("whole number"));
  CHECK_THAT(message([] { parse_state_at("walk:0.5"); }), Catch::Contains("walk"));
  CHECK_THAT(message([&] { t.at_state(StateKind::Step, 0.5, 3); }),
             Catch::Contains("allowed steps [0, 2]"));
  // A state the gait does not have at all: the states it has.
  CHECK_THAT(message([&] { t.at_state(StateKind::Single, 0.5, 0); }),
             Catch::Contains("no state 'single' (a seed gait); allowed rest,lift,step,pullup"));
}

TEST_CASE("mid-stride, a still's default, is in the first step's swing of either gait") {
  // `walk-render still --gait natural` asked for step:0.5, which a natural walk does not
  // have: "no state 'step' in step 0; allowed steps [0, 1]", whatever --at was not given.
  for (const Gait gait : {Gait::Seed, Gait::Natural}) {
    WalkSpec spec;
    spec.figure = FigureKind::Stick;
    spec.params = default_params(spec.figure);
    spec.gait = gait;
    spec.steps = 3;
    const Timeline t = solve_walk(spec);
    const StateAt at = mid_stride(gait);
    INFO(gait_name(gait));
    const Frame& f = t.at_state(at.state, at.fraction, at.step);
    // The frame half-way through the first span of the swing state, the right leg swinging.
    const StateKind swing = gait == Gait::Natural ? StateKind::Single : StateKind::Step;
    const auto span = std::find_if(t.spans.begin(), t.spans.end(),
                                   [&](const StateSpan& s) { return s.state == swing; });
    REQUIRE(span != t.spans.end());
    CHECK(span->step == 0);
    CHECK(f.state == swing);
    CHECK(f.index >= span->first);
    CHECK(f.index <= span->last);
    CHECK(std::abs(2 * f.index - (span->first + span->last)) <= 2);
    // Its swing foot is off the ground and its stance foot on it.
    CHECK(f.contact_right == Contact::Swing);
    CHECK(f.contact_left != Contact::Swing);
  }
}
