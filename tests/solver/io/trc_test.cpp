// The TRC writer (trc.h) read back by a reader of its own, as OpenSim reads the format:
// its head, its names, and every marker of every frame where place_markers put it.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "solver/base/input_error.h"
#include "solver/io/gait_lab_markers.h"
#include "solver/io/trc.h"
#include "solver/model/state_machine.h"

namespace walk {

namespace {

std::vector<std::string> tab_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, '\t')) fields.push_back(field);
  if (!line.empty() && line.back() == '\t') fields.emplace_back();
  return fields;
}

}  // namespace

TEST_CASE("a natural walk's TRC reads back: rate 1/dt, every frame, 12 markers in mm") {
  const Params p = default_params(FigureKind::Snowman);
  const Timeline tl =
      solve_walk({.figure = FigureKind::Snowman, .params = p, .steps = 3, .gait = Gait::Natural});
  std::stringstream trc(to_trc(tl));
  std::vector<std::string> lines;
  for (std::string line; std::getline(trc, line);) lines.push_back(line);
  REQUIRE(lines.size() == 6 + tl.frames.size());
  CHECK(tab_fields(lines[0])[0] == "PathFileType");
  CHECK(tab_fields(lines[0])[1] == "4");
  const auto keys = tab_fields(lines[1]);
  const auto values = tab_fields(lines[2]);
  REQUIRE(keys.size() == values.size());
  auto value = [&](const std::string& key) {
    return values.at(static_cast<size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin()));
  };
  CHECK(std::stod(value("DataRate")) == Approx(1 / p.dt));
  CHECK(std::stoul(value("NumFrames")) == tl.frames.size());
  CHECK(value("NumMarkers") == "12");
  CHECK(value("Units") == "mm");
  // Names: Frame#, Time, then each marker over its three columns; then X1 Y1 Z1 …
  const auto names = tab_fields(lines[3]);
  REQUIRE(names.size() == 2 + 3 * kMarkerCount);
  CHECK(names[2] == "RASI");
  CHECK(names[2 + 3 * 11] == "LTOE");
  const auto axes = tab_fields(lines[4]);
  CHECK(axes[2] == "X1");
  CHECK(axes.back() == "Z12");
  CHECK(lines[5].empty());
  const MarkerPlacement placement{p.a, p.L};
  for (size_t i = 0; i < tl.frames.size(); ++i) {
    const auto row = tab_fields(lines[6 + i]);
    REQUIRE(row.size() == 2 + 3 * kMarkerCount);
    CHECK(std::stoul(row[0]) == i + 1);
    CHECK(std::stod(row[1]) == Approx(tl.frames[i].time).margin(1e-9));
    const Markers m = place_markers(tl.frames[i].joints, true, placement);
    for (size_t k = 0; k < kMarkerCount; ++k) {
      for (int c = 0; c < 3; ++c) {
        CHECK(std::stod(row[2 + 3 * k + static_cast<size_t>(c)]) / 1000 ==
              Approx(m[k][c]).margin(1e-9));
      }
    }
  }
}

TEST_CASE("a seed walk's TRC is refused: its point feet have no heel and toe to mark") {
  const Timeline tl = solve_walk({});
  CHECK_THROWS_WITH(to_trc(tl), Catch::Contains("--gait natural"));
}

}  // namespace walk
