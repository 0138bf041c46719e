// The class view's text panel: what the HUD says about a frame.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "preview/hud_text.h"
#include "solver/model/state_machine.h"

namespace {

std::string all_text(const walk::Timeline& tl, const walk::Frame& f) {
  std::string text;
  for (const preview::HudLine& line : preview::hud_lines(tl, f)) text += line.text + "\n";
  return text;
}

}  // namespace

TEST_CASE("the HUD counts a state's frames 1 to n and never shows -0.000", "[hud]") {
  walk::WalkSpec spec;
  spec.steps = 1;
  const walk::Timeline tl = walk::solve_walk(spec);
  const int N = spec.params.N;
  // Rest is one frame; the lift's are i = 1 … N.
  CHECK(all_text(tl, tl.frames[0]).find("at rest") != std::string::npos);
  CHECK(all_text(tl, tl.frames[1]).find("frame 1 of " + std::to_string(N)) != std::string::npos);
  CHECK(
      all_text(tl, tl.frames[static_cast<size_t>(N)]).find("frame " + std::to_string(N) + " of ") !=
      std::string::npos);
  // The pull-up's last frame has the straight support leg: J's ∂y/∂ζ = −L cos(β − ζ) at
  // β = 90°, ζ = 0 is −L·cos 90° ≈ −3e-17, which printed as "-0.000".
  const walk::Frame& last_pullup = tl.frames[tl.frames.size() - 2];
  REQUIRE(last_pullup.state == walk::StateKind::Pullup);
  const std::string text = all_text(tl, last_pullup);
  INFO(text);
  CHECK(text.find("-0.000") == std::string::npos);
  CHECK(text.find("-0.0\u00b0") == std::string::npos);
}

TEST_CASE("the HUD counts steps from 0, as --at STATE:FRACTION:STEP does", "[hud]") {
  walk::WalkSpec spec;
  spec.steps = 2;
  const walk::Timeline tl = walk::solve_walk(spec);
  // --at lift:0.5:1 is the second step's lift; the HUD names it step 1, of steps 0–1.
  const walk::Frame& frame = tl.at_state(walk::StateKind::Lift, 0.5, 1);
  CHECK(frame.step == 1);
  const std::string text = all_text(tl, frame);
  INFO(text);
  CHECK(text.find("step 1 of 0\u20131") != std::string::npos);
  CHECK(text.find("step 2") == std::string::npos);
}

TEST_CASE("α's fan is at the foot whose line to the hip makes α with the ground", "[hud]") {
  // α is the support leg's angle with the ground ahead of its foot: the direction from that
  // foot to the hip, in every frame of every state (the pull-up's is the leg just planted).
  for (const walk::FigureKind figure :
       {walk::FigureKind::Monster, walk::FigureKind::Monster2, walk::FigureKind::Stick}) {
    for (const walk::Gait gait : {walk::Gait::Seed, walk::Gait::Natural}) {
      if (figure == walk::FigureKind::Monster && gait == walk::Gait::Natural) continue;
      walk::WalkSpec spec;
      spec.figure = figure;
      spec.params = walk::default_params(figure);
      spec.gait = gait;
      spec.steps = 2;
      const walk::Timeline tl = walk::solve_walk(spec);
      int pullups = 0;
      for (const walk::Frame& f : tl.frames) {
        INFO(walk::figure_name(figure) << " " << walk::gait_name(gait) << " frame " << f.index
                                       << " " << walk::state_name(f.state));
        const walk::Side side = preview::alpha_side(f);
        const walk::Vec3 foot =
            walk::at(f.joints, side == walk::Side::Right ? walk::Joint::FootR : walk::Joint::FootL);
        const walk::Vec3 hip = walk::at(f.joints, walk::Joint::Hip);
        CHECK(std::atan2(hip.y() - foot.y(), hip.x() - foot.x()) == Approx(f.alpha).margin(1e-9));
        pullups += f.state == walk::StateKind::Pullup;
      }
      if (gait == walk::Gait::Seed) CHECK(pullups > 0);
    }
  }
}
