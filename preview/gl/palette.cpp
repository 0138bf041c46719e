#include "preview/gl/palette.h"

namespace preview {

namespace {
Rgb body_colour(walk::FigureKind figure) {
  switch (figure) {
    case walk::FigureKind::Monster:
      return {0.35f, 0.72f, 0.32f};  // green
    case walk::FigureKind::Monster2:
      return {0.62f, 0.42f, 0.82f};  // violet
    case walk::FigureKind::Snowman:
      return {0.92f, 0.93f, 0.96f};  // snow
    case walk::FigureKind::Stick:
      return {0.80f, 0.70f, 0.52f};  // sand
  }
  return {0.8f, 0.8f, 0.8f};
}
}  // namespace

Rgb material_colour(walk::FigureKind figure, walk::Material material) {
  switch (material) {
    case walk::Material::Body:
      return body_colour(figure);
    case walk::Material::Head:
      return {0.98f, 0.80f, 0.62f};
    case walk::Material::LegRight:
      return {0.90f, 0.28f, 0.22f};
    case walk::Material::LegLeft:
      return {0.25f, 0.50f, 0.95f};
    case walk::Material::ArmRight:
      return {0.98f, 0.52f, 0.42f};
    case walk::Material::ArmLeft:
      return {0.50f, 0.72f, 1.00f};
    case walk::Material::Joint:
      return {0.40f, 0.40f, 0.44f};  // light enough to stand out against the dark sky
    case walk::Material::Foot:
      return {0.98f, 0.78f, 0.20f};
    case walk::Material::Count:
      break;
  }
  return {1.0f, 0.0f, 1.0f};
}

}  // namespace preview
