// The only geometry the two views get: a frame's pose as spheres and capsules (each with
// a material and a part id), and the ground plane. The preview draws these with OpenGL,
// the path tracer hands them to Embree; neither knows anything else of the figure.
#pragma once

#include <string_view>
#include <vector>

#include "solver/base/enum_names.h"
#include "solver/model/conventions.h"
#include "solver/model/figure.h"
#include "solver/model/params.h"
#include "solver/model/timeline.h"

namespace walk {

// What a primitive is made of. The renderer and the preview map these to colours
// (a palette per figure); the right side and the left side differ so a class can tell
// the legs apart.
enum class Material { Body, Head, LegRight, LegLeft, ArmRight, ArmLeft, Joint, Foot, Count };
inline constexpr EnumTable<Material, static_cast<size_t>(Material::Count)> kMaterialNames{{
    {Material::Body, "body"},
    {Material::Head, "head"},
    {Material::LegRight, "leg_right"},
    {Material::LegLeft, "leg_left"},
    {Material::ArmRight, "arm_right"},
    {Material::ArmLeft, "arm_left"},
    {Material::Joint, "joint"},
    {Material::Foot, "foot"},
}};
std::string_view material_name(Material material);

// A part id names one rigid piece (e.g. "right shin"): the same piece has the same id in
// every frame of a walk, so motion blur can follow it from frame to frame.
struct Sphere {
  Vec3 center;
  double radius;
  Material material;
  int part;
};

// A capsule: the segment a–b swept by a sphere of `radius` (both ends rounded).
struct Capsule {
  Vec3 a, b;
  double radius;
  Material material;
  int part;
};

struct Ground {
  double height = 0.0;  // the plane y = height
};

struct Shapes {
  std::vector<Sphere> spheres;
  std::vector<Capsule> capsules;
  Ground ground;
};

// The figure of `figure` at `frame`. The same figure always yields the same number of
// primitives in the same order (with the same part ids).
Shapes make_shapes(FigureKind figure, const Params& params, const Frame& frame);

// The axis-aligned box around all primitives (not the ground): {min, max}.
std::array<Vec3, 2> bounds(const Shapes& shapes);

}  // namespace walk
