// The handout's pictures: the labelled figure's labels agree with the geometry drawn (each
// angle measured in the SVG's own coordinates, each link as long as the ruler that says
// "L = 0.5 m"), the plate has one panel per state of the walk (4K + 1 for K steps), and
// the comparison plots appear where the lesson texts promise them, with the numbers the
// lessons derive by hand.
#include "solver/course/handout_figures.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "solver/course/handout.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "solver/model/conventions.h"
#include "solver/model/state_machine.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using walk::testing::read_text;

walk::Lesson lesson_named(const std::string& name) {
  return walk::load_lesson((fs::path(WALK_SOURCE_DIR) / "lessons" / name).string());
}

struct Segment {
  double x1, y1, x2, y2;
  double dx() const { return x2 - x1; }
  double dy() const { return y2 - y1; }
  double length() const { return std::hypot(dx(), dy()); }
};

// The <line class="NAME" …> of the SVG.
Segment line_of(const std::string& svg, const std::string& name) {
  const std::regex pattern("<line class=\"" + name +
                           "\" x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" "
                           "y2=\"([-0-9.]+)\"");
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, pattern));
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4])};
}

// The number in the label "SYMBOL = 41.6°".
double label_degrees(const std::string& svg, const std::string& symbol) {
  const std::regex pattern(">" + symbol + " = ([-0-9.]+)°</text>");
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, pattern));
  return std::stod(m[1]);
}

// The angle between two page directions, in degrees.
double angle_between(double ax, double ay, double bx, double by) {
  const double dot = ax * bx + ay * by, cross = ax * by - ay * bx;
  return walk::degrees(std::atan2(std::abs(cross), dot));
}

int count_of(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("the labelled figure's θ, ζ, α and L are those of the pose it draws", "[handout]") {
  for (const std::string name : {"03-step.toml", "07-phase2.toml", "09-natural.toml"}) {
    INFO(name);
    const walk::Lesson lesson = lesson_named(name);
    const walk::Timeline timeline = walk::solve_walk(lesson.walk);
    const std::string svg = walk::figure_diagram_svg(timeline, walk::diagram_frame(timeline));
    const Segment thigh = line_of(svg, "thigh"), shin = line_of(svg, "shin");
    const Segment axis = line_of(svg, "body-axis"), ruler = line_of(svg, "ruler");
    // The ruler is L long and says so in metres: the lesson's own L.
    const double L = lesson.walk.params.L;
    std::smatch m;
    REQUIRE(std::regex_search(svg, m, std::regex(">L = ([0-9.]+) m</text>")));
    CHECK(std::stod(m[1]) == Approx(L).epsilon(1e-3));
    // Thigh and shin both L: as long as the ruler (coordinates are written to 0.01 px).
    CHECK(thigh.length() == Approx(ruler.length()).margin(0.05));
    CHECK(shin.length() == Approx(ruler.length()).margin(0.05));
    // θ: the thigh from the body's down axis; ζ: the shin from the thigh's line.
    CHECK(angle_between(axis.dx(), axis.dy(), thigh.dx(), thigh.dy()) ==
          Approx(label_degrees(svg, "θ")).margin(0.06));
    CHECK(angle_between(thigh.dx(), thigh.dy(), shin.dx(), shin.dy()) ==
          Approx(label_degrees(svg, "ζ")).margin(0.06));
    // α: the stance leg (hip to foot, a straight leg mid-stride) with the ground ahead.
    REQUIRE(std::regex_search(
        svg, m,
        std::regex(
            "<polyline points=\"([-0-9.]+),([-0-9.]+) [-0-9.]+,[-0-9.]+ ([-0-9.]+),([-0-9.]+) "
            "\"[^>]*class=\"stance\"")));
    const double hip_x = std::stod(m[1]), hip_y = std::stod(m[2]);
    const double foot_x = std::stod(m[3]), foot_y = std::stod(m[4]);
    CHECK(angle_between(1.0, 0.0, hip_x - foot_x, hip_y - foot_y) ==
          Approx(label_degrees(svg, "α")).margin(0.06));
    // Mid-stride every angle is away from rest: the picture has something to show.
    CHECK(label_degrees(svg, "θ") > 5.0);
    CHECK(label_degrees(svg, "ζ") > 5.0);
    CHECK(label_degrees(svg, "α") < 89.0);
  }
}

TEST_CASE("the plate has one numbered panel per state the walk goes through", "[handout]") {
  for (const std::string name : {"03-step.toml", "07-phase2.toml", "08-phase3.toml"}) {
    INFO(name);
    const walk::Lesson lesson = lesson_named(name);
    const walk::Timeline timeline = walk::solve_walk(lesson.walk);
    const std::string svg = walk::key_frame_plate_svg(timeline);
    // K steps of rest, lift, step, pull-up, and the closing rest.
    const int steps = lesson.walk.steps;
    CHECK(count_of(svg, "<g class=\"panel\"") == 4 * steps + 1);
    std::vector<std::string> states;
    const std::regex state_pattern("<g class=\"panel\" data-state=\"([a-z]+)\"");
    for (std::sregex_iterator it(svg.begin(), svg.end(), state_pattern), end; it != end; ++it) {
      states.push_back((*it)[1]);
    }
    std::vector<std::string> expected;
    for (int k = 0; k < steps; ++k)
      expected.insert(expected.end(), {"rest", "lift", "step", "pullup"});
    expected.push_back("rest");
    CHECK(states == expected);
    // Numbered 1 … 4K + 1, each with its state's name and a time.
    for (int k = 1; k <= 4 * steps + 1; ++k) {
      CHECK(svg.find("class=\"number\">" + std::to_string(k) + "</text>") != std::string::npos);
    }
    CHECK(count_of(svg, "(State 3)</text>") == steps);
    CHECK(count_of(svg, "class=\"time\">t = ") == 4 * steps + 1);
  }
}

TEST_CASE("the falls are compared where a lesson promises it, with eq. (8)'s α₁", "[handout]") {
  const walk::Lesson step = lesson_named("03-step.toml");
  CHECK(walk::promises_fall_comparison(step));
  CHECK_FALSE(walk::promises_fall_comparison(lesson_named("02-lift.toml")));
  CHECK_FALSE(walk::promises_fall_comparison(lesson_named("09-natural.toml")));  // no eq. (8)
  const std::string svg = walk::fall_comparison_svg(step.walk);
  // α₁ = c0 + c1·t + c2·t² = 90 − 30·0.5 − 12·0.25 = 72° at t = N·dt = 0.5 s.
  CHECK(svg.find("α₁ = 72.0°") != std::string::npos);
  CHECK(svg.find("N·dt = 0.50 s") != std::string::npos);
  CHECK(svg.find("t in the step (s)") != std::string::npos);
  CHECK(svg.find("ground (°)") != std::string::npos);
  CHECK(svg.find("pendulum") != std::string::npos);
  CHECK(count_of(svg, "class=\"series\"") == 2);
}

TEST_CASE("seed mode's drift is plotted against N for the lesson about it", "[handout]") {
  const walk::Lesson drift = lesson_named("06-seed-vs-exact.toml");
  CHECK(walk::promises_drift_plot(drift));
  CHECK_FALSE(walk::promises_drift_plot(lesson_named("03-step.toml")));
  const std::vector<walk::DriftAtN> points = walk::drift_against_n(drift.walk, {25, 100});
  REQUIRE(points.size() == 2);
  // Lesson 6's hand computation (plain Python, lift-drift-largest-miss): 0.0138743 L at
  // N = 25, and 0.0138743/0.0034292 = 4.046 times that of N = 100 (dt = 0.005).
  CHECK(points[0].lift == Approx(0.0138743409111).margin(1e-9));
  CHECK(points[0].lift / points[1].lift == Approx(4.046).margin(0.01));
  const std::string svg =
      walk::drift_plot_svg(walk::drift_against_n(drift.walk, {5, 10, 25, 50, 100, 200, 400}));
  CHECK(svg.find("∝ 1/N") != std::string::npos);
  CHECK(svg.find("N, frames per state") != std::string::npos);
  CHECK(svg.find("(in L)") != std::string::npos);
  CHECK(count_of(svg, "class=\"series\"") == 4);  // three states and the 1/N law
}

TEST_CASE("the handout page shows the pictures it wrote, and only those", "[handout]") {
  const fs::path tmp =
      fs::temp_directory_path() / ("walk-handout-figures-test-" + std::to_string(getpid()));
  fs::remove_all(tmp);
  for (const auto& [name, fall, drift] :
       {std::tuple{"03-step.toml", true, false}, std::tuple{"06-seed-vs-exact.toml", false, true},
        std::tuple{"02-lift.toml", false, false}}) {
    INFO(name);
    const walk::Lesson lesson = lesson_named(name);
    const walk::Timeline timeline = walk::solve_walk(lesson.walk);
    const fs::path dir = tmp / fs::path(name).stem();
    const std::string html = read_text(
        walk::write_handout(lesson, walk::check_lesson(lesson), timeline, dir.string(), ""));
    for (const std::string file : {"figure.svg", "plate.svg"}) {
      CHECK(fs::exists(dir / file));
      CHECK(html.find("src=\"" + file + "\"") != std::string::npos);
    }
    CHECK(fs::exists(dir / "fall.svg") == fall);
    CHECK((html.find("src=\"fall.svg\"") != std::string::npos) == fall);
    CHECK(fs::exists(dir / "drift.svg") == drift);
    CHECK((html.find("src=\"drift.svg\"") != std::string::npos) == drift);
  }
  fs::remove_all(tmp);
}
