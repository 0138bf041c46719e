#include "solver/model/shapes.h"

#include <array>
#include <limits>

namespace walk {

std::string_view material_name(Material material) {
  return name_of(kMaterialNames, material);
}

namespace {

// Builds a figure's primitives in a fixed order, numbering the parts as it goes.
class ShapeBuilder {
 public:
  explicit ShapeBuilder(const Joints& joints) : joints_(joints) {}
  void sphere(Joint j, double radius, Material m) {
    shapes_.spheres.push_back({at(joints_, j), radius, m, next_part_++});
  }
  void sphere(const Vec3& c, double radius, Material m) {
    shapes_.spheres.push_back({c, radius, m, next_part_++});
  }
  void capsule(Joint a, Joint b, double radius, Material m) {
    capsule(at(joints_, a), at(joints_, b), radius, m);
  }
  void capsule(const Vec3& a, const Vec3& b, double radius, Material m) {
    shapes_.capsules.push_back({a, b, radius, m, next_part_++});
  }
  Shapes take(double ground) {
    shapes_.ground.height = ground;
    return std::move(shapes_);
  }

 private:
  const Joints& joints_;
  Shapes shapes_;
  int next_part_ = 0;
};

}  // namespace

Shapes make_shapes(FigureKind figure, const Params& p, const Frame& frame) {
  const FigureTraits& t = traits(figure);
  const Joints& j = frame.joints;
  ShapeBuilder b(j);
  // Limb thickness scales with the leg so every figure keeps its proportions.
  const double limb = (t.torso ? 0.075 : 0.11) * p.L;
  const double joint = 1.2 * limb;
  const double foot = 1.45 * limb;

  if (t.torso) {
    b.capsule(Joint::HipL, Joint::HipR, limb * 1.2, Material::Body);            // pelvis
    b.capsule(Joint::Hip, Joint::Neck, limb * 1.35, Material::Body);            // torso
    b.capsule(Joint::ShoulderL, Joint::ShoulderR, limb * 1.1, Material::Body);  // shoulders
    const Vec3 neck = at(j, Joint::Neck);
    const Vec3 head = at(j, Joint::Head);
    const Vec3 chin = head + (neck - head).normalized() * p.head_radius;
    b.capsule(neck, chin, limb * 0.9, Material::Body);  // neck
  } else {
    b.sphere(Joint::Body, p.w, Material::Body);
  }
  if (t.head) b.sphere(Joint::Head, p.head_radius, Material::Head);

  // Legs: the right always has a knee; the phase-1 left leg is one straight stick.
  b.capsule(Joint::HipR, Joint::KneeR, limb, Material::LegRight);
  b.capsule(Joint::KneeR, Joint::FootR, limb, Material::LegRight);
  b.sphere(Joint::KneeR, joint, Material::Joint);
  if (t.left_knee) {
    b.capsule(Joint::HipL, Joint::KneeL, limb, Material::LegLeft);
    b.capsule(Joint::KneeL, Joint::FootL, limb, Material::LegLeft);
    b.sphere(Joint::KneeL, joint, Material::Joint);
  } else {
    b.capsule(Joint::HipL, Joint::FootL, limb, Material::LegLeft);
  }
  // The natural gait's feet: a sole from heel to toe and two bones up to the ankle, thin
  // enough to read the rockers; the seed's figures stand on a ball.
  const double sole = 0.45 * limb;
  if (frame.pose.feet) {
    for (const auto& [ankle, heel, toe] : {std::array{Joint::FootR, Joint::HeelR, Joint::ToeR},
                                           std::array{Joint::FootL, Joint::HeelL, Joint::ToeL}}) {
      b.sphere(ankle, joint * 0.8, Material::Joint);
      b.capsule(heel, toe, sole, Material::Foot);
      b.capsule(ankle, heel, sole, Material::Foot);
      b.capsule(ankle, toe, sole, Material::Foot);
    }
  } else {
    b.sphere(Joint::FootR, foot, Material::Foot);
    b.sphere(Joint::FootL, foot, Material::Foot);
  }

  if (t.arms) {
    const double arm = 0.8 * limb;
    b.capsule(Joint::ShoulderR, Joint::ElbowR, arm, Material::ArmRight);
    b.capsule(Joint::ElbowR, Joint::HandR, arm, Material::ArmRight);
    b.capsule(Joint::ShoulderL, Joint::ElbowL, arm, Material::ArmLeft);
    b.capsule(Joint::ElbowL, Joint::HandL, arm, Material::ArmLeft);
    for (Joint k : {Joint::ElbowR, Joint::ElbowL}) b.sphere(k, 1.15 * arm, Material::Joint);
    for (Joint k : {Joint::HandR, Joint::HandL}) b.sphere(k, 1.5 * arm, Material::Joint);
  }
  // The drawn ground sits one foot radius below y = 0, so a planted foot's sphere (or sole)
  // rests on it instead of sinking half into it; the model's ground (and every invariant)
  // is y = 0.
  return b.take(frame.pose.feet ? -sole : -foot);
}

std::array<Vec3, 2> bounds(const Shapes& shapes) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  auto grow = [&](const Vec3& c, double r) {
    lo = lo.cwiseMin(c - Vec3::Constant(r));
    hi = hi.cwiseMax(c + Vec3::Constant(r));
  };
  for (const auto& s : shapes.spheres) grow(s.center, s.radius);
  for (const auto& c : shapes.capsules) {
    grow(c.a, c.radius);
    grow(c.b, c.radius);
  }
  return {lo, hi};
}

}  // namespace walk
