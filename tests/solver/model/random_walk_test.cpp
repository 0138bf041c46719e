// The model never lies (issue 14): over random parameter sets that draw every parameter in
// its documented range, × 4 figures × 2 falls × 2 IK modes, each walk is either refused in
// one line (InputError) or keeps every invariant of tests/support/invariants.h, and in
// exact mode its seams are as smooth as the states around them (kSeamRatioBound). A failure
// prints the walk-solve command that solves the same walk.
//
// WALK_RANDOM_SETS (default 1000) sets the number of parameter sets a figure;
// scripts/random-walks.sh runs a larger one, with N up to its range's 10000.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "solver/base/input_error.h"
#include "solver/model/state_machine.h"
#include "tests/support/invariants.h"

namespace walk {
namespace {

int env_int(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text ? std::atoi(text) : fallback;
}

// The walk of `spec`, or nothing where it is refused: then in one line (never half a walk),
// counted under the message's head in `reasons`, and kept in `examples` while it is short.
std::optional<Timeline> solved_or_refused(const WalkSpec& spec, std::map<std::string, int>& reasons,
                                          std::vector<std::string>* examples = nullptr) {
  try {
    return solve_walk(spec);
  } catch (const InputError& e) {
    const std::string message = e.what();
    REQUIRE(!message.empty());
    REQUIRE(message.find('\n') == std::string::npos);
    ++reasons[message.substr(0, message.find_first_of(":=("))];
    if (examples && examples->size() < 40) examples->push_back(message);
    return std::nullopt;
  }
}

void run_random_sets(FigureKind figure) {
  const int sets = env_int("WALK_RANDOM_SETS", 1000);
  const int max_N = env_int("WALK_RANDOM_MAX_N", 200);
  std::mt19937 rng(20261215u + static_cast<unsigned>(figure));
  std::uniform_int_distribution<int> steps(1, 4);
  int solved[2] = {0, 0}, refused = 0;
  double worst_seam = 0.0, seed_drift = 0.0;
  std::map<std::string, int> reasons;
  for (int n = 0; n < sets; ++n) {
    const Params params = testing::draw_params(rng, figure, max_N);
    const int k = steps(rng);
    for (IkMode ik : {IkMode::Exact, IkMode::Seed}) {
      for (FallModel fall : {FallModel::Quadratic, FallModel::Pendulum}) {
        WalkSpec spec;
        spec.figure = figure;
        spec.params = params;
        spec.steps = k;
        spec.ik = ik;
        spec.fall = fall;
        INFO(figure_name(figure) << " set " << n << " " << ik_mode_name(ik) << " "
                                 << fall_model_name(fall) << " steps " << k << " N " << params.N
                                 << " L " << params.L << " s " << params.s << " theta1 "
                                 << degrees(params.theta1) << " c1 " << degrees(params.c1) << " c2 "
                                 << degrees(params.c2) << " dt " << params.dt << " zeta_max "
                                 << degrees(params.zeta_max) << " clearance " << params.clearance
                                 << " sv " << params.sv_threshold << " damping " << params.damping
                                 << "\n  to replay: walk-solve " << testing::solve_arguments(spec));
        const std::optional<Timeline> walk = solved_or_refused(spec, reasons);
        if (!walk) {
          ++refused;
          continue;
        }
        const Timeline& tl = *walk;
        testing::check_invariants(tl);
        ++solved[ik == IkMode::Seed];
        if (ik == IkMode::Exact) {
          const double ratio = testing::worst_seam_ratio(tl);
          // Unwrapped, to paste (Catch folds INFO's lines in the middle of numbers).
          if (ratio > testing::kSeamRatioBound) {
            std::cerr << "seam ratio " << ratio << ", to replay: walk-solve "
                      << testing::solve_arguments(spec) << "\n";
          }
          REQUIRE(ratio <= testing::kSeamRatioBound);
          worst_seam = std::max(worst_seam, ratio);
        } else {
          seed_drift = std::max(seed_drift, tl.max_drift);
        }
      }
    }
  }
  std::cout << figure_name(figure) << ": " << sets << " sets x 2 falls x 2 IK modes: " << solved[0]
            << " exact and " << solved[1] << " seed walks solved, " << refused
            << " refused in one line; worst exact seam ratio " << worst_seam
            << ", largest seed drift " << seed_drift << " L\n";
  for (const auto& [reason, count] : reasons) std::cout << "  " << count << "  " << reason << "\n";
  // Enough of the draws solve for the invariants to mean something.
  CHECK(solved[0] >= sets / 10);
  CHECK(solved[1] >= sets / 20);
}

// The natural gait (issue 12) over the same draws: its own parameters and every other one
// drawn (the seed's own are unused by it and must not break it), 2–6 steps, both falls
// (which it ignores), exact IK (seed IK is refused in one line).
void run_random_natural(FigureKind figure) {
  const int sets = env_int("WALK_RANDOM_SETS", 1000) / 2;
  std::mt19937 rng(20261220u + static_cast<unsigned>(figure));
  std::uniform_int_distribution<int> steps(2, 6);
  int solved = 0, refused = 0;
  std::map<std::string, int> reasons;
  std::vector<std::string> examples;
  for (int n = 0; n < sets; ++n) {
    WalkSpec spec;
    spec.figure = figure;
    spec.params = testing::draw_params(rng, figure);
    spec.steps = steps(rng);
    spec.gait = Gait::Natural;
    spec.fall = n % 2 ? FallModel::Pendulum : FallModel::Quadratic;
    spec.ik = n % 10 == 9 ? IkMode::Seed : IkMode::Exact;
    const Params& p = spec.params;
    INFO(figure_name(figure) << " natural set " << n << " steps " << spec.steps << " L " << p.L
                             << " froude " << p.froude << " speed " << p.speed << " duty " << p.duty
                             << " foot " << p.foot_length << " ankle " << p.ankle_height
                             << " knee_swing " << degrees(p.knee_swing) << " zeta_max "
                             << degrees(p.zeta_max) << " dt " << p.dt);
    const std::optional<Timeline> walk = solved_or_refused(spec, reasons, &examples);
    if (!walk) {
      ++refused;
      continue;
    }
    const Timeline& tl = *walk;
    REQUIRE(spec.ik == IkMode::Exact);
    testing::check_invariants(tl);
    ++solved;
  }
  std::cout << figure_name(figure) << " natural: " << sets << " sets: " << solved
            << " walks solved, " << refused << " refused in one line\n";
  for (const auto& [reason, count] : reasons) std::cout << "  " << count << "  " << reason << "\n";
  if (std::getenv("WALK_RANDOM_VERBOSE")) {
    for (const auto& m : examples) std::cout << "    " << m << "\n";
  }
  CHECK(solved >= sets / 4);
}

}  // namespace

TEST_CASE("random natural walks of the two-kneed figures keep every invariant or are refused",
          "[random]") {
  for (FigureKind figure : {FigureKind::Monster2, FigureKind::Snowman, FigureKind::Stick}) {
    run_random_natural(figure);
  }
}

TEST_CASE("random walks of the monster keep every invariant or are refused", "[random]") {
  run_random_sets(FigureKind::Monster);
}
TEST_CASE("random walks of the two-kneed monster keep every invariant or are refused", "[random]") {
  run_random_sets(FigureKind::Monster2);
}
TEST_CASE("random walks of the snowman keep every invariant or are refused", "[random]") {
  run_random_sets(FigureKind::Snowman);
}
TEST_CASE("random walks of the stick person keep every invariant or are refused", "[random]") {
  run_random_sets(FigureKind::Stick);
}

}  // namespace walk
