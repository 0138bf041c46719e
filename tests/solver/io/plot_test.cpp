// The joint-angle plot: its helpers against hand-worked cases, the SVG parsed as XML by
// python3's parser and not blank, and the PNG written by walk-solve not blank and drawing
// the curves where the scene says (read back with oiiotool, so this binary links no OIIO).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include "solver/io/plot.h"
#include "solver/model/state_machine.h"

namespace walk {
namespace {

std::string run_output(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Timeline walk_of(FigureKind figure, int steps) {
  WalkSpec spec;
  spec.figure = figure;
  spec.params = default_params(figure);
  spec.steps = steps;
  return solve_walk(spec);
}

const PlotLine* curve_through(const PlotScene& scene, size_t points) {
  // The first polyline with one point a frame is the θ-right curve (drawn first).
  for (const PlotLine& l : scene.lines) {
    if (l.points.size() == points) return &l;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("nice_ticks picks 1, 2 or 5 times a power of ten", "[plot]") {
  // [−40, 100] in about 8: (100 − (−40))/8 = 17.5, the next nice step is 20 → −40 … 100.
  const auto a = nice_ticks(-40, 100, 8);
  REQUIRE(a.size() == 8);
  REQUIRE(a.front() == Approx(-40));
  REQUIRE(a.back() == Approx(100));
  REQUIRE(a[1] - a[0] == Approx(20));
  // [0, 4.74] in about 12: 0.395 → 0.5, ticks 0, 0.5, …, 4.5 (ten of them).
  const auto b = nice_ticks(0, 4.74, 12);
  REQUIRE(b.size() == 10);
  REQUIRE(b.back() == Approx(4.5));
}

TEST_CASE("dash_pieces cuts a line by the pattern's arc length", "[plot]") {
  // A 30 px line with dash {5, 5}: dashes over [0, 5], [10, 15], [20, 25].
  const std::vector<Vec2> line = {{0, 0}, {12, 0}, {30, 0}};
  const auto pieces = dash_pieces(line, {5, 5});
  REQUIRE(pieces.size() == 3);
  for (size_t k = 0; k < 3; ++k) {
    REQUIRE(pieces[k].front().x() == Approx(10.0 * static_cast<double>(k)));
    REQUIRE(pieces[k].back().x() == Approx(10.0 * static_cast<double>(k) + 5));
  }
  // The middle dash crosses the vertex at x = 12 and keeps it.
  REQUIRE(pieces[1].size() == 3);
  REQUIRE(dash_pieces(line, {}).size() == 1);
}

TEST_CASE("the plot scene has every curve, each state's band and label, a legend", "[plot]") {
  const Timeline tl = walk_of(FigureKind::Snowman, 2);
  const PlotScene scene = plot_scene(tl);
  // Curves with one point a frame: θ, ζ of both legs, two arms and α = 7.
  int curves = 0;
  for (const PlotLine& l : scene.lines) curves += l.points.size() == tl.frames.size();
  REQUIRE(curves == 7);
  // A band for each lift, step and pull-up: 3 a step, plus the legend's box and 3 swatches.
  REQUIRE(scene.rects.size() == 3 * 2 + 1 + 3);
  int lift_labels = 0;
  bool title = false;
  for (const PlotText& t : scene.texts) {
    lift_labels += t.text == "lift";
    title = title || t.text.find("snowman") != std::string::npos;
  }
  REQUIRE(lift_labels == 2);
  REQUIRE(title);
  // The θ-right curve spans the plot: its first point is left of its last, and it moves
  // vertically by θ₁ = 40° between the rest frame and the end of the lift (frame N + 1).
  const PlotLine* theta = curve_through(scene, tl.frames.size());
  REQUIRE(theta);
  REQUIRE(theta->points.front().x() < theta->points.back().x());
  const double rise = theta->points.front().y() - theta->points[26].y();
  REQUIRE(rise > 0.0);
  // The grid (and zero) lines are 20° apart for this range (−40 … 100 in about 8 ticks):
  // θ₁ = 40° is two grid spacings.
  std::vector<double> grid;
  for (const PlotLine& l : scene.lines) {
    const bool horizontal = l.points.size() == 2 && l.points[0].y() == l.points[1].y();
    if (horizontal && l.points[1].x() - l.points[0].x() > 500) grid.push_back(l.points[0].y());
  }
  std::sort(grid.begin(), grid.end());
  REQUIRE(grid.size() >= 3);
  REQUIRE(rise == Approx(2 * (grid[1] - grid[0])).epsilon(1e-9));
}

TEST_CASE("walk-solve --plot writes SVG that parses as XML and is not blank", "[plot][cli]") {
  const std::string path = std::string(WALK_BINARY_DIR) + "/plot_test_stick.svg";
  std::remove(path.c_str());
  REQUIRE(std::system(
              (std::string(WALK_SOLVE) + " --figure stick --steps 3 --plot " + path).c_str()) == 0);
  // python3's expat parser: exit 0 only for well-formed XML with an <svg> root.
  const std::string check =
      "python3 -c \"import sys, xml.dom.minidom as m; d = m.parse(sys.argv[1]); "
      "r = d.documentElement; sys.exit(0 if r.tagName == 'svg' else 1); \" " +
      path;
  REQUIRE(std::system(check.c_str()) == 0);
  const std::string svg = slurp(path);
  // Not blank: many polylines with many points, and the labels a reader needs.
  int polylines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1)) {
    ++polylines;
  }
  REQUIRE(polylines > 20);
  for (const char* label : {"θ right hip", "ζ left knee", "arm swing right", "α stance leg",
                            "pull-up", "time (s)", "step 2 · left leg"}) {
    INFO(label);
    REQUIRE(svg.find(label) != std::string::npos);
  }
  // A malformed file is caught by the same check (the checker can fail).
  const std::string broken = std::string(WALK_BINARY_DIR) + "/plot_test_broken.svg";
  std::ofstream(broken) << svg.substr(0, svg.size() / 2);
  REQUIRE(std::system(
              (check.substr(0, check.size() - path.size()) + broken + " 2>/dev/null").c_str()) !=
          0);
  std::remove(broken.c_str());
  std::remove(path.c_str());
}

TEST_CASE("walk-solve --plot writes a PNG that is not blank and draws the curves", "[plot][cli]") {
  if (std::system("oiiotool --help > /dev/null 2>&1") != 0) {
    WARN("oiiotool is not installed; skipping the PNG read-back");
    return;
  }
  const std::string path = std::string(WALK_BINARY_DIR) + "/plot_test_monster2.png";
  std::remove(path.c_str());
  const int rc = std::system(
      (std::string(WALK_SOLVE) + " --figure monster2 --steps 2 --plot " + path).c_str());
  if (rc != 0) {
    // A build without OpenImageIO refuses .png up front (exit 2) and writes nothing.
    REQUIRE(std::ifstream(path).good() == false);
    WARN("walk-solve was built without PNG plots");
    return;
  }
  const std::string stats = run_output("oiiotool --stats " + path + " 2>&1");
  INFO(stats);
  REQUIRE(stats.find("1400 x  660") != std::string::npos);
  REQUIRE(stats.find("Constant: No") != std::string::npos);
  REQUIRE(stats.find("Monochrome: No") != std::string::npos);

  // The θ-right curve's pixel halfway through the first lift is the right leg's red
  // (#d62728): the PNG draws what the scene says, where it says.
  const Timeline tl = walk_of(FigureKind::Monster2, 2);
  const PlotScene scene = plot_scene(tl);
  const PlotLine* theta = curve_through(scene, tl.frames.size());
  REQUIRE(theta);
  const Vec2 p = theta->points[13];
  const std::string cut =
      run_output("oiiotool " + path + " --cut 1x1+" + std::to_string(static_cast<int>(p.x())) +
                 "+" + std::to_string(static_cast<int>(p.y())) + " --printstats 2>&1");
  std::smatch avg;
  REQUIRE(std::regex_search(cut, avg, std::regex("Avg: ([0-9.]+) ([0-9.]+) ([0-9.]+)")));
  const double r = std::stod(avg[1]), g = std::stod(avg[2]), b = std::stod(avg[3]);
  INFO("pixel " << r << " " << g << " " << b);
  // #d62728 is (0.84, 0.15, 0.16); the curve is 2.4 px wide, so its centre pixel is solid.
  REQUIRE(r > g + 0.4);
  REQUIRE(r > b + 0.4);
  std::remove(path.c_str());
}

}  // namespace walk
