#include "solver/model/palette.h"

#include <cmath>

namespace walk {

namespace {

// Okabe & Ito (2008), "Color Universal Design": distinct for every common colour-vision
// deficiency, the right/left pairs differing in lightness as well as hue.
constexpr SrgbColour kVermillion{0xd5, 0x5e, 0x00}, kOrange{0xe6, 0x9f, 0x00};
constexpr SrgbColour kBlue{0x00, 0x72, 0xb2}, kSkyBlue{0x56, 0xb4, 0xe9};
constexpr SrgbColour kYellow{0xf0, 0xe4, 0x42};

}  // namespace

SrgbColour material_colour(FigureKind figure, Material material) {
  switch (material) {
    case Material::Body:
      return SrgbColour::of_hex(traits(figure).body_colour);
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
