#include "preview/palette.h"

#include "solver/model/palette.h"

namespace preview {

Rgb material_colour(walk::FigureKind figure, walk::Material material) {
  const walk::SrgbColour c = walk::material_colour(figure, material);
  return {walk::srgb_unit(c.r), walk::srgb_unit(c.g), walk::srgb_unit(c.b)};
}

}  // namespace preview
