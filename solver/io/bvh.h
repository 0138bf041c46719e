// The timeline as a Biovision Hierarchy (BVH) file, for Blender and other animation tools.
//
// BVH is Y-up and right-handed, and so is our world (x forward, y up, z to the walker's
// right), so BVH coordinates are world coordinates unchanged, in metres: Blender's
// importer with its defaults (Forward −Z, Up Y, scale 1) shows the figure upright,
// walking along +X, at its true size. docs/exports.md has the details.
//
// Every joint turns about the lateral axis only (the model is sagittal), so each joint's
// rotation is one Z angle; the channels still carry all three ("Zrotation Xrotation
// Yrotation", the CMU order, X and Y always 0) because importers expect three.
#pragma once

#include <string>
#include <vector>

#include "solver/model/timeline.h"

namespace walk {

// Which of the pose's angles turns a node (about +Z, the lateral axis).
enum class BvhAngle { None, Pitch, Theta, Zeta, Swing, Elbow, Ankle };

// One node of the BVH hierarchy: a joint with channels, or an End Site (a leaf's tip).
struct BvhNode {
  const char* name;  // BVH joint name ("Hips", "RightUpLeg", ...); "" for End Sites
  Joint joint;       // the timeline joint this node sits on
  int parent;        // index into the skeleton, −1 for the root
  BvhAngle angle = BvhAngle::None;
  Side side = Side::Right;  // whose θ, ζ, swing or elbow
  bool end_site() const { return *name == '\0'; }
};

// The figure's hierarchy in depth-first order (parents before children). Offsets come
// from the rest pose: standing, legs straight, arms hanging straight down, feet flat. With
// `feet` (the natural gait) each leg ends in a foot bone from the ankle to the toe.
std::vector<BvhNode> bvh_skeleton(FigureKind figure, bool feet = false);

// The rotation about +Z of each node at a frame, radians (0 for End Sites). Applied from
// the root down, they reproduce the frame's joint positions exactly.
std::vector<double> bvh_rotations(FigureKind figure, const PoseAngles& pose);

std::string to_bvh(const Timeline& timeline);

}  // namespace walk
