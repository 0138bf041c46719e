#include "solver/model/palette.h"

#include <cmath>

namespace walk {

namespace {

// Okabe & Ito (2008), "Color Universal Design": distinct for every common colour-vision
// deficiency, the right/left pairs differing in lightness as well as hue.
constexpr SrgbColour kVermillion{0xd5, 0x5e, 0x00}, kOrange{0xe6, 0x9f, 0x00};
constexpr SrgbColour kBlue{0x00, 0x72, 0xb2}, kSkyBlue{0x56, 0xb4, 0xe9};
constexpr SrgbColour kYellow{0xf0, 0xe4, 0x42};

// The class view's body colours, one a figure.
SrgbColour body_colour(FigureKind figure) {
  switch (figure) {
    case FigureKind::Monster:
      return {0x59, 0xb8, 0x52};  // green
    case FigureKind::Monster2:
      return {0x9e, 0x6b, 0xd1};  // violet
    case FigureKind::Snowman:
      return {0xeb, 0xed, 0xf5};  // snow
    case FigureKind::Stick:
      return {0xcc, 0xb3, 0x85};  // sand
  }
  return {0xcc, 0xcc, 0xcc};
}

}  // namespace

SrgbColour material_colour(FigureKind figure, Material material) {
  switch (material) {
    case Material::Body:
      return body_colour(figure);
    case Material::Head:
      return {0xfa, 0xcc, 0x9e};  // skin
    case Material::LegRight:
      return kVermillion;
    case Material::LegLeft:
      return kBlue;
    case Material::ArmRight:
      return kOrange;
    case Material::ArmLeft:
      return kSkyBlue;
    case Material::Joint:
      return {0xa0, 0xa0, 0xa8};  // light grey: stands out on the class view's dark sky
    case Material::Foot:
      return kYellow;
    case Material::Count:
      break;
  }
  return {0xff, 0x00, 0xff};
}

float srgb_unit(std::uint8_t channel) {
  return static_cast<float>(channel) / 255.0f;
}

float srgb_to_linear(std::uint8_t channel) {
  const double c = channel / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

}  // namespace walk
