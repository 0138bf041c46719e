// The renderer's materials take their colours from the one palette (solver/model/palette.h)
// in linear light, and keep their kinds: metal joints, plastic limbs, diffuse ground.
#include <catch2/catch.hpp>

#include "raytrace/app/palette.h"
#include "solver/model/palette.h"

namespace walk::rt {

TEST_CASE("figure_palette's albedos are the palette's sRGB colours in linear light", "[palette]") {
  for (FigureKind figure :
       {FigureKind::Monster, FigureKind::Monster2, FigureKind::Snowman, FigureKind::Stick}) {
    const std::vector<MaterialDesc> materials = figure_palette(figure);
    REQUIRE(materials.size() == static_cast<size_t>(Material::Count) + 2);
    for (int i = 0; i < static_cast<int>(Material::Count); ++i) {
      const auto material = static_cast<Material>(i);
      const SrgbColour srgb = material_colour(figure, material);
      const Color albedo = materials[static_cast<size_t>(i)].color;
      INFO(figure_name(figure) << " " << material_name(material));
      REQUIRE(albedo.r == Approx(srgb_to_linear(srgb.r)));
      REQUIRE(albedo.g == Approx(srgb_to_linear(srgb.g)));
      REQUIRE(albedo.b == Approx(srgb_to_linear(srgb.b)));
      REQUIRE(materials[static_cast<size_t>(i)].kind ==
              (material == Material::Joint ? BsdfKind::Metal : BsdfKind::Plastic));
    }
    REQUIRE(materials[kGroundMaterialA].kind == BsdfKind::Diffuse);
  }
  // The right leg, worked by hand: #d55e00 is (213, 94, 0); 94/255 = 0.3686 is above the
  // knee, ((0.3686 + 0.055) / 1.055)^2.4 = 0.1119; 213/255 gives 0.6654.
  const Color right =
      figure_palette(FigureKind::Stick)[static_cast<size_t>(Material::LegRight)].color;
  REQUIRE(right.r == Approx(0.6654).epsilon(1e-3));
  REQUIRE(right.g == Approx(0.1119).epsilon(1e-3));
  REQUIRE(right.b == 0.0f);
}

}  // namespace walk::rt
