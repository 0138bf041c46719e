// The product's one palette: the display (sRGB) colour of every walk::Material of every
// figure. The class view, the plots, the path-traced images and the handouts all take
// their colours from here, so a colour names the same limb everywhere: the right side
// warm (vermillion leg, orange arm), the left side cool (blue leg, sky-blue arm), from
// Okabe and Ito's colour-blind-safe set; docs/conventions.md ("Colours") lists them.
#pragma once

#include <cstdint>

#include "solver/model/figure.h"
#include "solver/model/shapes.h"

namespace walk {

// An 8-bit sRGB colour, as a screen shows it and as a web page writes it (#rrggbb).
struct SrgbColour {
  std::uint8_t r, g, b;

  static constexpr SrgbColour of_hex(std::uint32_t rgb) {
    return {static_cast<std::uint8_t>(rgb >> 16), static_cast<std::uint8_t>(rgb >> 8),
            static_cast<std::uint8_t>(rgb)};
  }

  constexpr std::uint32_t hex() const {
    return (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | std::uint32_t{b};
  }
  friend constexpr bool operator==(const SrgbColour&, const SrgbColour&) = default;
};

// The colour of `material` on `figure`: only the body differs between figures (its
// FigureTraits::body_colour); the limbs, head, joints and feet are the same.
SrgbColour material_colour(FigureKind figure, Material material);

// One 8-bit sRGB channel as a fraction of full scale, still sRGB-encoded (what OpenGL's
// fixed pipeline and an SVG take).
float srgb_unit(std::uint8_t channel);

// One 8-bit sRGB channel in linear light (IEC 61966-2-1), what a renderer's albedo is.
float srgb_to_linear(std::uint8_t channel);

}  // namespace walk
