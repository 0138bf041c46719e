// The strip's pose selection: poses spread along the body's path rather than over frame
// numbers, the hips and the head of each at least the figure's width ahead of the last
// pose's, fewer poses when the walk is too short. The plate they go on: numbered panels on
// a grid read left to right, top to bottom, each captioned; and walk-render's strip and
// contact sheet as such plates.
#include <unistd.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "raytrace/app/drivers.h"
#include "raytrace/app/image_io.h"
#include "raytrace/app/plate.h"
#include "raytrace/app/text_raster.h"
#include "raytrace/app/walk_scene.h"
#include "raytrace/camera.h"
#include "solver/base/input_error.h"
#include "solver/model/state_machine.h"
#include "tests/support/shell_run.h"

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

using walk::rt::plate_layout;
using walk::rt::PlateLayout;

namespace {

// Panel i's box [x0, x1) × [y0, y1), caption included.
struct Box {
  int x0, y0, x1, y1;
};
Box cell(const PlateLayout& p, int i) {
  const auto [x, y] = p.origin(i);
  return {x, y, x + p.panel_width, y + p.panel_height + p.caption_height};
}

}  // namespace

TEST_CASE("plate: rows of at most six, as even as they go") {
  CHECK(walk::rt::plate_columns(1) == 1);
  CHECK(walk::rt::plate_columns(4) == 4);
  CHECK(walk::rt::plate_columns(6) == 6);
  CHECK(walk::rt::plate_columns(7) == 4);   // 4 + 3, not 6 + 1
  CHECK(walk::rt::plate_columns(12) == 6);  // 6 + 6
  CHECK(walk::rt::plate_columns(13) == 5);  // three rows: 5 + 5 + 3
}

TEST_CASE("plate: panels inside the plate, apart, read left to right then top to bottom") {
  for (const auto& [n, width, height] : {std::tuple{7, 1600, 0}, std::tuple{12, 640, 0},
                                         std::tuple{4, 800, 300}, std::tuple{13, 1000, 900}}) {
    INFO(n << " panels, " << width << "x" << height);
    const PlateLayout p = plate_layout(n, width, height);
    CHECK(p.width == width);
    if (height > 0) CHECK(p.height == height);
    CHECK(p.columns * p.rows >= n);
    CHECK((p.rows - 1) * p.columns < n);  // no empty row
    if (height == 0) CHECK(p.panel_height * 4 == Approx(p.panel_width * 5).margin(4));
    for (int i = 0; i < n; ++i) {
      const Box a = cell(p, i);
      CHECK(a.x0 >= p.gutter);
      CHECK(a.y0 >= p.gutter);
      CHECK(a.x1 <= p.width - p.gutter);
      CHECK(a.y1 <= p.height - p.gutter);
      for (int j = i + 1; j < n; ++j) {
        const Box b = cell(p, j);
        // Later panels are to the right on the same row, or on a row below.
        const bool right = b.y0 == a.y0 && b.x0 >= a.x1 + p.gutter;
        const bool below = b.y0 >= a.y1 + p.gutter;
        CHECK((right || below));
        if (j == i + 1 && j % p.columns == 0) CHECK(b.x0 == p.gutter);  // a new row starts left
      }
    }
  }
  CHECK_THROWS_AS(plate_layout(7, 40, 30), walk::InputError);  // panels under 8 x 8 pixels
}

TEST_CASE("plate: a panel's pixels land at its place, the paper around it stays") {
  const PlateLayout p = plate_layout(3, 200, 120);
  walk::rt::Srgb8Image plate{p.width, p.height,
                             std::vector<uint8_t>(size_t(p.width) * p.height * 3, 7)};
  const std::vector<uint8_t> panel(size_t(p.panel_width) * p.panel_height * 3, 200);
  walk::rt::place_panel(plate, panel, p, 2);
  auto at = [&](int x, int y) { return plate.rgb[(size_t(y) * p.width + x) * 3]; };
  const auto [x0, y0] = p.origin(2);
  CHECK(at(x0, y0) == 200);
  CHECK(at(x0 + p.panel_width - 1, y0 + p.panel_height - 1) == 200);
  CHECK(at(x0 - 1, y0) == 7);
  CHECK(at(x0, y0 + p.panel_height) == 7);  // the caption's band
  CHECK(at(p.origin(0)[0], p.origin(0)[1]) == 7);
  walk::rt::Image linear(p.width, p.height);
  walk::rt::Image one(p.panel_width, p.panel_height);
  one.color.assign(one.color.size(), walk::rt::Color(0.5f));
  walk::rt::place_panel(linear, one, p, 1);
  CHECK(linear.color[linear.index(p.origin(1)[0], p.origin(1)[1])].x == 0.5f);
  CHECK(linear.color[linear.index(p.origin(0)[0], p.origin(0)[1])].x == 0.0f);
}

TEST_CASE("plate: captions are drawn in their band, and narrow ones shrink to fit") {
  const std::unique_ptr<walk::rt::TextRaster> text = walk::rt::TextRaster::load();
  if (!text) {
    WARN("skipped: no font at " << walk::rt::kCaptionFont);
    return;
  }
  CHECK(text->width("WWW", 20) > text->width("iii", 20));
  CHECK(text->width("12", 40) > text->width("12", 20));
  const PlateLayout p = plate_layout(2, 300, 0);
  walk::rt::Srgb8Image plate{p.width, p.height,
                             std::vector<uint8_t>(size_t(p.width) * p.height * 3, 255)};
  const std::string long_detail(60, 'W');  // far wider than a panel at any legible size
  walk::rt::draw_caption(plate, *text, p, 1, {"2   lift (State 2)", long_detail});
  int inked = 0, outside = 0;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const bool dark = plate.rgb[(size_t(y) * p.width + x) * 3] < 128;
      const auto [x0, y0] = p.origin(1);
      const bool band = x >= x0 && x < x0 + p.panel_width && y >= y0 + p.panel_height &&
                        y < y0 + p.panel_height + p.caption_height;
      inked += dark && band;
      outside += dark && !band;
    }
  }
  CHECK(inked > 50);
  CHECK(outside == 0);
}

TEST_CASE("plate ruler: an orthographic side view's scale, against the camera's own rays") {
  // Film 2 m tall on 100 pixels: 50 pixels a metre; the film's centre on the eye, x = 1.
  walk::rt::CameraDesc camera;
  camera.eye = {1.0f, 1.0f, 5.0f};
  camera.target = {1.0f, 1.0f, 0.0f};
  camera.ortho_height = 2.0f;
  const auto scale = walk::rt::side_scale(camera, 100);
  REQUIRE(scale.has_value());
  CHECK(scale->x_at_centre == Approx(1.0));
  CHECK(scale->pixels_per_metre == Approx(50.0));
  // Looking along -z, forward x up = +x: x = 1.6 m is 0.6 m right of the centre, column 80.
  CHECK(scale->column(1.6, 100) == Approx(80.0));
  const walk::rt::Camera rays(camera, 100, 100);
  CHECK(rays.generate({80.0f, 50.0f}, {0.5f, 0.5f}, 0.5f).origin.x == Approx(1.6f));
  // From the other side x grows to the left: the same column shows x = 0.4 m.
  camera.eye.z = -5.0f;
  const auto mirrored = walk::rt::side_scale(camera, 100);
  REQUIRE(mirrored.has_value());
  CHECK(mirrored->pixels_per_metre == Approx(-50.0));
  CHECK(walk::rt::Camera(camera, 100, 100).generate({80.0f, 50.0f}, {0.5f, 0.5f}, 0.5f).origin.x ==
        Approx(0.4f));
  // No one scale: an oblique view (30 degrees round), or a perspective camera.
  camera.eye = {1.0f + 5.0f * std::sin(0.5236f), 1.0f, 5.0f * std::cos(0.5236f)};
  CHECK_FALSE(walk::rt::side_scale(camera, 100).has_value());
  camera.eye = {1.0f, 1.0f, 5.0f};
  camera.ortho_height = 0.0f;
  CHECK_FALSE(walk::rt::side_scale(camera, 100).has_value());
}

TEST_CASE("plate ruler: tenths, majors every 0.5 m, numbers where they have room") {
  // x from 0 to 2 m across 100 pixels: tenths 5 pixels apart.
  const walk::rt::PanelScale scale{1.0, 50.0};
  auto labels = [](const std::vector<walk::rt::RulerTick>& ticks) {
    std::vector<std::string> out;
    for (const auto& t : ticks)
      if (!t.label.empty()) out.push_back(t.label);
    return out;
  };
  const auto ticks = walk::rt::ruler_ticks(
      scale, 100, [](const std::string&) { return 20; }, 4);
  CHECK(ticks.size() == 21);  // 0.0, 0.1, … 2.0
  CHECK(std::count_if(ticks.begin(), ticks.end(), [](const auto& t) { return t.major; }) == 5);
  CHECK(ticks[7].column == Approx(35.0));  // 0.7 m
  // 20 + 4 pixels fit in 0.5 m = 25: numbered every 0.5 m, but not at 0 and 2 m, whose
  // numbers would cross the panel's sides.
  CHECK(labels(ticks) == std::vector<std::string>{"0.5 m", "1 m", "1.5 m"});
  // 30 + 4 do not: every metre.
  CHECK(labels(walk::rt::ruler_ticks(
            scale, 100, [](const std::string&) { return 30; }, 4)) ==
        std::vector<std::string>{"1 m"});
  // Tenths 3 pixels apart are too close: only the majors are left.
  const auto coarse = walk::rt::ruler_ticks(
      {1.0, 30.0}, 100, [](const std::string&) { return 10; }, 2);
  CHECK(std::all_of(coarse.begin(), coarse.end(), [](const auto& t) { return t.major; }));
  // At any scale, with the real font: the numbers stay inside and never touch, and a panel
  // far from the walk's start (no minus signs) is numbered at the step of one showing it.
  const std::unique_ptr<walk::rt::TextRaster> font = walk::rt::TextRaster::load();
  if (font) {
    auto step = [&](double centre) {
      std::vector<double> numbered;
      for (const auto& t : walk::rt::ruler_ticks(
               {centre, 100.0}, 310, [&](const std::string& s) { return font->width(s, 14); }, 7))
        if (!t.label.empty()) numbered.push_back(t.column);
      REQUIRE(numbered.size() >= 2);
      return (numbered[1] - numbered[0]) / 100.0;
    };
    CHECK(step(0.0) == Approx(step(2.4)));
  }

  const std::unique_ptr<walk::rt::TextRaster> text = walk::rt::TextRaster::load();
  if (!text) return;
  for (const double per_metre : {-400.0, 3.0, 8.0, 21.0, 57.0, 140.0, 900.0}) {
    INFO(per_metre << " pixels a metre");
    auto width = [&](const std::string& s) { return text->width(s, 12); };
    double previous_right = -1e9;
    for (const auto& t : walk::rt::ruler_ticks({-3.3, per_metre}, 260, width, 6)) {
      if (t.label.empty()) continue;
      const double left = t.column - 0.5 * width(t.label), right = t.column + 0.5 * width(t.label);
      CHECK(left >= 0.0);
      CHECK(right <= 260.0);
      if (per_metre > 0.0) CHECK(left >= previous_right + 6.0);
      previous_right = right;
    }
  }
}

TEST_CASE("plate ruler: drawn in the band under its panel, a tick at each metre's column") {
  const std::unique_ptr<walk::rt::TextRaster> text = walk::rt::TextRaster::load();
  if (!text) {
    WARN("skipped: no font at " << walk::rt::kCaptionFont);
    return;
  }
  const PlateLayout p = plate_layout(2, 600, 0);  // panels 293 x 366 pixels
  walk::rt::Srgb8Image plate{p.width, p.height,
                             std::vector<uint8_t>(size_t(p.width) * p.height * 3, 255)};
  const double per_metre = p.panel_height / 2.4;  // a 2.4 m film
  const walk::rt::PanelScale scale{0.25, per_metre};
  walk::rt::draw_ruler(plate, *text, p, 1, scale);
  const auto [x0, y0] = p.origin(1);
  const int top = y0 + p.panel_height;
  auto dark = [&](int x, int y) { return plate.rgb[(size_t(y) * p.width + x) * 3] < 128; };
  int outside = 0;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const bool ruler = x >= x0 && x < x0 + p.panel_width && y >= top && y < top + p.ruler_height;
      outside += dark(x, y) && !ruler;
    }
  }
  CHECK(outside == 0);
  // The major ticks at 0 and 1 m: inked a little under the line; halfway between two
  // tenths there is paper at the same height.
  const int y = top + static_cast<int>(std::lround(0.18 * p.caption_px)) + 2;
  for (const double x : {0.0, 1.0}) {
    const int column = x0 + static_cast<int>(std::floor(scale.column(x, p.panel_width)));
    CHECK(dark(column, y));
    const int between = x0 + static_cast<int>(std::floor(scale.column(x + 0.05, p.panel_width)));
    CHECK_FALSE(dark(between, y));
  }
}

TEST_CASE("walk-render strip: a plate of numbered, captioned panels and a contact sheet") {
  const std::string render = std::string(WALK_BINARY_DIR) + "/walk-render";
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("walk-render-plate-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string strip = (folder / "strip.png").string();
  // Two steps of the stick person hold four poses (strip_frames above): 4 panels in a row.
  const std::string dump = (folder / "panel.json").string();
  const std::string command = render + " strip --figure stick --steps 2 --poses 4 --spp 1 " +
                              "--noise 0 --threads 1 -q -o " + strip + " --dump-scene " + dump +
                              " 2>/dev/null";
  const int status = std::system(command.c_str());
  REQUIRE(status == 0);
  int w = 0, h = 0;
  const auto rgb = walk::rt::read_srgb8(strip, &w, &h);
  REQUIRE(rgb.has_value());
  // Without --size: 1600 wide, as tall as four 4:5 panels and their captions need.
  const PlateLayout p = plate_layout(4, 1600, 0);
  CHECK(p.rows == 1);
  CHECK(w == p.width);
  CHECK(h == p.height);
  auto pixel = [&](int x, int y) { return &(*rgb)[(size_t(y) * w + x) * 3]; };
  for (int i = 0; i < 4; ++i) {
    INFO("panel " << i + 1);
    const auto [x0, y0] = p.origin(i);
    // The paper left of the panel, a rendered panel (not paper) and ink in the caption.
    CHECK(pixel(x0 - 1, y0 + 10)[0] == walk::rt::kPlatePaper[0]);
    CHECK(pixel(x0 + p.panel_width / 2, y0 + 2)[0] != walk::rt::kPlatePaper[0]);
    int ink = 0;
    for (int y = y0 + p.panel_height; y < y0 + p.panel_height + p.caption_height; ++y)
      for (int x = x0; x < x0 + p.panel_width; ++x) ink += pixel(x, y)[0] < 100;
    if (walk::rt::TextRaster::load()) CHECK(ink > 100);
  }
  const auto md = walk::rt::read_metadata(strip);
  REQUIRE(md.has_value());
  CHECK(md->at("walk:driver") == "strip");
  CHECK(md->at("walk:partial") == "0");
  // --dump-scene is the first panel's scene, its orthographic camera included, and it
  // renders again as a still.
  std::ifstream dumped(dump);
  const std::string json((std::istreambuf_iterator<char>(dumped)),
                         std::istreambuf_iterator<char>());
  CHECK(json.find("\"ortho_height\"") != std::string::npos);
  const std::string again = render + " still --scene " + dump + " --size 40x50 --spp 1 -q -o " +
                            (folder / "again.png").string();
  CHECK(std::system(again.c_str()) == 0);
  const std::string sheet = (folder / "strip_contact.png").string();
  REQUIRE(walk::rt::read_srgb8(sheet, &w, &h).has_value());
  const PlateLayout twelve = plate_layout(12, 1600, 0);
  CHECK(twelve.columns == 6);
  CHECK(w == twelve.width);
  CHECK(h == twelve.height);
  std::filesystem::remove_all(folder);
}

TEST_CASE("walk-render strip: the EXR, which has no captions drawn, says them in its text") {
  const std::string render = std::string(WALK_BINARY_DIR) + "/walk-render";
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("walk-render-plate-text-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string exr = (folder / "strip.exr").string();
  const std::string dump = (folder / "panel.json").string();
  REQUIRE(std::system((render + " strip --figure stick --steps 2 --poses 4 --spp 1 --noise 0 " +
                       "--threads 1 -q --format both -o " + (folder / "strip.png").string() +
                       " --dump-scene " + dump + " 2>/dev/null")
                          .c_str()) == 0);
  const auto text = walk::rt::read_metadata(exr);
  REQUIRE(text.has_value());
  const auto png_text = walk::rt::read_metadata((folder / "strip.png").string());
  REQUIRE(png_text.has_value());
  // The first panel's camera, from the scene it dumped: a side view's film ortho_height
  // metres tall, centred on the eye's x.
  std::ifstream dumped(dump);
  const std::string json((std::istreambuf_iterator<char>(dumped)),
                         std::istreambuf_iterator<char>());
  auto number_after = [&](const std::string& key) {
    const size_t at = json.find(key);
    REQUIRE(at != std::string::npos);
    return std::strtod(json.c_str() + json.find_first_of("-0123456789", at + key.size()), nullptr);
  };
  const double ortho_height = number_after("\"ortho_height\"");
  const double eye_x = number_after("\"eye\"");
  const PlateLayout p = plate_layout(4, 1600, 0);
  for (int i = 0; i < 4; ++i) {
    const std::string key = "walk:panel_" + std::to_string(i + 1);
    INFO(key);
    REQUIRE(text->count(key) == 1);
    CHECK(text->at(key).rfind(std::to_string(i + 1) + " ", 0) == 0);  // numbered as drawn
    CHECK(text->at(key).find("frame ") != std::string::npos);
    const auto [x0, y0] = p.origin(i);
    CHECK(text->at(key + "_box") == std::to_string(x0) + " " + std::to_string(y0) + " " +
                                        std::to_string(p.panel_width) + " " +
                                        std::to_string(p.panel_height));
    double centre = 0.0, pixels_per_metre = 0.0;
    REQUIRE(std::sscanf(text->at(key + "_scale").c_str(), "%lf %lf", &centre, &pixels_per_metre) ==
            2);
    CHECK(std::abs(pixels_per_metre) == Approx(p.panel_height / ortho_height).epsilon(1e-6));
    if (i == 0) CHECK(centre == Approx(eye_x).margin(1e-6));
    CHECK(png_text->at(key) == text->at(key));  // the PNG's text says the same
  }
  CHECK(text->count("walk:panel_5") == 0);
  std::filesystem::remove_all(folder);
}

TEST_CASE("walk-render strip: the contact sheet is the --size asked, as the strip is") {
  // The sheet took --size's width only and its own height (1280x654 for --size 1280x600).
  const std::filesystem::path folder = walk::testing::scratch_folder("walk-render-strip", "size");
  const std::string render = std::string(WALK_BINARY_DIR) + "/walk-render";
  const walk::testing::ShellRun run = walk::testing::run_in(
      folder, render + " strip --figure stick --steps 2 --poses 4 --size 640x300 --spp 1 " +
                  "--noise 0 -q -o s.png");
  INFO(run.err);
  REQUIRE(run.status == 0);
  for (const char* name : {"s.png", "s_contact.png"}) {
    INFO(name);
    int w = 0, h = 0;
    REQUIRE(walk::rt::read_srgb8((folder / name).string(), &w, &h).has_value());
    CHECK(w == 640);
    CHECK(h == 300);
  }
  // The sheet's 12 panels fill that size: two rows of six, the last one's caption inside.
  const PlateLayout twelve = plate_layout(12, 640, 300);
  CHECK(twelve.rows == 2);
  const auto [x0, y0] = twelve.origin(11);
  CHECK(y0 + twelve.panel_height + twelve.caption_height <= 300);
  CHECK(x0 + twelve.panel_width <= 640);
  std::filesystem::remove_all(folder.parent_path());
}

TEST_CASE("walk-render strip: too small a --size for the poses there is room for is one line") {
  // The notice "room for 1 pose ..., not --poses 4" came before the refusal of the size:
  // a refusal in two lines, the first of which read as if the strip were drawn.
  const std::filesystem::path folder = walk::testing::scratch_folder("walk-render-strip", "small");
  const std::string render = std::string(WALK_BINARY_DIR) + "/walk-render";
  const walk::testing::ShellRun refused = walk::testing::run_in(
      folder, render + " strip --figure monster2 --steps 1 --poses 4 --size 40x24 -q -o a.png");
  INFO(refused.err);
  CHECK(refused.status == 2);
  CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
  CHECK(refused.err.find("smaller than 8x8 pixels") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(folder / "a.png"));
  // Where the size holds them, the notice says how many poses are drawn, in the singular
  // for one (a monster2 step of 0.5 m holds one 0.6 m wide pose).
  const walk::testing::ShellRun fewer = walk::testing::run_in(
      folder, render + " strip --figure monster2 --steps 1 --poses 4 --size 160x120 --spp 1 " +
                  "--noise 0 -q -o b.png");
  INFO(fewer.err);
  CHECK(fewer.status == 0);
  CHECK(fewer.err.find("room for 1 pose whose") != std::string::npos);
  CHECK(std::count(fewer.err.begin(), fewer.err.end(), '\n') == 1);
  CHECK(std::filesystem::exists(folder / "b.png"));
  std::filesystem::remove_all(folder.parent_path());
}
