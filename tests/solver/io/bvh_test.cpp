// The BVH export read back by a reader of the test's own (nothing of export_bvh.cpp but
// to_bvh), every joint recomputed by forward kinematics and held to the timeline's
// positions to 1e-6 m.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "solver/io/bvh.h"
#include "solver/model/state_machine.h"
#include "tests/support/invariants.h"

namespace walk {
namespace {

// ---- a small BVH reader (Biovision's format: HIERARCHY of nested joints, then MOTION) ----
struct BvhJoint {
  std::string name;  // End Sites are named "<parent>/End"
  int parent = -1;
  Vec3 offset = Vec3::Zero();
  std::vector<std::string> channels;
  int first_channel = 0;  // index of its first value in a MOTION row
};

struct BvhFile {
  std::vector<BvhJoint> joints;
  int frames = 0;
  double frame_time = 0.0;
  std::vector<std::vector<double>> motion;
};

class BvhReader {
 public:
  explicit BvhReader(const std::string& text) : in_(text) {}

  BvhFile read() {
    expect("HIERARCHY");
    expect("ROOT");
    read_joint(next(), -1);
    expect("MOTION");
    expect("Frames:");
    file_.frames = std::stoi(next());
    expect("Frame");
    expect("Time:");
    file_.frame_time = std::stod(next());
    for (int f = 0; f < file_.frames; ++f) {
      std::vector<double> row(static_cast<size_t>(channels_));
      for (double& v : row) v = std::stod(next());
      file_.motion.push_back(row);
    }
    std::string extra;
    REQUIRE_FALSE(in_ >> extra);  // nothing after the last frame
    return file_;
  }

 private:
  std::string next() {
    std::string token;
    REQUIRE(in_ >> token);
    return token;
  }
  void expect(const std::string& word) { REQUIRE(next() == word); }
  Vec3 read_vec() {
    const double x = std::stod(next()), y = std::stod(next()), z = std::stod(next());
    return {x, y, z};
  }

  void read_joint(const std::string& name, int parent) {
    BvhJoint joint;
    joint.name = name;
    joint.parent = parent;
    expect("{");
    expect("OFFSET");
    joint.offset = read_vec();
    const bool end = name.size() > 4 && name.substr(name.size() - 4) == "/End";
    if (!end) {
      expect("CHANNELS");
      const int n = std::stoi(next());
      for (int c = 0; c < n; ++c) joint.channels.push_back(next());
      joint.first_channel = channels_;
      channels_ += n;
    }
    const int index = static_cast<int>(file_.joints.size());
    file_.joints.push_back(joint);
    for (std::string word = next(); word != "}"; word = next()) {
      if (word == "JOINT") {
        read_joint(next(), index);
      } else {
        REQUIRE(word == "End");
        expect("Site");
        read_joint(name + "/End", index);
      }
    }
  }

  std::istringstream in_;
  BvhFile file_;
  int channels_ = 0;
};

// World positions of every BVH joint at one frame: each joint's frame is its parent's,
// moved by OFFSET (plus the root's position channels) and turned by its rotation
// channels in the order listed (R = R₁·R₂·R₃, the BVH convention).
std::vector<Vec3> forward_kinematics(const BvhFile& bvh, const std::vector<double>& row) {
  std::vector<Eigen::Matrix3d> rotation(bvh.joints.size());
  std::vector<Vec3> position(bvh.joints.size());
  for (size_t i = 0; i < bvh.joints.size(); ++i) {
    const BvhJoint& j = bvh.joints[i];
    Vec3 local = j.offset;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    for (size_t c = 0; c < j.channels.size(); ++c) {
      const double v = row[static_cast<size_t>(j.first_channel) + c];
      const std::string& ch = j.channels[c];
      if (ch == "Xposition")
        local.x() += v;
      else if (ch == "Yposition")
        local.y() += v;
      else if (ch == "Zposition")
        local.z() += v;
      else {
        const Vec3 axis = ch == "Xrotation"   ? Vec3::UnitX()
                          : ch == "Yrotation" ? Vec3::UnitY()
                                              : Vec3::UnitZ();
        REQUIRE((ch == "Xrotation" || ch == "Yrotation" || ch == "Zrotation"));
        R = R * Eigen::AngleAxisd(radians(v), axis).toRotationMatrix();
      }
    }
    if (j.parent < 0) {
      position[i] = local;
      rotation[i] = R;
    } else {
      const auto p = static_cast<size_t>(j.parent);
      position[i] = position[p] + rotation[p] * local;
      rotation[i] = rotation[p] * R;
    }
  }
  return position;
}

// Which timeline joint each BVH joint stands for (the names docs/exports.md promises).
const std::map<std::string, Joint>& bvh_names() {
  static const std::map<std::string, Joint> names = {
      {"Hips", Joint::Hip},
      {"RightUpLeg", Joint::HipR},
      {"RightLeg", Joint::KneeR},
      {"RightLeg/End", Joint::FootR},
      {"LeftUpLeg", Joint::HipL},
      {"LeftLeg", Joint::KneeL},
      {"LeftLeg/End", Joint::FootL},
      {"Neck", Joint::Neck},
      {"Neck/End", Joint::Head},
      {"RightArm", Joint::ShoulderR},
      {"RightForeArm", Joint::ElbowR},
      {"RightForeArm/End", Joint::HandR},
      {"LeftArm", Joint::ShoulderL},
      {"LeftForeArm", Joint::ElbowL},
      {"LeftForeArm/End", Joint::HandL},
      {"RightFoot", Joint::FootR},
      {"RightFoot/End", Joint::ToeR},
      {"LeftFoot", Joint::FootL},
      {"LeftFoot/End", Joint::ToeL},
  };
  return names;
}

// The joints a figure really has (the others sit at the hip and are not exported).
size_t expected_joint_count(FigureKind figure, Gait gait) {
  const FigureTraits& t = traits(figure);
  return 7 + (t.head ? 2 : 0) + (t.arms ? 6 : 0) + (gait == Gait::Natural ? 2 : 0);
}

// Reads `text` back and checks every joint of every frame against the timeline.
void check_round_trip(const Timeline& tl, const std::string& text) {
  const BvhFile bvh = BvhReader(text).read();
  REQUIRE(bvh.frames == static_cast<int>(tl.frames.size()));
  REQUIRE(bvh.frame_time == Approx(tl.spec.params.dt).epsilon(1e-9));
  REQUIRE(bvh.joints.size() == expected_joint_count(tl.spec.figure, tl.spec.gait));
  REQUIRE(bvh.joints[0].name == "Hips");
  REQUIRE(bvh.joints[0].channels.size() == 6);
  for (size_t i = 1; i < bvh.joints.size(); ++i) {
    const bool end = bvh.joints[i].name.find("/End") != std::string::npos;
    REQUIRE(bvh.joints[i].channels.size() == (end ? 0u : 3u));
  }
  double worst = 0.0;
  for (size_t f = 0; f < tl.frames.size(); ++f) {
    const std::vector<Vec3> world = forward_kinematics(bvh, bvh.motion[f]);
    for (size_t i = 0; i < bvh.joints.size(); ++i) {
      const auto found = bvh_names().find(bvh.joints[i].name);
      REQUIRE(found != bvh_names().end());
      worst = std::max(worst, (world[i] - at(tl.frames[f].joints, found->second)).norm());
    }
  }
  INFO("largest FK error " << worst << " m");
  REQUIRE(worst <= 1e-6);
}

WalkSpec default_spec(FigureKind figure, int steps, IkMode ik) {
  WalkSpec spec;
  spec.figure = figure;
  spec.params = default_params(figure);
  spec.steps = steps;
  spec.ik = ik;
  return spec;
}

const FigureKind kFigures[] = {FigureKind::Monster, FigureKind::Monster2, FigureKind::Snowman,
                               FigureKind::Stick};

}  // namespace

TEST_CASE("BVH round trip: FK of the file equals the timeline to 1e-6 m, every figure", "[bvh]") {
  for (FigureKind figure : kFigures) {
    for (IkMode ik : {IkMode::Exact, IkMode::Seed}) {
      INFO(figure_name(figure) << " " << ik_mode_name(ik));
      const Timeline tl = solve_walk(default_spec(figure, 3, ik));
      check_round_trip(tl, to_bvh(tl));
    }
  }
}

TEST_CASE("BVH round trip of natural walks: the feet's bones reach the toes", "[bvh]") {
  for (FigureKind figure : {FigureKind::Monster2, FigureKind::Snowman, FigureKind::Stick}) {
    INFO(figure_name(figure));
    WalkSpec spec = default_spec(figure, 4, IkMode::Exact);
    spec.gait = Gait::Natural;
    const Timeline tl = solve_walk(spec);
    const std::string bvh = to_bvh(tl);
    CHECK(bvh.find("JOINT RightFoot") != std::string::npos);
    CHECK(bvh.find("JOINT LeftFoot") != std::string::npos);
    check_round_trip(tl, bvh);
  }
}

TEST_CASE("BVH round trip over random valid parameter sets", "[bvh]") {
  std::mt19937 rng(20261214);
  for (int trial = 0; trial < 24; ++trial) {
    const FigureKind figure = kFigures[trial % 4];
    WalkSpec spec = testing::random_spec(rng, figure, trial % 2 ? IkMode::Seed : IkMode::Exact,
                                         FallModel::Quadratic);
    spec.steps = 1 + trial % 3;
    INFO("trial " << trial << " " << figure_name(figure));
    const Timeline tl = solve_walk(spec);
    check_round_trip(tl, to_bvh(tl));
  }
}

TEST_CASE("BVH is upright, in metres, and walks along +x", "[bvh]") {
  // The stick person's defaults: hips at 2L above the ground, the head above the neck; after
  // K steps the root has moved K·s along +x and not at all sideways.
  const int K = 2;
  const Timeline tl = solve_walk(default_spec(FigureKind::Stick, K, IkMode::Exact));
  const BvhFile bvh = BvhReader(to_bvh(tl)).read();
  const Params& p = tl.spec.params;
  const std::vector<Vec3> first = forward_kinematics(bvh, bvh.motion.front());
  const std::vector<Vec3> last = forward_kinematics(bvh, bvh.motion.back());
  // Joint order is the file's; find by name.
  auto index = [&](const std::string& name) {
    for (size_t i = 0; i < bvh.joints.size(); ++i) {
      if (bvh.joints[i].name == name) return i;
    }
    FAIL("no joint " << name);
    return size_t{0};
  };
  REQUIRE(first[index("Hips")].y() == Approx(2 * p.L));
  REQUIRE(first[index("RightLeg/End")].y() == Approx(0.0).margin(1e-9));
  REQUIRE(first[index("Neck/End")].y() > first[index("Neck")].y());
  // Right is +z (the walker's right), left is −z.
  REQUIRE(first[index("RightUpLeg")].z() == Approx(p.a / 2));
  REQUIRE(first[index("LeftUpLeg")].z() == Approx(-p.a / 2));
  REQUIRE(last[index("Hips")].x() == Approx(K * p.s).margin(1e-9));
  REQUIRE(last[index("Hips")].z() == Approx(0.0).margin(1e-12));
}

TEST_CASE("walk-solve --format bvh writes a file that reads back", "[bvh][cli]") {
  const std::string path = std::string(WALK_BINARY_DIR) + "/bvh_test_snowman.bvh";
  std::remove(path.c_str());
  const std::string command =
      std::string(WALK_SOLVE) + " --figure snowman --steps 2 --format bvh -o " + path;
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream file(path);
  REQUIRE(file);
  std::stringstream text;
  text << file.rdbuf();
  check_round_trip(solve_walk(default_spec(FigureKind::Snowman, 2, IkMode::Exact)), text.str());
  std::remove(path.c_str());
}

}  // namespace walk
