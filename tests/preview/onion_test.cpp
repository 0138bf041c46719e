// Onion skin (issue 13, missing 3): which poses are ghosts, and the keys and options that
// turn it on; the side view as the class's default, the orbit view a key away.
#include <catch2/catch.hpp>

#include <set>

#include "preview/controller.h"
#include "preview/onion.h"
#include "preview/options.h"
#include "preview/status_json.h"
#include "solver/base/input_error.h"
#include "solver/cli/walk_options.h"

using namespace preview;

namespace {

ViewState stick_walk() {
  walk::WalkOptions options;
  options.figure = "stick";
  return ViewState{Session(walk::make_walk_spec(options))};
}

PreviewOptions parse(std::vector<std::string> args) {
  args.insert(args.begin(), "walk-preview");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return parse_options(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("the onion skin's ghosts are the ends of the current step's states", "[onion]") {
  ViewState state = stick_walk();
  const walk::Timeline& tl = state.timeline();
  const int current = tl.at_state(walk::StateKind::Step, 0.5, 1).index;  // in step 1
  CHECK(onion_frames(tl, current, {}).empty());                          // off
  const std::vector<int> ghosts = onion_frames(tl, current, {true, 0});
  // Step 1's states, each ending at its last frame: rest, lift, step, pull-up.
  std::vector<int> ends;
  for (const walk::StateSpan& span : tl.spans) {
    if (span.step == 1) ends.push_back(span.last);
  }
  REQUIRE(ends.size() >= 4);
  CHECK(ghosts == ends);
  for (const int g : ghosts) CHECK(tl.frames[static_cast<size_t>(g)].step == 1);
  // The lift's end is the pose the step starts from; the current frame is never a ghost.
  CHECK(std::count(ghosts.begin(), ghosts.end(), tl.at_state(walk::StateKind::Lift, 1, 1).index) ==
        1);
  const int end_of_step = tl.at_state(walk::StateKind::Step, 1, 1).index;
  CHECK(std::count(ghosts.begin(), ghosts.end(), end_of_step) == 1);
  CHECK(onion_frames(tl, end_of_step, {true, 0}).size() == ends.size() - 1);
}

TEST_CASE("onion skin every K frames: K apart from the step's first frame", "[onion]") {
  ViewState state = stick_walk();
  const walk::Timeline& tl = state.timeline();
  int first = 1 << 30, last = -1;
  for (const walk::StateSpan& span : tl.spans) {
    if (span.step != 0) continue;
    first = std::min(first, span.first);
    last = std::max(last, span.last);
  }
  const int current = first + 3;
  const std::vector<int> ghosts = onion_frames(tl, current, {true, 10});
  REQUIRE(!ghosts.empty());
  CHECK(ghosts.front() == first);
  for (size_t i = 1; i < ghosts.size(); ++i) CHECK(ghosts[i] - ghosts[i - 1] == 10);
  CHECK(ghosts.back() <= last);
  CHECK(ghosts.back() + 10 > last);
  CHECK(static_cast<int>(ghosts.size()) == (last - first) / 10 + 1);
}

TEST_CASE("walk-preview --onion takes states or a number of frames, k turns it on and off",
          "[onion][cli]") {
  CHECK(parse_onion("states").every == 0);
  CHECK(parse_onion("5").every == 5);
  for (const char* bad : {"0", "-3", "1001", "5x", "", "stat"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_onion(bad), Catch::Contains("allowed 'states' or a number of frames"));
  }
  const PreviewOptions options = parse({"--onion", "4", "--plot"});
  CHECK(options.onion.on);
  CHECK(options.onion.every == 4);
  CHECK(options.plot);
  CHECK_FALSE(parse({}).onion.on);

  ViewState state = stick_walk();
  press(state, "k");
  CHECK(state.onion.on);
  CHECK(state.notice == "onion skin: states");
  CHECK(status_json(state).find("\"onion\": \"states\"") != std::string::npos);
  press(state, "k");
  CHECK_FALSE(state.onion.on);
  press(state, "a");
  CHECK(state.plot);
  CHECK(status_json(state).find("\"plot\": true") != std::string::npos);
}

TEST_CASE("the side view is the default, o is the 3/4 view and c keeps the view", "[camera]") {
  CHECK(parse({}).view == ViewMode::Side);
  CHECK(parse({"--view", "orbit"}).view == ViewMode::Orbit);
  ViewState state = stick_walk();
  CHECK(state.camera.mode == ViewMode::Side);
  press(state, "o");
  CHECK(state.camera.mode == ViewMode::Orbit);
  state.camera.orbit(0.3, 0.2);
  state.camera.zoom_by(2);
  press(state, "c");
  CHECK(state.camera.mode == ViewMode::Orbit);
  CHECK(state.camera.zoom == 1.0);
  CHECK(state.camera.yaw == Camera{}.yaw);
  press(state, "v");
  CHECK(state.camera.mode == ViewMode::Side);
}
