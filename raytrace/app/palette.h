// Surfaces per figure: each walk::Material of a figure gets a material whose albedo is the
// product's one palette (solver/model/palette.h) in linear light, so a limb has the colour
// it has in the class view and the plots; the ground gets two for its checkerboard.
#pragma once

#include <vector>

#include "raytrace/scene_desc.h"
#include "solver/model/figure.h"
#include "solver/model/shapes.h"

namespace walk::rt {

inline constexpr int kGroundMaterialA = static_cast<int>(Material::Count);
inline constexpr int kGroundMaterialB = kGroundMaterialA + 1;

// The palette's colour of `material` on `figure` as a linear-light albedo.
Color albedo(FigureKind figure, Material material);

// Indexed by walk::Material, then the two ground materials.
std::vector<MaterialDesc> figure_palette(FigureKind figure);

// A copy of a figure's materials faded towards `toward` by `amount` (0: unchanged): the
// strip draws earlier poses fainter.
std::vector<MaterialDesc> faded(const std::vector<MaterialDesc>& figure, const Color& toward,
                                float amount);

}  // namespace walk::rt
