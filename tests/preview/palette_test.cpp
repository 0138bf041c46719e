// The class view's colours are the product's one palette (solver/model/palette.h), encoded
// as OpenGL's fixed pipeline takes them: sRGB fractions of full scale, c/255.
#include <catch2/catch.hpp>

#include "preview/palette.h"
#include "solver/model/palette.h"

TEST_CASE("the class view colours every limb of every figure from the one palette") {
  using walk::FigureKind;
  using walk::Material;
  for (FigureKind figure :
       {FigureKind::Monster, FigureKind::Monster2, FigureKind::Snowman, FigureKind::Stick}) {
    for (int m = 0; m < static_cast<int>(Material::Count); ++m) {
      const auto material = static_cast<Material>(m);
      const walk::SrgbColour want = walk::material_colour(figure, material);
      const preview::Rgb got = preview::material_colour(figure, material);
      INFO("figure " << static_cast<int>(figure) << ", material " << m);
      CHECK(got[0] == Approx(want.r / 255.0).margin(1e-6));
      CHECK(got[1] == Approx(want.g / 255.0).margin(1e-6));
      CHECK(got[2] == Approx(want.b / 255.0).margin(1e-6));
    }
  }
  // Right and left legs are told apart on screen (the palette's own test checks how far).
  const preview::Rgb right = preview::material_colour(FigureKind::Stick, Material::LegRight);
  const preview::Rgb left = preview::material_colour(FigureKind::Stick, Material::LegLeft);
  CHECK(right != left);
}
