// `r` in the class view renders the walk on screen: walk-render gets the same walk, gait
// included (a natural walk drawn as the seed's would be another walk).
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "preview/render_launcher.h"
#include "solver/model/params.h"

namespace preview {

namespace {
std::string value_after(const std::vector<std::string>& args, const std::string& option) {
  const auto at = std::find(args.begin(), args.end(), option);
  return at != args.end() && at + 1 != args.end() ? *(at + 1) : "";
}
}  // namespace

TEST_CASE("r hands walk-render the walk's gait, figure, frame and changed parameters") {
  walk::WalkSpec spec;
  spec.figure = walk::FigureKind::Stick;
  spec.params = walk::default_params(spec.figure);
  spec.steps = 6;
  spec.gait = walk::Gait::Natural;
  spec.params.froude = 0.25;
  const auto args = RenderLauncher::arguments(spec, 40, "out/f.png");
  CHECK(value_after(args, "--gait") == "natural");
  CHECK(value_after(args, "--figure") == "stick");
  CHECK(value_after(args, "--frame") == "40");
  CHECK(value_after(args, "--set") == "froude=0.25");  // the one parameter changed
  spec.gait = walk::Gait::Seed;
  CHECK(value_after(RenderLauncher::arguments(spec, 0, "out/f.png"), "--gait") == "seed");
}

}  // namespace preview
