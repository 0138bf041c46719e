// The player and the keys on a real solved walk: stepping by frame and by state, looping,
// playback, and a re-solve that keeps the class at the same place in the walk.
#include <catch2/catch.hpp>

#include "preview/controller.h"
#include "solver/base/input_error.h"
#include "solver/cli/walk_options.h"
#include "solver/model/params.h"
#include "solver/model/state_machine.h"

using namespace preview;

namespace {
walk::WalkSpec monster_walk() {
  walk::WalkSpec spec;
  spec.figure = walk::FigureKind::Monster;
  spec.params = walk::default_params(spec.figure);
  return spec;
}
}  // namespace

TEST_CASE("next and previous state jump to the first frame of a state") {
  const walk::Timeline timeline = walk::solve_walk(monster_walk());
  Player player;
  player.next_state(timeline);
  CHECK(player.frame() == timeline.spans[1].first);
  CHECK(timeline.frames[player.frame()].state == walk::StateKind::Lift);
  player.step_frames(timeline, 3);
  player.previous_state(timeline);  // back to the start of this state first
  CHECK(player.frame() == timeline.spans[1].first);
  player.previous_state(timeline);
  CHECK(player.frame() == 0);
}

TEST_CASE("stepping wraps with loop on and stops at the ends with loop off") {
  const walk::Timeline timeline = walk::solve_walk(monster_walk());
  const int last = static_cast<int>(timeline.frames.size()) - 1;
  Player player;
  player.step_frames(timeline, -1);
  CHECK(player.frame() == last);
  player.toggle_loop();
  player.step_frames(timeline, 1);
  CHECK(player.frame() == last);
  player.to_start();
  player.step_frames(timeline, -1);
  CHECK(player.frame() == 0);
}

TEST_CASE("playback advances speed/dt frames a second") {
  const walk::Timeline timeline = walk::solve_walk(monster_walk());
  Player player;
  player.toggle_play(timeline);
  player.tick(timeline, 10 * timeline.spec.params.dt + 1e-9);
  CHECK(player.frame() == 10);
  player.faster();
  player.tick(timeline, 10 * timeline.spec.params.dt + 1e-9);
  CHECK(player.frame() == 30);
}

TEST_CASE("a refused change keeps the last good walk and says why") {
  ViewState state{Session(monster_walk())};
  press(state, "n");
  const int frame = state.player.frame();
  // Longer and longer steps: 1.5 m more than the 1 m leg can ever reach.
  for (int i = 0; i < 30; ++i) press(state, "f4");
  CHECK(state.notice.rfind("refused: ", 0) == 0);
  const double s = state.session.spec().params.s;
  CHECK(s < 1.0);
  CHECK(state.session.timeline().spec.params.s == s);  // the walk shown is the last good one
  CHECK(state.player.frame() == frame);
}

TEST_CASE("a re-solve with more frames keeps the state and its fraction") {
  ViewState state{Session(monster_walk())};
  press(state, "n");
  press(state, "n");  // the start of the step state
  for (int i = 0; i < 10; ++i) press(state, "right");
  press(state, "f6");
  REQUIRE(state.session.spec().params.N == 30);
  const walk::Frame& frame = state.frame();
  CHECK(frame.state == walk::StateKind::Step);
  // The step state's first frame is its i = 1 (i = 0 is the lift's last): 10 frames on is
  // i = 11 of 25, and 11/25 of 30 frames is i = 13.2, rounded to 13.
  CHECK(frame.frame_in_state == 13);
}

TEST_CASE("switching figure keeps the parameters the class changed, where they fit") {
  ViewState state{Session(monster_walk())};
  // Nothing changed: the stick person's own defaults.
  press(state, "4");
  CHECK(state.notice == "figure stick");
  CHECK(state.session.spec().params.theta1 == walk::default_params(walk::FigureKind::Stick).theta1);
  // θ₁ up twice (+10°) and more frames on the stick person: the monster walks with them too,
  // on its own body (L = 1 m, not the stick person's 0.43 m).
  press(state, "f2");
  press(state, "f2");
  press(state, "f6");
  const walk::Params stick = state.session.spec().params;
  press(state, "1");
  INFO(state.notice);
  CHECK(state.notice == "figure monster, keeping theta1, N, dt");
  const walk::Params& monster = state.session.spec().params;
  CHECK(state.session.spec().figure == walk::FigureKind::Monster);
  CHECK(monster.theta1 == stick.theta1);
  CHECK(monster.N == stick.N);
  CHECK(monster.L == walk::default_params(walk::FigureKind::Monster).L);
  CHECK(state.session.timeline().spec.params.theta1 == stick.theta1);  // the walk shown, too
  // Back to +5° then −5°: not a change, so not carried.
  press(state, "f1");
  press(state, "f1");
  press(state, "f5");
  press(state, "3");
  CHECK(state.notice == "figure snowman");
}

TEST_CASE("a changed step the new figure cannot reach falls back to its defaults and says so") {
  ViewState state{Session(monster_walk())};
  // s = 0.6 m: within the monster's reach at the end of its fall (1 m legs), beyond the
  // stick person's (0.43 m legs: 2·2L·cos α₁ = 0.53 m).
  for (int i = 0; i < 2; ++i) press(state, "f4");
  REQUIRE(state.notice.rfind("refused", 0) != 0);
  REQUIRE(state.session.spec().params.s == Approx(0.6));
  press(state, "4");
  INFO(state.notice);
  CHECK(state.session.spec().figure == walk::FigureKind::Stick);
  CHECK(state.session.spec().params.s == walk::default_params(walk::FigureKind::Stick).s);
  CHECK(state.notice.rfind("figure stick with its own defaults (s did not fit it: ", 0) == 0);
}

TEST_CASE("fewer or more frames keep the time a state takes, at every figure's defaults") {
  // Issue 13: F5 (N − 5) was refused at every figure's defaults: a shorter fall (N·dt) left
  // the step out of reach. N·dt now stays, so α₁ and every reach do too.
  for (walk::FigureKind figure : {walk::FigureKind::Monster, walk::FigureKind::Monster2,
                                  walk::FigureKind::Snowman, walk::FigureKind::Stick}) {
    walk::WalkSpec spec;
    spec.figure = figure;
    spec.params = walk::default_params(figure);
    ViewState state{Session(spec)};
    const double duration = spec.params.N * spec.params.dt;
    for (const char* key : {"f5", "f5", "f6"}) {
      press(state, key);
      INFO(walk::figure_name(figure) << ": " << state.notice);
      CHECK(state.notice.rfind("refused", 0) != 0);
      const walk::Params& p = state.session.spec().params;
      CHECK(p.N * p.dt == Approx(duration).epsilon(1e-12));
    }
    CHECK(state.session.spec().params.N == spec.params.N - 5);
  }
}

TEST_CASE("a natural walk the seed's walk cannot match is still shown, without b's companion",
          "[controller]") {
  // dt = 0.04 s: the natural walk is fine (walk-solve solves it), the seed's fall over
  // N·dt = 1 s reaches α₁ = 48° and overshoots its 0.5 m step, so the seed's walk is refused.
  walk::WalkOptions options;
  options.figure = "stick";
  options.gait = "natural";
  options.sets = {"dt=0.04"};
  const walk::WalkSpec spec = walk::make_walk_spec(options);
  const walk::Timeline alone = walk::solve_walk(spec);
  walk::WalkSpec seed_walk = spec;
  seed_walk.gait = walk::Gait::Seed;
  REQUIRE_THROWS_AS(walk::solve_walk(seed_walk), walk::InputError);

  ViewState state{Session(spec)};
  CHECK(state.timeline().frames.size() == alone.frames.size());
  CHECK_FALSE(state.session.companion_refused().empty());
  press(state, "b");
  CHECK_FALSE(state.compare);  // nothing to compare it with: said, not drawn
  CHECK(state.notice.find("seed's walk cannot walk") != std::string::npos);

  // From a walk both can do, b on, then dt = 0.04 s typed: the walk changes, b closes.
  options.sets.clear();
  ViewState both{Session(walk::make_walk_spec(options))};
  press(both, "b");
  REQUIRE(both.compare);
  while (std::string(both.params.spec().name) != "dt") press(both, "tab");
  set_param_text(both, both.params.selected, "0.04");
  CHECK(both.session.spec().params.dt == 0.04);
  CHECK_FALSE(both.compare);
  CHECK(both.notice.find("b off") != std::string::npos);
}

TEST_CASE("m leaves a natural walk exact, and says why", "[controller]") {
  walk::WalkOptions options;
  options.figure = "stick";
  options.gait = "natural";
  ViewState state{Session(walk::make_walk_spec(options))};
  const size_t frames = state.timeline().frames.size();
  press(state, "m");
  // Still the natural walk (the seed's walk beside it has other frames), still exact.
  CHECK(state.timeline().spec.gait == walk::Gait::Natural);
  CHECK(state.timeline().frames.size() == frames);
  CHECK(state.session.spec().ik == walk::IkMode::Exact);
  CHECK(state.notice.find("exactly") != std::string::npos);
}

TEST_CASE("an exact walk that seed IK cannot do is shown, m and b say why", "[controller]") {
  // damping = 1 m: exact IK walks (walk-solve solves it), one damped step a frame (seed IK)
  // misses its touch-down, so the walk beside it is refused.
  walk::WalkOptions options;
  options.figure = "stick";
  options.sets = {"damping=1"};
  const walk::WalkSpec spec = walk::make_walk_spec(options);
  walk::WalkSpec seed_ik = spec;
  seed_ik.ik = walk::IkMode::Seed;
  REQUIRE_THROWS_AS(walk::solve_walk(seed_ik), walk::InputError);
  ViewState state{Session(spec)};
  CHECK(state.timeline().frames.size() == walk::solve_walk(spec).frames.size());
  press(state, "m");
  CHECK(state.session.spec().ik == walk::IkMode::Exact);
  CHECK(state.notice.find("seed IK cannot walk") != std::string::npos);
  press(state, "b");
  CHECK_FALSE(state.compare);
}

TEST_CASE("F5 and F6 leave a natural walk as it is, and say what sets its frames", "[controller]") {
  walk::WalkOptions options;
  options.figure = "stick";
  options.gait = "natural";
  ViewState state{Session(walk::make_walk_spec(options))};
  const walk::Params before = state.session.spec().params;
  const size_t frames = state.timeline().frames.size();
  for (const char* key : {"f5", "f6"}) {
    press(state, key);
    CHECK(state.session.spec().params.N == before.N);
    CHECK(state.session.spec().params.dt == before.dt);  // F5 had made it 0.025 s
    CHECK(state.timeline().frames.size() == frames);
    CHECK(state.notice.find("dt apart") != std::string::npos);
  }
  // The parameter panel's N steps the same way, and its notice names no key it did not use.
  state.notice.clear();
  state.params.open = true;
  const int n_row = static_cast<int>(walk::find_param("N") - walk::param_specs().data());
  preview::step_param(state, n_row, +1);
  CHECK(state.session.spec().params.N == before.N);
  CHECK(state.notice.find("dt apart") != std::string::npos);
  CHECK(state.notice.find("F5") == std::string::npos);
}
