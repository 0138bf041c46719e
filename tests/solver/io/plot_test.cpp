// The joint-angle plot: its helpers against hand-worked cases, the SVG parsed as XML by
// python3's parser and not blank, and the PNG written by walk-solve read back by oiiotool
// (an independent decoder, so this binary links no image library): the SVG's size, and
// each curve's colour where the scene puts the curve.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "solver/io/plot.h"
#include "solver/model/palette.h"
#include "solver/model/state_machine.h"

namespace walk {
namespace {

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

const Polyline* curve_through(const Drawing& scene, size_t points) {
  // The first polyline with one point a frame is the θ-right curve (drawn first).
  for (const Polyline* l : marks_of<Polyline>(scene)) {
    if (l->points.size() == points) return l;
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

TEST_CASE("the plots' shared layout: the degrees axis and the states' bands", "[plot]") {
  const Timeline tl = walk_of(FigureKind::Snowman, 2);
  const std::vector<AngleCurve> curves = angle_curves(tl.spec.figure, tl.spec.gait);
  const AngleAxis axis = angle_axis(tl, curves, 8);
  // Whole ticks at both ends, holding 0 and every curve's every value.
  REQUIRE(axis.ticks.size() >= 2);
  CHECK(axis.ticks.front() == Approx(axis.lo));
  CHECK(axis.ticks.back() == Approx(axis.hi));
  CHECK(axis.lo <= 0.0);
  CHECK(axis.hi >= 0.0);
  for (const Frame& f : tl.frames) {
    for (const AngleCurve& c : curves) {
      CHECK(c.degrees_at(f) >= axis.lo);
      CHECK(c.degrees_at(f) <= axis.hi);
    }
  }
  // One band a span: a rest at its frame, the others meeting their neighbours.
  const std::vector<StateBand> bands = state_bands(tl);
  REQUIRE(bands.size() == tl.spans.size());
  for (size_t i = 0; i < bands.size(); ++i) {
    CHECK(bands[i].state == tl.spans[i].state);
    if (bands[i].state == StateKind::Rest) {
      CHECK(bands[i].from == tl.frames[static_cast<size_t>(tl.spans[i].first)].time);
      CHECK(bands[i].to == bands[i].from);
    } else if (i + 1 < bands.size() && bands[i + 1].state != StateKind::Rest) {
      CHECK(bands[i].to == Approx(bands[i + 1].from));
    }
  }
  // The axes map the corners.
  const PlotAxes axes{10, 110, 20, 220, 0.0, 2.0, axis.lo, axis.hi};
  CHECK(axes.x(0.0) == 10);
  CHECK(axes.x(2.0) == 110);
  CHECK(axes.y(axis.lo) == 220);
  CHECK(axes.y(axis.hi) == Approx(20));
}

TEST_CASE("the plot scene has every curve, each state's band and label, a legend", "[plot]") {
  const Timeline tl = walk_of(FigureKind::Snowman, 2);
  const Drawing scene = plot_scene(tl);
  // Curves with one point a frame: θ, ζ of both legs, two arms and α = 7.
  int curves = 0;
  for (const Polyline* l : marks_of<Polyline>(scene))
    curves += l->points.size() == tl.frames.size();
  REQUIRE(curves == 7);
  // A band for each lift, step and pull-up: 3 a step, plus the legend's box and 3 swatches.
  REQUIRE(marks_of<Rect>(scene).size() == 3 * 2 + 1 + 3);
  int lift_labels = 0;
  bool title = false;
  for (const Text* t : marks_of<Text>(scene)) {
    lift_labels += t->text == "lift";
    title = title || t->text.find("snowman") != std::string::npos;
  }
  REQUIRE(lift_labels == 2);
  REQUIRE(title);
  // The θ-right curve spans the plot: its first point is left of its last, and it moves
  // vertically by θ₁ = 40° between the rest frame and the end of the lift (frame N: the
  // lift's frames are 1 … N after the rest's 0).
  const Polyline* theta = curve_through(scene, tl.frames.size());
  REQUIRE(theta);
  REQUIRE(theta->points.front().x() < theta->points.back().x());
  const double rise = theta->points.front().y() - theta->points[25].y();
  REQUIRE(rise > 0.0);
  // The grid (and zero) lines are 20° apart for this range (−40 … 100 in about 8 ticks):
  // θ₁ = 40° is two grid spacings.
  std::vector<double> grid;
  for (const Polyline* l : marks_of<Polyline>(scene)) {
    const bool horizontal = l->points.size() == 2 && l->points[0].y() == l->points[1].y();
    if (horizontal && l->points[1].x() - l->points[0].x() > 500) grid.push_back(l->points[0].y());
  }
  std::sort(grid.begin(), grid.end());
  REQUIRE(grid.size() >= 3);
  REQUIRE(rise == Approx(2 * (grid[1] - grid[0])).epsilon(1e-9));
}

TEST_CASE("the plot draws each limb in the one palette's colour", "[plot][palette]") {
  const Timeline tl = walk_of(FigureKind::Stick, 1);
  const Drawing scene = plot_scene(tl);
  // The legend's swatches, by their labels' rows: the swatch line ends 44 px left of the
  // label at the same height.
  auto swatch = [&](const std::string& label) -> Rgb {
    for (const Text* t : marks_of<Text>(scene)) {
      if (t->text != label) continue;
      for (const Polyline* l : marks_of<Polyline>(scene)) {
        if (l->points.size() == 2 && l->points[1].x() + 10 == Approx(t->at.x()) &&
            l->points[0].y() + 4 == Approx(t->at.y())) {
          return l->colour.hex();
        }
      }
    }
    FAIL("no swatch for " << label);
    return 0;
  };
  REQUIRE(swatch("θ right hip") == material_colour(FigureKind::Stick, Material::LegRight).hex());
  REQUIRE(swatch("ζ right knee") == material_colour(FigureKind::Stick, Material::LegRight).hex());
  REQUIRE(swatch("θ left hip") == material_colour(FigureKind::Stick, Material::LegLeft).hex());
  REQUIRE(swatch("arm swing right") ==
          material_colour(FigureKind::Stick, Material::ArmRight).hex());
  REQUIRE(swatch("arm swing left") == material_colour(FigureKind::Stick, Material::ArmLeft).hex());
  // The SVG strokes the first curve (θ right) in the right leg's hex, written out here
  // from the palette's bytes.
  const SrgbColour right = material_colour(FigureKind::Stick, Material::LegRight);
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", right.r, right.g, right.b);
  const std::string svg = to_svg(scene);
  const std::string needle = "<polyline fill=\"none\" stroke=\"" + std::string(hex) + "\"";
  REQUIRE(svg.find(needle) != std::string::npos);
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

namespace {

// A binary PPM (P6, 8-bit) as oiiotool writes it.
struct Pixels {
  int width = 0, height = 0;
  std::string rgb;
  std::array<int, 3> at(int x, int y) const {
    const size_t i = 3 * (static_cast<size_t>(y) * width + x);
    return {static_cast<unsigned char>(rgb[i]), static_cast<unsigned char>(rgb[i + 1]),
            static_cast<unsigned char>(rgb[i + 2])};
  }
};

Pixels read_ppm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int maximum = 0;
  Pixels p;
  in >> magic >> p.width >> p.height >> maximum;
  in.get();  // the one whitespace byte before the pixels
  REQUIRE(magic == "P6");
  REQUIRE(maximum == 255);
  p.rgb.resize(3 * static_cast<size_t>(p.width) * p.height);
  in.read(p.rgb.data(), static_cast<std::streamsize>(p.rgb.size()));
  REQUIRE(in.gcount() == static_cast<std::streamsize>(p.rgb.size()));
  return p;
}

double distance_to(const Polyline& line, const Vec2& q) {
  double best = 1e30;
  for (size_t i = 1; i < line.points.size(); ++i) {
    const Vec2 a = line.points[i - 1], d = line.points[i] - a;
    const double u = std::clamp((q - a).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (q - (a + u * d)).norm());
  }
  return best;
}

int exit_status(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string hex_of(const std::array<int, 3>& c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buffer;
}

}  // namespace

TEST_CASE("walk-solve --plot writes the SVG's drawing as a PNG", "[plot][cli]") {
  if (std::system("oiiotool --help > /dev/null 2>&1") != 0) {
    WARN("oiiotool is not installed; skipping the PNG read-back");
    return;
  }
  const std::string stem = std::string(WALK_BINARY_DIR) + "/plot_test_monster2";
  std::remove((stem + ".png").c_str());
  const std::string solve = std::string(WALK_SOLVE) + " --figure monster2 --steps 2 --plot ";
  if (exit_status(solve + stem + ".png") != 0) {
    // A build without librsvg and cairo refuses .png up front (exit 2) and writes nothing.
    REQUIRE(std::ifstream(stem + ".png").good() == false);
    WARN("walk-solve was built without PNG plots");
    return;
  }
  REQUIRE(exit_status(solve + stem + ".svg") == 0);
  REQUIRE(exit_status("oiiotool " + stem + ".png -o " + stem + ".ppm") == 0);
  const Pixels png = read_ppm(stem + ".ppm");

  // The SVG's own width and height.
  const std::string svg = slurp(stem + ".svg");
  std::smatch size;
  REQUIRE(std::regex_search(svg, size, std::regex("<svg [^>]*width=\"(\\d+)\" height=\"(\\d+)\"")));
  REQUIRE(png.width == std::stoi(size[1]));
  REQUIRE(png.height == std::stoi(size[2]));

  // Each solid curve (the hips' θ), at vertices that no other curve comes within 5 px of,
  // below the states' labels, is the curve's colour: the 2.4 px stroke covers the pixel,
  // so only the antialiased corner of a steep stroke may blend a little background in.
  const Timeline tl = walk_of(FigureKind::Monster2, 2);
  const Drawing scene = plot_scene(tl);
  REQUIRE(png.width == scene.width);
  std::vector<const Polyline*> curves;
  for (const Polyline* l : marks_of<Polyline>(scene)) {
    if (l->points.size() == tl.frames.size()) curves.push_back(l);
  }
  REQUIRE(curves.size() == 5);  // θ, ζ of both legs and α
  int solid = 0;
  for (const Polyline* curve : curves) {
    if (!curve->dash.empty()) continue;
    ++solid;
    int checked = 0;
    for (size_t i = 1; i + 1 < curve->points.size() && checked < 4; i += 5) {
      const Vec2 p = curve->points[i];
      bool clear = p.y() > 130;
      for (const Polyline* other : curves) {
        if (other != curve) clear = clear && distance_to(*other, p) > 5.0;
      }
      if (!clear) continue;
      const auto pixel = png.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
      const Rgb colour = curve->colour.hex();
      const std::array<int, 3> want = {static_cast<int>(colour >> 16) & 0xff,
                                       static_cast<int>(colour >> 8) & 0xff,
                                       static_cast<int>(colour) & 0xff};
      INFO("at (" << p.x() << ", " << p.y() << "): " << hex_of(pixel) << ", the curve is "
                  << hex_of(want));
      for (int k = 0; k < 3; ++k) REQUIRE(std::abs(pixel[k] - want[k]) <= 40);
      ++checked;
    }
    REQUIRE(checked > 0);
  }
  REQUIRE(solid == 2);
  // The page's white below the legend, and the legend's grey box.
  REQUIRE(png.at(static_cast<int>(scene.width) - 4, static_cast<int>(scene.height) - 4) ==
          std::array<int, 3>{255, 255, 255});
  const std::vector<const Rect*> rects = marks_of<Rect>(scene);
  const Rect& legend = **std::find_if(rects.begin(), rects.end(),
                                      [](const Rect* r) { return r->fill == Colour(0xf6f6f6); });
  REQUIRE(png.at(static_cast<int>(legend.x + legend.w) - 3,
                 static_cast<int>(legend.y + legend.h) - 3) == std::array<int, 3>{246, 246, 246});
  for (const char* ext : {".png", ".svg", ".ppm"}) std::remove((stem + ext).c_str());
}

TEST_CASE("walk-solve --plot refuses a PNG it cannot write, and leaves no file", "[plot][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(WALK_BINARY_DIR) / "plot_test_refusals";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string solve = std::string(WALK_SOLVE) + " --figure stick --steps 1 --plot ";
  // A folder that does not exist: exit 2, one line naming the file.
  const std::string missing = (dir / "no-such-folder" / "angles.png").string();
  const std::string err = (dir / "stderr.txt").string();
  REQUIRE(exit_status(solve + missing + " 2>" + err) == 2);
  const std::string message = slurp(err);
  INFO(message);
  REQUIRE(message.find("angles.png") != std::string::npos);
  REQUIRE(std::count(message.begin(), message.end(), '\n') == 1);
  REQUIRE(!fs::exists(missing));

  // A walk-solve without the PNG module beside it: exit 2, one line naming the module, no
  // file; the SVG still works (the module is needed only for a .png).
  const fs::path lone = dir / "walk-solve";
  fs::copy_file(WALK_SOLVE, lone);
  const std::string lone_solve = lone.string() + " --figure stick --steps 1 --plot ";
  REQUIRE(exit_status(lone_solve + (dir / "a.png").string() + " 2>" + err) == 2);
  const std::string why = slurp(err);
  INFO(why);
  // (A build without librsvg refuses every .png up front, naming the types it writes.)
  REQUIRE((why.find("walk_svg_png.so") != std::string::npos ||
           why.find("must end in") != std::string::npos));
  REQUIRE(std::count(why.begin(), why.end(), '\n') == 1);
  REQUIRE(!fs::exists(dir / "a.png"));
  REQUIRE(exit_status(lone_solve + (dir / "a.svg").string()) == 0);
  REQUIRE(fs::file_size(dir / "a.svg") > 1000);
  fs::remove_all(dir);
}

}  // namespace walk
