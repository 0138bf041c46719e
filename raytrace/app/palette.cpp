#include "raytrace/app/palette.h"

namespace walk::rt {

namespace {

MaterialDesc plastic(const char* name, Color color, float roughness) {
  return {name, BsdfKind::Plastic, color, roughness};
}

}  // namespace

std::vector<MaterialDesc> figure_palette(FigureKind figure) {
  const bool person = figure == FigureKind::Stick;
  const bool snowman = figure == FigureKind::Snowman;
  const Color body = person    ? Color(0.62f, 0.6f, 0.56f)
                     : snowman ? Color(0.82f, 0.82f, 0.8f)
                               : Color(0.78f, 0.24f, 0.13f);
  const Color head = person ? Color(0.72f, 0.46f, 0.33f) : body;
  std::vector<MaterialDesc> m(static_cast<size_t>(Material::Count) + 2);
  auto set = [&m](Material which, MaterialDesc desc) { m[static_cast<size_t>(which)] = desc; };
  set(Material::Body, plastic("body", body, 0.38f));
  set(Material::Head, plastic("head", head, 0.38f));
  set(Material::LegRight, plastic("leg_right", {0.06f, 0.3f, 0.5f}, 0.32f));
  set(Material::LegLeft, plastic("leg_left", {0.8f, 0.5f, 0.08f}, 0.32f));
  set(Material::ArmRight, plastic("arm_right", {0.08f, 0.36f, 0.56f}, 0.32f));
  set(Material::ArmLeft, plastic("arm_left", {0.82f, 0.55f, 0.1f}, 0.32f));
  set(Material::Joint, {"joint", BsdfKind::Metal, {0.91f, 0.89f, 0.85f}, 0.28f});
  set(Material::Foot, plastic("foot", {0.04f, 0.04f, 0.045f}, 0.45f));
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
