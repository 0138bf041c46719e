#include "solver/io/bvh.h"

#include <fmt/format.h>

#include <string_view>

#include "solver/base/number_text.h"

namespace walk {

std::vector<BvhNode> bvh_skeleton(FigureKind figure, bool feet) {
  const FigureTraits& t = traits(figure);
  // Names follow the common mocap (CMU, Mixamo) convention so that retargeting tools
  // recognise the bones. The pelvis rotation is the body's pitch, negated: pose.cpp tilts
  // the up axis forward (toward +x) by `pitch`, which is a negative turn about +z.
  std::vector<BvhNode> nodes = {{"Hips", Joint::Hip, -1, BvhAngle::Pitch}};
  auto add = [&nodes](const char* name, Joint joint, int parent, BvhAngle angle, Side side) {
    nodes.push_back({name, joint, parent, angle, side});
    return static_cast<int>(nodes.size()) - 1;
  };
  // A thigh turns forward by θ (a positive turn about +z takes down toward +x), the shin
  // backward from it by ζ; the knee-less phase-1 left leg has ζ = 0 throughout.
  for (Side side : {Side::Right, Side::Left}) {
    const bool right = side == Side::Right;
    const int hip = add(right ? "RightUpLeg" : "LeftUpLeg", right ? Joint::HipR : Joint::HipL, 0,
                        BvhAngle::Theta, side);
    const int knee = add(right ? "RightLeg" : "LeftLeg", right ? Joint::KneeR : Joint::KneeL, hip,
                         BvhAngle::Zeta, side);
    if (!feet) {
      add("", right ? Joint::FootR : Joint::FootL, knee, BvhAngle::None, side);
      continue;
    }
    // The foot turns from the shin so that its world turn is its pitch (toe up > 0).
    const int ankle = add(right ? "RightFoot" : "LeftFoot", right ? Joint::FootR : Joint::FootL,
                          knee, BvhAngle::Ankle, side);
    add("", right ? Joint::ToeR : Joint::ToeL, ankle, BvhAngle::None, side);
  }
  if (!t.head) return nodes;
  // The neck and head are rigid with the body: a joint with zero rotation, so that the
  // head gets a bone of its own in Blender.
  const int neck = add("Neck", Joint::Neck, 0, BvhAngle::None, Side::Right);
  add("", Joint::Head, neck, BvhAngle::None, Side::Right);
  if (!t.arms) return nodes;
  for (Side side : {Side::Right, Side::Left}) {
    const bool right = side == Side::Right;
    const int shoulder =
        add(right ? "RightArm" : "LeftArm", right ? Joint::ShoulderR : Joint::ShoulderL, neck,
            BvhAngle::Swing, side);
    const int elbow = add(right ? "RightForeArm" : "LeftForeArm",
                          right ? Joint::ElbowR : Joint::ElbowL, shoulder, BvhAngle::Elbow, side);
    add("", right ? Joint::HandR : Joint::HandL, elbow, BvhAngle::None, side);
  }
  return nodes;
}

std::vector<double> bvh_rotations(FigureKind figure, const PoseAngles& pose) {
  const std::vector<BvhNode> nodes = bvh_skeleton(figure, pose.feet);
  std::vector<double> angles;
  angles.reserve(nodes.size());
  for (const BvhNode& node : nodes) {
    const bool right = node.side == Side::Right;
    const LegAngles& leg = right ? pose.right : pose.left;
    const ArmAngles& arm = right ? pose.arm_right : pose.arm_left;
    switch (node.angle) {
      case BvhAngle::None:
        angles.push_back(0.0);
        break;
      case BvhAngle::Pitch:
        angles.push_back(-pose.pitch);
        break;
      case BvhAngle::Theta:
        angles.push_back(leg.theta);
        break;
      case BvhAngle::Zeta:
        angles.push_back(-leg.zeta);  // the knee bends backward: a negative turn about +z
        break;
      case BvhAngle::Swing:
        angles.push_back(arm.swing);
        break;
      case BvhAngle::Elbow:
        angles.push_back(arm.elbow);  // pose.cpp folds the forearm forward
        break;
      case BvhAngle::Ankle:
        // The shin's world turn is θ − pitch − ζ (pose.cpp); the foot's must be its pitch.
        angles.push_back(leg.foot - (leg.theta - pose.pitch - leg.zeta));
        break;
    }
  }
  return angles;
}

namespace {

// Nine decimals: 1e-9 m in positions and 1e-9° in angles (a 2 m limb then errs by 4e-11 m),
// far inside the round trip's 1e-6 m.
std::string fixed(double value) {
  return fmt::format("{:.9f}", value == 0.0 ? 0.0 : value);
}

std::string triple(const Vec3& v) {
  return fixed(v.x()) + " " + fixed(v.y()) + " " + fixed(v.z());
}

// Writes node `i` and its subtree, children in skeleton order.
void write_node(std::string& out, const std::vector<BvhNode>& nodes, const Joints& rest, int i,
                int depth) {
  const BvhNode& node = nodes[static_cast<size_t>(i)];
  const std::string indent(static_cast<size_t>(depth), '\t');
  // The root's offset is zero and its position channels are absolute world positions:
  // readers that add the offset and readers that replace it then agree.
  const Vec3 offset =
      node.parent < 0
          ? Vec3::Zero()
          : Vec3(at(rest, node.joint) - at(rest, nodes[static_cast<size_t>(node.parent)].joint));
  if (node.end_site()) {
    out += indent + "End Site\n" + indent + "{\n" + indent + "\tOFFSET " + triple(offset) + "\n" +
           indent + "}\n";
    return;
  }
  out += indent + (node.parent < 0 ? "ROOT " : "JOINT ") + node.name + "\n" + indent + "{\n";
  out += indent + "\tOFFSET " + triple(offset) + "\n";
  out += indent +
         (node.parent < 0 ? "\tCHANNELS 6 Xposition Yposition Zposition " : "\tCHANNELS 3 ") +
         "Zrotation Xrotation Yrotation\n";
  for (int c = 0; c < static_cast<int>(nodes.size()); ++c) {
    if (nodes[static_cast<size_t>(c)].parent == i) write_node(out, nodes, rest, c, depth + 1);
  }
  out += indent + "}\n";
}

}  // namespace

std::string to_bvh(const Timeline& timeline) {
  const FigureKind figure = timeline.spec.figure;
  const Params& p = timeline.spec.params;
  const bool feet = timeline.spec.gait == Gait::Natural;
  const std::vector<BvhNode> nodes = bvh_skeleton(figure, feet);
  // The rest pose the offsets are measured in: every angle zero, so every limb hangs
  // straight down, the feet are flat and the body is upright.
  PoseAngles rest;
  rest.hip = Vec2(0.0, 2 * p.L);
  rest.feet = feet;
  const Joints rest_joints = pose_joints(figure, p, rest);

  std::string out = "HIERARCHY\n";
  write_node(out, nodes, rest_joints, 0, 0);
  out += "MOTION\nFrames: " + std::to_string(timeline.frames.size()) + "\n";
  // dt in full: the reader's clock must not drift from the timeline's.
  out += "Frame Time: " + full_number(p.dt) + "\n";
  for (const Frame& f : timeline.frames) {
    out += triple(at(f.joints, Joint::Hip));
    const std::vector<double> angles = bvh_rotations(figure, f.pose);
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].end_site()) continue;
      out += ' ';
      out += fixed(degrees(angles[i]));
      out += " 0 0";
    }
    out += "\n";
  }
  return out;
}

}  // namespace walk
