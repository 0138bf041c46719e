// walk-preview run as a program: under Xvfb for pictures (each test starts its own
// xvfb-run), and without any display for the errors. The pictures are checked at the
// joints' projected pixel positions the program reports, so the figure must be drawn
// where the camera says it is.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "solver/io/image_file.h"
#include "tests/support/shell_run.h"

namespace fs = std::filesystem;

namespace {

const std::string kProgram = std::string(WALK_BINARY_DIR) + "/walk-preview";

using Run = walk::testing::ShellRun;
using walk::testing::read_text;
using walk::testing::run_in;

// A fresh folder per test, so screenshots (out/) and outputs never mix.
fs::path scratch(const std::string& name) {
  return walk::testing::scratch_folder("walk-preview-test", name);
}

// walk-preview with these arguments and no display at all.
Run without_display(const fs::path& dir, const std::string& args) {
  return run_in(dir, "env -u DISPLAY -u WAYLAND_DISPLAY timeout 60 " + kProgram + " " + args);
}

// Each line a walk-preview run, all under one Xvfb server (a server start costs a second).
Run under_xvfb(const fs::path& dir, const std::vector<std::string>& argument_lines,
               const std::string& program = kProgram) {
  std::ofstream script(dir / "script.sh");
  script << "set -e\n";
  for (const std::string& args : argument_lines) script << program << " " << args << "\n";
  script.close();
  // -n: spread parallel test processes over server numbers; -a still finds a free one.
  const std::string server = std::to_string(100 + getpid() % 5000);
  return run_in(dir, "timeout 150 xvfb-run -a -n " + server +
                         " -s '-screen 0 1280x1024x24 -noreset' sh ./script.sh");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::string json_text(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex pattern("\"" + key + "\": \"([^\"]*)\"");
  return std::regex_search(json, m, pattern) ? m[1].str() : "<missing " + key + ">";
}

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex pattern("\"" + key + "\": ([-0-9.e+]+)");
  REQUIRE(std::regex_search(json, m, pattern));
  return std::stod(m[1].str());
}

std::map<std::string, std::array<double, 2>> joints_of(const std::string& json) {
  std::map<std::string, std::array<double, 2>> joints;
  const std::regex pattern("\"([a-z_]+)\": \\[([-0-9.]+), ([-0-9.]+)\\]");
  for (std::sregex_iterator it(json.begin(), json.end(), pattern), end; it != end; ++it) {
    joints[(*it)[1].str()] = {std::stod((*it)[2].str()), std::stod((*it)[3].str())};
  }
  return joints;
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  std::array<int, 3> at(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// A snapshot's RGB (walk-preview writes 8-bit RGB PNGs through solver/io/image_file.h).
Image load(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::optional<walk::PngImage> png = walk::decode_png(bytes);
  REQUIRE(png.has_value());
  REQUIRE(png->channels == 3);
  return Image{png->width, png->height, png->pixels};
}

int difference(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

double fraction_differing(const Image& a, const Image& b) {
  REQUIRE(a.rgb.size() == b.rgb.size());
  size_t differing = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) differing += difference(a.at(x, y), b.at(x, y)) > 24;
  }
  return double(differing) / (double(a.width) * a.height);
}

// "n" then `frames` × "right": from the start of a state to its middle.
std::string to_next_state_middle() {
  std::string keys = "n";
  for (int i = 0; i < 12; ++i) keys += ",right";
  return keys;
}

}  // namespace

TEST_CASE("without a display it says so in one line and exits 2") {
  const fs::path dir = scratch("no-display");
  const Run run = without_display(dir, "--snapshot shot.png");
  CHECK(run.status == 2);
  CHECK(run.out.empty());
  REQUIRE(lines_of(run.err).size() == 1);
  CHECK(run.err.find("no display") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "shot.png"));
}

TEST_CASE("bad input is one line naming the option and what is allowed with exit 2 and no file") {
  const fs::path dir = scratch("bad-input");
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"--size 10x20", {"--size", "10x20", "[64, 8192]"}},
      {"--size wide", {"--size", "wide", "WxH"}},
      {"--figure dog", {"dog", "monster, monster2, snowman, stick"}},
      {"--frame 100000", {"--frame", "100000", "allowed [0, "}},
      {"--at step:2", {"--at", "2", "[0, 1]"}},
      {"--at walk:0.5", {"walk", "rest, lift, step, pullup"}},
      {"--keys space,bogus", {"--keys", "bogus"}},
      {"--set theta1=95", {"theta1", "95"}},
      {"--samples 3", {"--samples", "1, 2, 4 or 8"}},
      {"--lesson nowhere.toml", {"nowhere.toml"}},
      // As walk-solve and walk-render refuse it (it was solved exactly without a word).
      {"--figure stick --gait natural --ik seed", {"--gait natural solves its feet exactly"}},
      {"--figure monster --gait natural", {"--gait natural needs a knee in each leg"}},
  };
  for (const auto& [args, words] : cases) {
    INFO(args);
    const Run run = without_display(dir, args + " --snapshot shot.png");
    CHECK(run.status == 2);
    CHECK(lines_of(run.err).size() == 1);
    for (const std::string& word : words) CHECK(run.err.find(word) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "shot.png"));
  }
}

TEST_CASE("replayed keys step the player like a user (status without a display)") {
  const fs::path dir = scratch("keys");
  const Run start = without_display(dir, "--print-status");
  REQUIRE(start.status == 0);
  CHECK(json_text(start.out, "state") == "rest");
  const int last = static_cast<int>(json_number(start.out, "frames")) - 1;
  // The state and the frame within it after the keys; `frame` is checked when >= 0.
  struct Expect {
    std::string keys, state;
    int frame_in_state, frame;
  };
  // A state's own frames are i = 1 … n (its i = 0 is the last state's last frame), so the
  // state keys land on i = 1; rest is the one frame i = 0.
  const std::vector<Expect> expected = {
      {"n", "lift", 1, -1},
      {"n,n", "step", 1, -1},
      {"n,n,n", "pullup", 1, -1},
      {"n,n,n,n", "rest", 0, -1},
      {"n,n,n,n,n", "lift", 1, -1},
      {"n,n,p", "lift", 1, -1},
      {"n,right,right", "lift", 3, -1},
      {"up,up,down", "lift", 1, -1},
      {"end", "rest", 0, last},
      {"end,right", "rest", 0, 0},
      {"end,l,right", "rest", 0, last},
      {"left", "rest", 0, last},
      {"n,right,left", "lift", 1, -1},
  };
  for (const Expect& e : expected) {
    INFO(e.keys);
    const Run run = without_display(dir, "--keys " + e.keys + " --print-status");
    REQUIRE(run.status == 0);
    CHECK(json_text(run.out, "state") == e.state);
    CHECK(json_number(run.out, "frame_in_state") == e.frame_in_state);
    if (e.frame >= 0) CHECK(json_number(run.out, "frame") == e.frame);
  }
  const Run modes = without_display(dir, "--keys 4,m,b,space,],f2,v --print-status");
  CHECK(json_text(modes.out, "figure") == "stick");
  CHECK(json_text(modes.out, "ik") == "seed");
  CHECK(modes.out.find("\"compare\": true") != std::string::npos);
  CHECK(modes.out.find("\"playing\": true") != std::string::npos);
  CHECK(json_number(modes.out, "speed") == 2);
  CHECK(json_number(modes.out, "theta1_deg") == Approx(45));
  CHECK(json_text(modes.out, "view") == "side");

  // A value the solver refuses leaves the last good walk and says why.
  // (s + 0.05 takes the stick person's step past its reach at the end of the fall.)
  const Run refused = without_display(dir, "--figure stick --keys f4 --print-status");
  CHECK(json_number(refused.out, "s") == 0.5);
  CHECK(json_text(refused.out, "notice").rfind("refused: ", 0) == 0);
  // F5/F6 keep the time a state takes: N − 5 is no longer refused at the defaults.
  const Run fewer = without_display(dir, "--keys f5 --print-status");
  CHECK(json_number(fewer.out, "N") == 20);
  CHECK(json_text(fewer.out, "notice").rfind("N = 20", 0) == 0);
}

TEST_CASE("Esc closes and never quits, q asks once after a change, 0 resets (the program)") {
  const fs::path dir = scratch("forgiving-keys");
  const auto status = [&](const std::string& args) {
    const Run run = without_display(dir, args + " --print-status");
    INFO(args << "\n" << run.err);
    REQUIRE(run.status == 0);
    return run.out;
  };
  // Esc closed the panel and quit with it (every change lost); now one Esc a thing.
  const std::string closed = status("--figure stick --keys e,h,f2,esc,esc,esc");
  CHECK(closed.find("\"quit\": false") != std::string::npos);
  CHECK(closed.find("\"panel\": false") != std::string::npos);
  CHECK(closed.find("\"help\": false") != std::string::npos);
  CHECK(json_text(closed, "notice") == "Esc closes the panel and the help; q quits");

  const std::string asked = status("--figure stick --keys f1,q");
  CHECK(asked.find("\"quit\": false") != std::string::npos);
  CHECK(json_text(asked, "notice").rfind("press q again to quit: your changes will be lost", 0) ==
        0);
  const std::string kept = status("--figure stick --keys f1,q,space");
  CHECK(kept.find("\"quit\": false") != std::string::npos);
  CHECK(kept.find("\"playing\": false") != std::string::npos);  // space only cancelled
  // A quit ends the replay: the keys after it are not pressed.
  const std::string quit = status("--figure stick --keys f1,q,q,right");
  CHECK(quit.find("\"quit\": true") != std::string::npos);
  CHECK(json_number(quit, "frame") == 0);
  CHECK(status("--keys q,right").find("\"quit\": true") != std::string::npos);

  // 0: the command line's walk again (its --set too), the view and the state kept.
  const std::string reset = status("--figure stick --set theta1=30 --keys v,n,f2,g,2,0");
  CHECK(json_text(reset, "figure") == "stick");
  CHECK(json_number(reset, "theta1_deg") == Approx(30));
  CHECK(json_text(reset, "view") == "side");
  CHECK(json_text(reset, "state") == "lift");
  CHECK(json_text(reset, "notice").rfind("reset to the walk it started with", 0) == 0);
}

TEST_CASE(
    "walk-preview --session FILE: w saves the class's state, the next run opens where it was "
    "left") {
  const fs::path dir = scratch("session");
  const Run saved =
      without_display(dir,
                      "--figure stick --session class.json --keys 2,f2,n,right,a,o,w,q,q "
                      "--print-status");
  INFO(saved.err);
  REQUIRE(saved.status == 0);
  REQUIRE(fs::exists(dir / "class.json"));
  const Run opened = without_display(dir, "--session class.json --print-status");
  INFO(opened.err);
  REQUIRE(opened.status == 0);
  for (const char* key : {"figure", "state", "view"})
    CHECK(json_text(opened.out, key) == json_text(saved.out, key));
  CHECK(json_text(opened.out, "figure") == "monster2");
  CHECK(json_number(opened.out, "frame") == json_number(saved.out, "frame"));
  CHECK(json_number(opened.out, "theta1_deg") == json_number(saved.out, "theta1_deg"));
  CHECK(opened.out.find("\"plot\": true") != std::string::npos);
  // A broken file: one line naming it, exit 2.
  std::ofstream(dir / "broken.json") << "{\"figure\": \"dog\"}";
  const Run broken = without_display(dir, "--session broken.json --print-status");
  CHECK(broken.status == 2);
  CHECK(lines_of(broken.err).size() == 1);
  CHECK(broken.err.find("broken.json") != std::string::npos);
}

TEST_CASE("each figure is drawn where its projected joints are in every state") {
  const fs::path dir = scratch("joints");
  // One run a figure: a screenshot (s) at rest and in the middle of lift, step and pull-up.
  const std::string keys = "s," + to_next_state_middle() + ",s,p," + to_next_state_middle() +
                           ",s,p," + to_next_state_middle() + ",s";
  std::vector<std::string> runs;
  const std::vector<std::string> figures = {"monster", "monster2", "snowman", "stick"};
  for (const std::string& figure : figures) {
    runs.push_back("--figure " + figure +
                   " --flat --view side --size 640x480 --print-joints --keys " + keys);
  }
  const Run run = under_xvfb(dir, runs);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const std::vector<std::string> lines = lines_of(run.out);
  REQUIRE(lines.size() == 4 * figures.size());

  std::vector<Image> pictures;
  for (const std::string& line : lines) {
    const std::string file = json_text(line, "file");
    INFO(file);
    const Image image = load(dir / file);
    const auto background = image.at(1, 1);
    const auto joints = joints_of(line);
    std::vector<std::string> names = {"hip", "knee_r", "foot_r", "foot_l"};
    if (file.find("snowman") != std::string::npos || file.find("stick") != std::string::npos) {
      names.insert(names.end(), {"knee_l", "head", "hand_r", "hand_l"});
    }
    for (const std::string& name : names) {
      INFO(name);
      REQUIRE(joints.count(name) == 1);
      const auto [x, y] = joints.at(name);
      REQUIRE(x >= 0);
      REQUIRE(y >= 0);
      REQUIRE(x < image.width);
      REQUIRE(y < image.height);
      CHECK(difference(image.at(int(x), int(y)), background) > 30);
    }
    // Half a picture away from the hip there is nothing but background.
    const auto [hx, hy] = joints.at("hip");
    CHECK(difference(image.at((int(hx) + image.width / 2) % image.width, int(hy)), background) < 4);
    pictures.push_back(image);
  }
  // The states look different from each other: the pose moves.
  for (size_t f = 0; f < figures.size(); ++f) {
    for (size_t s = 1; s < 4; ++s) {
      INFO(figures[f] << " state " << s);
      CHECK(fraction_differing(pictures[4 * f + s - 1], pictures[4 * f + s]) > 0.002);
    }
  }
}

TEST_CASE("lit snapshots show the figure and the panel and move between frames") {
  const fs::path dir = scratch("lit");
  std::ofstream(dir / "lesson.toml") << "title = \"A test lesson\"\n"
                                        "[walk]\nfigure = \"monster2\"\nsteps = 1\n"
                                        "[states.lift]\nnarrative = \"The leg rises.\"\n";
  const Run run = under_xvfb(
      dir, {
               "--lesson lesson.toml --snapshot lesson.png --at lift:0.5 --print-status",
               "--figure monster2 --steps 1 --snapshot no-lesson.png --at lift:0.5",
               "--figure stick --snapshot stick-a.png --at step:0.2",
               "--figure stick --snapshot stick-b.png --at step:0.8",
               "--figure snowman --snapshot snowman.png --keys n,n,n,right,right --print-status",
               "--figure monster --snapshot help.png --keys h",
           });
  INFO(run.err);
  REQUIRE(run.status == 0);
  const std::vector<std::string> statuses = lines_of(run.out);
  REQUIRE(statuses.size() == 2);
  CHECK(json_text(statuses[0], "figure") == "monster2");  // the lesson's walk
  CHECK(json_text(statuses[1], "state") == "pullup");     // the keys ran before the snapshot
  const Image a = load(dir / "stick-a.png"), b = load(dir / "stick-b.png");
  CHECK(a.width == 1280);
  CHECK(a.height == 720);
  CHECK(fraction_differing(a, b) > 0.003);
  // The head-up panel: dark, with bright text in it (some pixels near white).
  int bright = 0, dark = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width / 4; ++x) {
      const auto c = a.at(x, y);
      bright += c[0] > 200 && c[1] > 200 && c[2] > 200;
      dark += c[0] < 30 && c[1] < 30 && c[2] < 30;
    }
  }
  CHECK(bright > 2000);
  CHECK(dark > a.width / 4 * a.height / 2);
  // The help overlay covers the middle of the picture with its panel and text.
  const Image help = load(dir / "help.png"), plain = load(dir / "snowman.png");
  CHECK(fraction_differing(help, plain) > 0.2);
  // The lesson's panel fills the bottom of the scene; the head-up panel is the same.
  const Image lesson = load(dir / "lesson.png"), bare = load(dir / "no-lesson.png");
  size_t bottom = 0, hud = 0;
  for (int y = 0; y < lesson.height; ++y) {
    for (int x = 0; x < lesson.width; ++x) {
      const bool differs = difference(lesson.at(x, y), bare.at(x, y)) > 24;
      if (x > lesson.width / 2 && y > lesson.height * 0.8) bottom += differs;
      if (x < lesson.width / 4) hud += differs;
    }
  }
  CHECK(bottom > size_t(lesson.width / 2 * lesson.height * 0.2 * 0.3));
  CHECK(hud < 100);
}

TEST_CASE("the HUD's text keeps its size when a key changes what it says") {
  // Issue 13: the panel shrank its font to fit its longest line, so F7 ("quadratic" →
  // "pendulum") resized every line. The first HUD line ("stick · phase 3") must be the
  // same pixels in both snapshots.
  const fs::path dir = scratch("hud-size");
  const Run run =
      under_xvfb(dir, {"--figure stick --snapshot quadratic.png --at lift:0.5",
                       "--figure stick --snapshot pendulum.png --at lift:0.5 --keys f7"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  const Image a = load(dir / "quadratic.png"), b = load(dir / "pendulum.png");
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  // The top 6 % of the left quarter: the first line of the HUD.
  int differing = 0, inked = 0;
  for (int y = 0; y < a.height * 6 / 100; ++y) {
    for (int x = 0; x < a.width / 4; ++x) {
      differing += difference(a.at(x, y), b.at(x, y)) > 24;
      inked += a.at(x, y)[0] > 128;
    }
  }
  CHECK(inked > 50);  // there is text there
  CHECK(differing == 0);
}

TEST_CASE("r says on screen when walk-render is not beside walk-preview") {
  const fs::path dir = scratch("no-renderer");
  const fs::path alone = dir / "walk-preview";  // a copy with no walk-render next to it
  fs::copy_file(kProgram, alone);
  const Run run = under_xvfb(dir, {"--keys n,r --print-status"}, alone.string());
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(json_text(run.out, "notice").find("walk-render is not built") != std::string::npos);
  CHECK(json_text(run.out, "state") == "lift");
}

TEST_CASE(
    "empty values, a given --bench-fps 0 and a folder or FIFO as lesson are refused "
    "(issue 16)") {
  const fs::path dir = scratch("hostile-options");
  fs::create_directories(dir / "folder.toml");
  REQUIRE(::mkfifo((dir / "pipe.toml").c_str(), 0600) == 0);
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"--snapshot ''", {"--snapshot needs a value"}},
      {"--lesson '' --snapshot shot.png", {"--lesson needs a value"}},
      {"--bench-fps 0", {"--bench-fps = 0 is out of range; allowed [1, 100000]"}},
      {"--lesson folder.toml --snapshot shot.png", {"'folder.toml' is a folder"}},
      {"--lesson pipe.toml --snapshot shot.png", {"'pipe.toml' is a named pipe"}},
      {"--figure $'stick\\nwalk-preview: ok' --snapshot shot.png", {"'stick\\nwalk-preview: ok'"}},
      {"--snapshot $'a\\x1b[2J.txt'", {"'a\\x1b[2J.txt' must name a .png file"}},
  };
  for (const auto& [args, words] : cases) {
    INFO(args);
    // bash, for $'...'; the options are checked before the display is looked for.
    const Run run = run_in(dir, "timeout 20 bash -c \"" + kProgram + " " + args + "\"");
    CHECK(run.status == 2);
    CHECK(lines_of(run.err).size() == 1);
    CHECK(run.err.find('\x1b') == std::string::npos);
    for (const std::string& word : words) CHECK(run.err.find(word) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "shot.png"));
  }
}

namespace {

// The column of the picture's lower part with the most playhead red (#d91a1a) in it.
int playhead_column(const Image& image) {
  int best = -1, most = 0;
  for (int x = 0; x < image.width; ++x) {
    int red = 0;
    for (int y = image.height * 2 / 3; y < image.height; ++y) {
      const auto c = image.at(x, y);
      red += c[0] > 170 && c[1] < 70 && c[2] < 70;
    }
    if (red > most) {
      most = red;
      best = x;
    }
  }
  return most > 40 ? best : -1;
}

bool near_colour(const std::array<int, 3>& c, const std::array<int, 3>& want, int tolerance) {
  return std::abs(c[0] - want[0]) <= tolerance && std::abs(c[1] - want[1]) <= tolerance &&
         std::abs(c[2] - want[2]) <= tolerance;
}

}  // namespace

TEST_CASE("the angle plot's playhead moves with the frame, in proportion to time") {
  const fs::path dir = scratch("plot");
  const Run run = under_xvfb(dir, {"--figure stick --plot --frame 10 --snapshot f10.png",
                                   "--figure stick --keys a --frame 30 --snapshot f30.png",
                                   "--figure stick --plot --frame 40 --snapshot f40.png",
                                   "--figure stick --frame 40 --snapshot none.png"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  const int x10 = playhead_column(load(dir / "f10.png"));
  const int x30 = playhead_column(load(dir / "f30.png"));
  const int x40 = playhead_column(load(dir / "f40.png"));
  REQUIRE(x10 > 0);
  CHECK(x30 > x10);
  CHECK(x40 > x30);
  // time = frame · dt: 30 frames after frame 10 is 1.5 times 20 frames (±2 px of rounding).
  CHECK(double(x40 - x10) == Approx(1.5 * (x30 - x10)).margin(2.0));
  CHECK(playhead_column(load(dir / "none.png")) == -1);  // no plot, no playhead
}

TEST_CASE("the side view marks each planted foot's print and this frame's contact") {
  const fs::path dir = scratch("footprints");
  const Run run =
      under_xvfb(dir, {"--figure stick --at lift:0.5 --print-joints --snapshot lift.png",
                       "--figure stick --at lift:0.5 --view orbit --snapshot orbit.png"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  const auto joints = joints_of(lines_of(run.out).at(0));
  const Image lift = load(dir / "lift.png"), orbit = load(dir / "orbit.png");
  // The planted left foot (blue, #0072b2) stands at x = 0, where the right foot (vermillion,
  // #d55e00) stood before it lifted: both prints are under it, in their lanes.
  const auto [fx, fy] = joints.at("foot_l");
  const auto find_under = [&](const Image& image, int x, const std::array<int, 3>& colour) {
    for (int y = int(fy); y < std::min(image.height, int(fy) + 80); ++y) {
      if (near_colour(image.at(x, y), colour, 40)) return y;
    }
    return -1;
  };
  const int left_print = find_under(lift, int(fx), {0, 114, 178});
  const int right_print = find_under(lift, int(fx), {213, 94, 0});
  CHECK(left_print > int(fy));
  CHECK(right_print > int(fy));
  CHECK(right_print < left_print);  // the right foot's lane is the upper one
  // 60 px behind the heel there is no print; the orbit view draws none at all.
  CHECK(find_under(lift, int(fx) - 60, {0, 114, 178}) == -1);
  CHECK(find_under(orbit, int(fx), {0, 114, 178}) < 0);
  // The contact: a yellow patch (#ffe61a) on the ground line under the planted foot.
  bool contact = false;
  for (int y = int(fy); y < int(fy) + 40; ++y)
    contact |= near_colour(lift.at(int(fx), y), {255, 230, 26}, 40);
  CHECK(contact);
}

TEST_CASE("onion ghosts are drawn where the step's earlier states' poses project") {
  const fs::path dir = scratch("onion");
  const Run run =
      under_xvfb(dir, {"--figure stick --at lift:1 --print-joints --snapshot ghost.png",
                       "--figure stick --at step:0.8 --print-joints --snapshot plain.png",
                       "--figure stick --at step:0.8 --onion states --snapshot onion.png",
                       "--figure stick --at step:0.8 --keys k --snapshot key.png"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  const std::vector<std::string> lines = lines_of(run.out);
  REQUIRE(lines.size() == 2);
  const auto ghost = joints_of(lines[0]), now = joints_of(lines[1]);
  const Image plain = load(dir / "plain.png"), onion = load(dir / "onion.png");
  // The end of the lift's swing knee, far from every joint of the current pose: the ghost
  // is there in the onion picture only.
  const auto [gx, gy] = ghost.at("knee_r");
  double nearest = 1e9;
  for (const auto& [name, p] : now) nearest = std::min(nearest, std::hypot(p[0] - gx, p[1] - gy));
  REQUIRE(nearest > 25);
  CHECK(difference(onion.at(int(gx), int(gy)), plain.at(int(gx), int(gy))) > 30);
  // The current pose is drawn whole in front of its ghosts: its joints look the same.
  for (const char* name : {"hip", "knee_r", "foot_r", "head"}) {
    INFO(name);
    const auto [x, y] = now.at(name);
    CHECK(difference(onion.at(int(x), int(y)), plain.at(int(x), int(y))) < 12);
  }
  // k turns on the same skin (its notice aside).
  CHECK(difference(load(dir / "key.png").at(int(gx), int(gy)), onion.at(int(gx), int(gy))) < 6);
}

TEST_CASE("at 640x480 the open parameter panel leaves the HUD's state and frame under it") {
  // The panel opens over the HUD's column there, and hid the whole HUD: a class lost which
  // state and frame it was looking at. The strip under the panel says them, in yellow.
  const fs::path dir = scratch("hud-strip");
  const Run run = under_xvfb(dir, {"--figure monster --at step:0.2 --keys e --size 640x480 "
                                   "--snapshot early.png",
                                   "--figure monster --at step:0.6 --keys e --size 640x480 "
                                   "--snapshot late.png"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  const Image a = load(dir / "early.png"), b = load(dir / "late.png");
  REQUIRE(a.width == 640);
  REQUIRE(b.height == 480);
  // The bottom tenth of the left 40 %: the HUD's column (272 px) under the panel's rows.
  int differing = 0, yellow = 0;
  for (int y = a.height * 9 / 10; y < a.height; ++y) {
    for (int x = 0; x < a.width * 2 / 5; ++x) {
      differing += difference(a.at(x, y), b.at(x, y)) > 24;
      const auto c = a.at(x, y);
      yellow += c[0] > 200 && c[1] > 160 && c[2] < 120;
    }
  }
  CHECK(yellow > 50);     // "3 step · frame 6 of 25" in the heading's colour
  CHECK(differing > 20);  // frame 6 and frame 16 read differently
}
