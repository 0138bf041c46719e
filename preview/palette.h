// The colours of the class view (no GL here: the drawing in preview/gl/ uses them): the figure's
// from the product's one palette (solver/model/palette.h: one body colour a figure, the right side
// warm, the left side cool), and the screen's own colours.
#pragma once

#include <array>

#include "solver/model/figure.h"
#include "solver/model/shapes.h"

namespace preview {

using Rgb = std::array<float, 3>;

// walk::material_colour as OpenGL takes it (sRGB-encoded fractions of full scale).
Rgb material_colour(walk::FigureKind figure, walk::Material material);

namespace colours {
inline constexpr Rgb kSkyTop{0.10f, 0.12f, 0.16f};
inline constexpr Rgb kSkyBottom{0.24f, 0.27f, 0.32f};
inline constexpr Rgb kGround{0.62f, 0.64f, 0.60f};
inline constexpr Rgb kGridMinor{0.52f, 0.54f, 0.50f};
inline constexpr Rgb kGridMajor{0.36f, 0.38f, 0.35f};
inline constexpr Rgb kText{0.96f, 0.96f, 0.94f};
inline constexpr Rgb kTextDim{0.72f, 0.78f, 0.84f};
inline constexpr Rgb kHeading{1.00f, 0.84f, 0.30f};
inline constexpr Rgb kNotice{1.00f, 0.62f, 0.30f};
inline constexpr Rgb kTarget{1.00f, 0.90f, 0.10f};
inline constexpr Rgb kTrail{0.20f, 0.95f, 0.95f};
inline constexpr Rgb kKneeRange{0.55f, 1.00f, 0.45f};
inline constexpr Rgb kAlpha{1.00f, 0.55f, 0.95f};
}  // namespace colours

}  // namespace preview
