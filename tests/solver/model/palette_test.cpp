// The one palette: the sRGB transfer curve against its definition's numbers, every
// material of every figure coloured and told apart, and the right and left limbs apart
// also for readers without red or green cones (Viénot, Brettel & Mollon 1999).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "solver/model/palette.h"

namespace walk {
namespace {

using Linear = std::array<double, 3>;

Linear linear(SrgbColour c) {
  return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
}

// Viénot et al.'s dichromat simulation in linear RGB: long and medium cone responses
// collapse onto one axis.
Linear simulate(const std::array<std::array<double, 3>, 3>& m, const Linear& c) {
  Linear out{};
  for (int i = 0; i < 3; ++i) out[i] = m[i][0] * c[0] + m[i][1] * c[1] + m[i][2] * c[2];
  return out;
}
constexpr std::array<std::array<double, 3>, 3> kProtan = {
    {{0.11238, 0.88762, 0.0}, {0.11238, 0.88762, 0.0}, {0.00401, -0.00401, 1.0}}};
constexpr std::array<std::array<double, 3>, 3> kDeutan = {
    {{0.29275, 0.70725, 0.0}, {0.29275, 0.70725, 0.0}, {-0.02234, 0.02234, 1.0}}};

double distance(const Linear& a, const Linear& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

constexpr std::array<FigureKind, 4> kFigures = {FigureKind::Monster, FigureKind::Monster2,
                                                FigureKind::Snowman, FigureKind::Stick};

}  // namespace

TEST_CASE("srgb_to_linear follows IEC 61966-2-1", "[palette]") {
  REQUIRE(srgb_to_linear(0) == 0.0f);
  REQUIRE(srgb_to_linear(255) == Approx(1.0f));
  // Below the knee (0.04045) the curve is linear: 10/255 / 12.92.
  REQUIRE(srgb_to_linear(10) == Approx(10.0 / 255.0 / 12.92));
  // Mid grey: ((128/255 + 0.055) / 1.055)^2.4 = 0.2158.
  REQUIRE(srgb_to_linear(128) == Approx(0.2158).epsilon(1e-3));
  for (int c = 1; c < 256; ++c) {
    REQUIRE(srgb_to_linear(static_cast<std::uint8_t>(c)) >
            srgb_to_linear(static_cast<std::uint8_t>(c - 1)));
  }
  REQUIRE(srgb_unit(255) == 1.0f);
  REQUIRE(srgb_unit(51) == Approx(0.2f));
}

TEST_CASE("every material of every figure has its own colour", "[palette]") {
  for (FigureKind figure : kFigures) {
    INFO(figure_name(figure));
    for (int a = 0; a < static_cast<int>(Material::Count); ++a) {
      const SrgbColour ca = material_colour(figure, static_cast<Material>(a));
      REQUIRE(!(ca == SrgbColour{0xff, 0x00, 0xff}));  // the fallback for no material
      for (int b = a + 1; b < static_cast<int>(Material::Count); ++b) {
        INFO(material_name(static_cast<Material>(a))
             << " and " << material_name(static_cast<Material>(b)));
        REQUIRE(!(ca == material_colour(figure, static_cast<Material>(b))));
      }
    }
  }
  // The body tells the figures apart; a limb is the same colour on every figure.
  for (size_t i = 0; i < kFigures.size(); ++i) {
    for (size_t j = i + 1; j < kFigures.size(); ++j) {
      REQUIRE(!(material_colour(kFigures[i], Material::Body) ==
                material_colour(kFigures[j], Material::Body)));
      REQUIRE(material_colour(kFigures[i], Material::LegRight) ==
              material_colour(kFigures[j], Material::LegRight));
    }
  }
  REQUIRE(material_colour(FigureKind::Stick, Material::LegRight).hex() == 0xd55e00);
}

TEST_CASE("the right and left limbs stay apart for protan and deutan readers", "[palette]") {
  for (auto [right, left] : {std::pair{Material::LegRight, Material::LegLeft},
                             std::pair{Material::ArmRight, Material::ArmLeft}}) {
    const Linear r = linear(material_colour(FigureKind::Stick, right));
    const Linear l = linear(material_colour(FigureKind::Stick, left));
    INFO(material_name(right));
    REQUIRE(distance(r, l) > 0.4);
    REQUIRE(distance(simulate(kProtan, r), simulate(kProtan, l)) > 0.3);
    REQUIRE(distance(simulate(kDeutan, r), simulate(kDeutan, l)) > 0.3);
  }
  // The check can fail: pure red and green, the classic confusion, come out close.
  const Linear red{0.8, 0.1, 0.05}, green{0.1, 0.45, 0.05};
  REQUIRE(distance(simulate(kDeutan, red), simulate(kDeutan, green)) < 0.3);
}

}  // namespace walk
