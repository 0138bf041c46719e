#include "raytrace/app/palette.h"

#include "solver/model/palette.h"

namespace walk::rt {

Color albedo(FigureKind figure, Material material) {
  const SrgbColour c = material_colour(figure, material);
  return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
}

std::vector<MaterialDesc> figure_palette(FigureKind figure) {
  std::vector<MaterialDesc> m(static_cast<size_t>(Material::Count) + 2);
  // Plastic everywhere but the joints, which are metal: the same kinds as before the one
  // palette, only the colours now come from it.
  auto set = [&](Material which, const char* name, BsdfKind kind, float roughness) {
    m[static_cast<size_t>(which)] = {name, kind, albedo(figure, which), roughness};
  };
  set(Material::Body, "body", BsdfKind::Plastic, 0.38f);
  set(Material::Head, "head", BsdfKind::Plastic, 0.38f);
  set(Material::LegRight, "leg_right", BsdfKind::Plastic, 0.32f);
  set(Material::LegLeft, "leg_left", BsdfKind::Plastic, 0.32f);
  set(Material::ArmRight, "arm_right", BsdfKind::Plastic, 0.32f);
  set(Material::ArmLeft, "arm_left", BsdfKind::Plastic, 0.32f);
  set(Material::Joint, "joint", BsdfKind::Metal, 0.28f);
  set(Material::Foot, "foot", BsdfKind::Plastic, 0.45f);
  m[kGroundMaterialA] = {"ground_light", BsdfKind::Diffuse, {0.5f, 0.47f, 0.42f}, 1.0f};
  m[kGroundMaterialB] = {"ground_dark", BsdfKind::Diffuse, {0.31f, 0.3f, 0.29f}, 1.0f};
  return m;
}

std::vector<MaterialDesc> faded(const std::vector<MaterialDesc>& figure, const Color& toward,
                                float amount) {
  std::vector<MaterialDesc> out = figure;
  for (MaterialDesc& m : out) m.color = glm::mix(m.color, toward, amount);
  return out;
}

}  // namespace walk::rt
