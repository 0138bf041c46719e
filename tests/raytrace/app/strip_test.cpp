// The strip's pose selection: poses spread along the body's path rather than over frame
// numbers, the hips and the head of each at least the figure's width ahead of the last
// pose's, fewer poses when the walk is too short.
#include <catch2/catch.hpp>
#include <cmath>

#include "raytrace/app/drivers.h"
#include "raytrace/app/walk_scene.h"
#include "solver/model/state_machine.h"

using walk::rt::strip_frames;
using Tracks = std::vector<std::vector<double>>;

namespace {

struct StickWalk {
  Tracks tracks;  // the hips' x and the head's x, one a frame
  double width;   // the standing figure's extent along x
};

// The same tracks and spacing the strip driver uses.
StickWalk stick_walk(int steps) {
  walk::WalkSpec spec;
  spec.figure = walk::FigureKind::Stick;
  spec.params = walk::default_params(spec.figure);
  spec.steps = steps;
  const walk::Timeline timeline = walk::solve_walk(spec);
  StickWalk w{Tracks(2), 0.0};
  for (const walk::Frame& f : timeline.frames) {
    w.tracks[0].push_back(walk::at(f.joints, walk::Joint::Hip).x());
    w.tracks[1].push_back(walk::at(f.joints, walk::Joint::Head).x());
  }
  const auto box =
      walk::rt::box_of(walk::make_shapes(spec.figure, spec.params, timeline.frames[0]));
  w.width = box[1].x - box[0].x;
  return w;
}

// The picks are in order, start at the first frame, end at the last, and every track moves
// at least `spacing` from one pick to the next.
void check_spread(const std::vector<int>& picks, const Tracks& tracks, double spacing) {
  REQUIRE(!picks.empty());
  const int frames = static_cast<int>(tracks.front().size());
  CHECK(picks.back() == frames - 1);
  if (picks.size() > 1) CHECK(picks.front() == 0);
  for (size_t i = 1; i < picks.size(); ++i) {
    INFO("poses " << i - 1 << " and " << i << ": frames " << picks[i - 1] << ", " << picks[i]);
    CHECK(picks[i] > picks[i - 1]);
    for (const std::vector<double>& t : tracks) CHECK(t[picks[i]] - t[picks[i - 1]] >= spacing);
  }
}

}  // namespace

TEST_CASE(
    "strip poses on the stick walk: hips and head at least the figure's width ahead of the "
    "last pose's") {
  for (const auto& [steps, wanted] : {std::pair{1, 7}, std::pair{2, 7}, std::pair{4, 9}}) {
    INFO(steps << " steps, --poses " << wanted);
    const StickWalk w = stick_walk(steps);
    REQUIRE(w.width > 0.1);  // the head alone is wider than that
    const std::vector<int> picks = strip_frames(w.tracks, wanted, w.width);
    check_spread(picks, w.tracks, w.width);
    // As many as fit: at least one pose a step, plus the start.
    CHECK(static_cast<int>(picks.size()) >= std::min(wanted, steps + 1));
    CHECK(static_cast<int>(picks.size()) <= wanted);
  }
  // What this replaced: evenly in frame index, two poses stand on the same spot (the hips
  // do not move while the swing leg lifts), so the check above can fail.
  const StickWalk two = stick_walk(2);
  const std::vector<double>& hip = two.tracks[0];
  const int last = static_cast<int>(hip.size()) - 1;
  double closest = 1e9;
  for (int i = 1; i < 7; ++i)
    closest = std::min(closest, hip[last * i / 6] - hip[last * (i - 1) / 6]);
  CHECK(closest < two.width);
  // And spacing the hips alone puts a head leaning at the end of the fall onto the next
  // upright one: the head track matters.
  const std::vector<int> by_hips = strip_frames({hip}, 7, two.width);
  double heads = 1e9;
  for (size_t i = 1; i < by_hips.size(); ++i) {
    heads = std::min(heads, two.tracks[1][by_hips[i]] - two.tracks[1][by_hips[i - 1]]);
  }
  CHECK(heads < two.width);
}

TEST_CASE("strip poses are spread evenly in distance, not in frame number") {
  // Standing still for 50 frames, then 1 m in 50 frames.
  std::vector<double> x(50, 0.0);
  for (int k = 0; k <= 50; ++k) x.push_back(k / 50.0);
  const std::vector<int> picks = strip_frames({x}, 5, 0.1);
  REQUIRE(picks.size() == 5);
  check_spread(picks, {x}, 0.1);
  for (size_t i = 0; i < picks.size(); ++i) {
    CHECK(x[picks[i]] == Approx(0.25 * static_cast<double>(i)).margin(0.021));
  }
  // Two points: even in their mean, each one spaced.
  std::vector<double> lead;
  for (double v : x) lead.push_back(std::min(1.0, 1.5 * v));  // ahead, then waiting
  const Tracks both{x, lead};
  const std::vector<int> two = strip_frames(both, 5, 0.1);
  check_spread(two, both, 0.1);
}

TEST_CASE("a strip pose on a standing plateau is its middle frame, not its first") {
  // 1 m in 10 frames, standing 11 frames (the leg lifting), 1 m more in 10 frames.
  std::vector<double> x;
  for (int k = 0; k < 10; ++k) x.push_back(k / 10.0);
  for (int k = 0; k < 11; ++k) x.push_back(1.0);
  for (int k = 1; k <= 10; ++k) x.push_back(1.0 + k / 10.0);
  const std::vector<int> picks = strip_frames({x}, 3, 0.5);
  REQUIRE(picks.size() == 3);
  check_spread(picks, {x}, 0.5);
  CHECK(picks[1] == 15);  // frames 10…20 stand at 1 m
  // On the stick walk with one pose a step, the inner poses are mid-lift, not standing:
  // the swing foot is off the ground there (its height is not tracked, so look at the
  // frame: it lies strictly inside a plateau of the hip track, not at its first frame).
  const StickWalk w = stick_walk(4);
  const std::vector<int> strip = strip_frames(w.tracks, 5, w.width);
  REQUIRE(strip.size() == 5);
  const std::vector<double>& hip = w.tracks[0];
  for (size_t i = 1; i + 1 < strip.size(); ++i) {
    const int k = strip[i];
    INFO("pose " << i << " at frame " << k);
    CHECK(hip[k - 1] == hip[k]);  // inside a plateau …
    CHECK(hip[k + 1] == hip[k]);  // … not at its edge
  }
}

TEST_CASE("strip poses: a walk too short for --poses N gets fewer, one when it does not move") {
  std::vector<double> x;
  for (int k = 0; k <= 100; ++k) x.push_back(k / 100.0);
  const std::vector<int> four = strip_frames({x}, 7, 0.3);  // room for 0, 1/3, 2/3, 1
  CHECK(four.size() == 4);
  check_spread(four, {x}, 0.3);
  CHECK(strip_frames({x}, 7, 0.0).size() == 7);  // no spacing asked: as many as wanted
  CHECK(strip_frames({std::vector<double>(20, 0.5)}, 7, 0.2) == std::vector<int>{19});
  CHECK(strip_frames({{0.0, 1.0}}, 7, 0.2) == std::vector<int>{0, 1});
  CHECK(strip_frames({}, 7, 0.2).empty());
}
