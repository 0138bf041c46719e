// Every figure of DESIGN (monster, monster2, snowman, stick) against every invariant, over
// 200 random valid parameter sets per figure and IK mode, walks of 1–10 steps; alternation,
// arrival at K·s, arm swing against the thigh, stable shapes, default proportions, and the
// issue's bad input for the phase-3 parameters.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "solver/base/correlation.h"
#include "solver/model/shapes.h"
#include "solver/model/state_machine.h"
#include "tests/support/invariants.h"

namespace walk {
namespace {

// Every figure of the table, so that a new one walks through every test here.
constexpr auto kFigures = [] {
  std::array<FigureKind, kFigureTraits.size()> all{};
  for (size_t i = 0; i < all.size(); ++i) all[i] = kFigureTraits[i].value;
  return all;
}();

// The figure-specific checks beyond the shared invariants.
void check_figure(const Timeline& tl) {
  const WalkSpec& spec = tl.spec;
  const Params& p = spec.params;
  const FigureTraits& t = traits(spec.figure);
  const int K = spec.steps;

  // Alternation: phase 2+ swings the right leg on even steps and the left on odd ones;
  // phase 1 always the right. Every span and every frame agrees.
  for (const StateSpan& span : tl.spans) {
    const Side expected = t.alternates && span.step % 2 == 1 ? Side::Left : Side::Right;
    REQUIRE(span.swing == expected);
    for (int i = span.first; i <= span.last; ++i) {
      REQUIRE(tl.frames[static_cast<size_t>(i)].swing == expected);
    }
  }
  // A knee-less leg never bends.
  if (!t.left_knee) {
    for (const Frame& f : tl.frames) REQUIRE(f.pose.left.zeta == 0.0);
  }

  // The IK: exact mode meets every target to 1e-9·L, and then K steps bring both feet and
  // the hips to x = K·s. Seed mode is open loop: each state's end misses its target by at
  // most the drift its span reports, and the timeline's max_drift is the largest of those.
  double largest = 0.0;
  for (const StateSpan& span : tl.spans) {
    const Frame& end = tl.frames[static_cast<size_t>(span.last)];
    largest = std::max(largest, span.drift);
    if (spec.ik == IkMode::Exact) {
      REQUIRE(span.drift <= 1e-9);
      for (int i = span.first; i <= span.last; ++i) {
        REQUIRE(tl.frames[static_cast<size_t>(i)].ik.residual <= 1e-9 * p.L);
      }
    } else {
      REQUIRE(end.ik.residual <= span.drift * p.L * (1 + 1e-9) + 1e-12 * p.L);
    }
  }
  REQUIRE(tl.max_drift == largest);
  const Frame& last = tl.frames.back();
  REQUIRE(last.state == StateKind::Rest);
  if (spec.ik == IkMode::Exact) {
    const double x = K * p.s;
    REQUIRE(at(last.joints, Joint::Hip).x() == Approx(x).margin(1e-9 * p.L * K));
    REQUIRE(at(last.joints, Joint::FootR).x() == Approx(x).margin(1e-9 * p.L * K));
    REQUIRE(at(last.joints, Joint::FootL).x() == Approx(x).margin(1e-9 * p.L * K));
    REQUIRE(at(last.joints, Joint::Hip).y() == Approx(2 * p.L).margin(1e-9 * p.L));
  }

  // Arms swing about the vertical in opposition to the same-side leg: the right arm goes
  // back as the right thigh moves ahead of the left, the left arm forward by as much; they
  // hang straight down when the legs are together and reach ±arm_swing at the widest stride.
  if (t.arms) {
    std::vector<double> arm_r, spread;
    double widest = 0.0, peak = 0.0;
    for (const Frame& f : tl.frames) {
      REQUIRE(f.pose.arm_left.swing == Approx(-f.pose.arm_right.swing).margin(1e-15));
      const double d = f.pose.right.theta - f.pose.left.theta;
      if (std::abs(d) > 1e-9) REQUIRE(f.pose.arm_right.swing * d < 0.0);
      arm_r.push_back(f.pose.arm_right.swing);
      spread.push_back(d);
      widest = std::max(widest, std::abs(d));
      peak = std::max(peak, std::abs(f.pose.arm_right.swing));
    }
    REQUIRE(widest > 0.0);
    REQUIRE(peak == Approx(p.arm_swing).epsilon(1e-12));
    REQUIRE(correlation(arm_r, spread) < -0.999999);
    REQUIRE(tl.frames.front().pose.arm_right.swing == 0.0);
    // The head rides on the hips: always above them, at a fixed distance.
    const double head = (t.torso ? p.torso : p.w) + p.neck + p.head_radius;
    for (const Frame& f : tl.frames) {
      const Vec3 d = at(f.joints, Joint::Head) - at(f.joints, Joint::Hip);
      REQUIRE(d.norm() == Approx(head).epsilon(1e-12));
      REQUIRE(d.y() > 0.0);
    }
  }

  // Shapes: the same primitives in the same order, with the same part ids, every frame.
  const Shapes first = make_shapes(spec.figure, p, tl.frames.front());
  for (size_t i = 0; i < tl.frames.size(); i += 7) {
    const Shapes s = make_shapes(spec.figure, p, tl.frames[i]);
    REQUIRE(s.spheres.size() == first.spheres.size());
    REQUIRE(s.capsules.size() == first.capsules.size());
    for (size_t k = 0; k < s.spheres.size(); ++k) {
      REQUIRE(s.spheres[k].part == first.spheres[k].part);
      REQUIRE(s.spheres[k].material == first.spheres[k].material);
    }
    for (size_t k = 0; k < s.capsules.size(); ++k) {
      REQUIRE(s.capsules[k].part == first.capsules[k].part);
    }
  }
}

struct Run {
  int status;
  std::string err;
};

Run walk_solve(const std::string& args) {
  const std::string command = std::string(WALK_SOLVE) + " " + args + " 2>&1 >/dev/null";
  std::string err;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) err += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

}  // namespace

TEST_CASE("every figure's row is whole: a title, a help text, its own name, key and colour",
          "[figures]") {
  std::set<std::string> names, titles, keys;
  std::set<std::uint32_t> colours;
  for (const FigureTraits& figure : kFigureTraits) {
    INFO("figure " << static_cast<int>(figure.value));
    CHECK(&traits(figure.value) == &figure);
    REQUIRE(figure.name != nullptr);
    REQUIRE(figure.title != nullptr);
    REQUIRE(figure.key != nullptr);
    REQUIRE(figure.key_help != nullptr);
    CHECK(std::string(figure.name) == figure_name(figure.value));
    CHECK(parse_figure(figure.name) == figure.value);
    // The plot's title and the help card name the figure and its phase.
    const std::string phase = "(phase " + std::to_string(figure.phase) + ")";
    CHECK(std::string(figure.title).find(phase) != std::string::npos);
    CHECK(std::string(figure.key_help).find(phase) != std::string::npos);
    CHECK(figure.phase >= 1);
    CHECK(figure.phase <= 3);
    // One key from 1 to 9 each: the class view switches figures with them.
    CHECK(std::string(figure.key).size() == 1);
    CHECK(figure.key[0] >= '1');
    CHECK(figure.key[0] <= '9');
    CHECK(names.insert(figure.name).second);
    CHECK(titles.insert(figure.title).second);
    CHECK(keys.insert(figure.key).second);
    CHECK(colours.insert(figure.body_colour).second);  // a class tells the phases apart
  }
}

TEST_CASE("every figure keeps every invariant over 200 random walks per IK mode", "[figures]") {
  std::mt19937 rng(31415);
  double seed_drift = 0.0;
  for (FigureKind figure : kFigures) {
    for (IkMode ik : {IkMode::Exact, IkMode::Seed}) {
      for (int n = 0; n < 200; ++n) {
        const FallModel fall = n % 2 ? FallModel::Pendulum : FallModel::Quadratic;
        const WalkSpec spec = testing::random_spec(rng, figure, ik, fall);
        INFO(figure_name(figure) << " " << ik_mode_name(ik) << " walk " << n
                                 << " steps=" << spec.steps << " N=" << spec.params.N
                                 << " s=" << spec.params.s << " L=" << spec.params.L);
        REQUIRE(spec.steps >= 1);
        REQUIRE(spec.steps <= 10);
        const Timeline tl = solve_walk(spec);
        testing::check_invariants(tl);
        check_figure(tl);
        if (ik == IkMode::Seed) seed_drift = std::max(seed_drift, tl.max_drift);
      }
    }
  }
  // Seed mode's drift is reported, not hidden: one Jacobian step a frame misses.
  REQUIRE(seed_drift > 1e-6);
}

// Regression: a walk the random test once found (N = 5, a steep fall to α₁ = 52°) bent the
// trailing knee 46.8° in the pull-up's first frame, when its foot left full reach at full
// speed (ζ = 2 acos(r/2L) grows like √u). Every path is now timed by smoothstep (easing.h),
// so r leaves 2L quadratically and ζ grows linearly: the pull-up's first frame changes no
// joint more than twice as much as the frames inside the states around it.
// (s is 0.9 here: the original s = 0.454 put the hip past the landing spot, now refused.)
TEST_CASE("the phase-2 trailing knee bends smoothly out of the straight leg at small N",
          "[figures]") {
  WalkSpec spec;
  spec.figure = FigureKind::Monster2;
  spec.params = default_params(FigureKind::Monster2);
  spec.ik = IkMode::Seed;
  Params& p = spec.params;
  p.L = 0.509095;
  p.w = 0.363057;
  p.a = 0.471949;
  p.theta1 = radians(29.584);
  p.s = 0.9;
  p.N = 5;
  p.dt = 0.0216773;
  p.c1 = radians(-275.043);
  p.c2 = radians(-679.79);
  p.dtheta4 = radians(0.912401);
  p.clearance = 0.0912583;
  spec.steps = 1;
  const Timeline tl = solve_walk(spec);
  CHECK(testing::worst_seam_ratio(tl) <= 2.0);
  testing::check_invariants(tl);
}

TEST_CASE("walks of 1 to 10 steps with every figure's defaults", "[figures]") {
  for (FigureKind figure : kFigures) {
    for (int K = 1; K <= 10; ++K) {
      WalkSpec spec;
      spec.figure = figure;
      spec.params = default_params(figure);
      spec.steps = K;
      INFO(figure_name(figure) << " K=" << K);
      const Timeline tl = solve_walk(spec);
      testing::check_invariants(tl);
      check_figure(tl);
    }
  }
}

TEST_CASE("the stick person's defaults are a 1.75 m adult", "[figures]") {
  const Params p = default_params(FigureKind::Stick);
  // Standing on the drawn ground (one foot sphere below y = 0, shapes.cpp), the top of the
  // head is at 2L + torso + neck + 2·head_radius + foot radius.
  WalkSpec spec;
  spec.figure = FigureKind::Stick;
  spec.params = p;
  spec.steps = 1;
  const Timeline tl = solve_walk(spec);
  const Shapes shapes = make_shapes(FigureKind::Stick, p, tl.frames.front());
  const auto box = bounds(shapes);
  const double height = box[1].y() - shapes.ground.height;
  REQUIRE(height == Approx(1.75).margin(0.02));
  // Winter's anthropometric table (Biomechanics and Motor Control of Human Movement, 4th
  // ed., fig. 4.1) in fractions of the height H: hip (greater trochanter) 0.530 H,
  // shoulder 0.818 H, shoulder width 0.259 H, upper arm 0.186 H, forearm 0.146 H; thigh
  // and shank 0.245–0.246 H each. Held to ±15 % (a stick figure, not a model of a person).
  const double H = 1.75;
  auto near = [&](double value, double fraction) {
    INFO(value << " vs " << fraction << " H");
    REQUIRE(value == Approx(fraction * H).epsilon(0.15));
  };
  near(2 * p.L, 0.530);
  near(2 * p.L + p.torso, 0.818);
  near(p.shoulder_width, 0.259);
  near(p.upper_arm, 0.186);
  near(p.forearm + 0.5 * 0.108 * H, 0.146 + 0.5 * 0.108);  // to the middle of the hand
  near(p.L, 0.245);
  // The hands hang above the knees and far above the ground.
  const Frame& rest = tl.frames.front();
  REQUIRE(at(rest.joints, Joint::HandR).y() > at(rest.joints, Joint::KneeR).y());
}

TEST_CASE("every figure's defaults are valid and its head and hands sit where they should",
          "[figures]") {
  for (FigureKind figure : kFigures) {
    WalkSpec spec;
    spec.figure = figure;
    spec.params = default_params(figure);
    spec.steps = 1;
    INFO(figure_name(figure));
    REQUIRE_NOTHROW(validate_walk(spec));
    const Timeline tl = solve_walk(spec);
    const Frame& rest = tl.frames.front();
    const FigureTraits& t = traits(figure);
    if (t.head) {
      // The snowman's head sits on its body sphere (gap `neck`), the stick's on its torso.
      const double base = t.torso ? spec.params.torso : spec.params.w;
      REQUIRE(at(rest.joints, Joint::Head).y() ==
              Approx(2 * spec.params.L + base + spec.params.neck + spec.params.head_radius));
    }
    if (t.arms) {
      for (Joint hand : {Joint::HandR, Joint::HandL}) {
        REQUIRE(at(rest.joints, hand).y() > 0.25 * spec.params.L);
      }
    }
  }
}

TEST_CASE("walk-solve rejects bad phase-3 input with one line, exit 2", "[figures][cli]") {
  struct Case {
    const char* args;
    std::vector<const char*> says;
  };
  const std::vector<Case> cases = {
      {"--figure snowmen", {"unknown figure 'snowmen'", "did you mean 'snowman'"}},
      {"--figure stick --set arm_swing=120", {"arm_swing = 120", "[0, 60] deg"}},
      {"--figure stick --set arm_swing=-5", {"arm_swing = -5", "out of range"}},
      {"--figure snowman --set elbow=170", {"elbow = 170", "[0, 120] deg"}},
      {"--figure stick --set torso=0", {"torso = 0", "(0, 5] m"}},
      {"--figure stick --set head_radius=-0.1", {"head_radius = -0.1"}},
      {"--figure stick --set shoulder_width=0", {"shoulder_width = 0"}},
      {"--figure stick --set upper_arm=1.5", {"upper_arm", "ground"}},
      {"--figure snowman --set forearm=1", {"forearm", "ground"}},
      {"--figure stick --steps 0", {"--steps = 0", "[1, 1000]"}},
      {"--figure stick --steps 1001", {"--steps = 1001", "[1, 1000]"}},
      {"--figure stick --plot out.pdf", {"out.pdf", ".svg"}},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Run run = walk_solve(c.args);
    INFO(run.err);
    REQUIRE(run.status == 2);
    REQUIRE(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    for (const char* s : c.says) REQUIRE(run.err.find(s) != std::string::npos);
  }
}

TEST_CASE("an unwritable plot or BVH path fails with exit 2 and leaves nothing", "[figures][cli]") {
  namespace fs = std::filesystem;
  // A missing folder fails at once; an existing directory as the target fails only at the
  // final rename, after the whole file was written to its temporary name — which must
  // then be gone too.
  const fs::path dir = fs::path(WALK_BINARY_DIR) / "figures_test_out";
  fs::remove_all(dir);
  fs::create_directories(dir / "taken.svg");
  fs::create_directories(dir / "taken.png");
  fs::create_directories(dir / "taken.bvh");
  const std::string d = dir.string();
  for (const std::string& args :
       {std::string("--figure stick --plot /nonexistent-dir/walk.svg"),
        std::string("--figure stick --plot /nonexistent-dir/walk.png"),
        std::string("--figure snowman --format bvh -o /nonexistent-dir/walk.bvh"),
        "--figure stick --plot " + d + "/taken.svg", "--figure stick --plot " + d + "/taken.png",
        "--figure snowman --format bvh -o " + d + "/taken.bvh"}) {
    INFO(args);
    const Run run = walk_solve(args);
    INFO(run.err);
    REQUIRE(run.status == 2);
    REQUIRE(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    REQUIRE(run.err.find("cannot write") != std::string::npos);
  }
  REQUIRE_FALSE(fs::exists("/nonexistent-dir"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    INFO(e.path());
    REQUIRE(fs::is_directory(e.path()));  // only the three folders: no temporary left
    ++entries;
  }
  REQUIRE(entries == 3);
  fs::remove_all(dir);
}

}  // namespace walk
