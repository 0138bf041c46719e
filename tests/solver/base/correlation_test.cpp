// Pearson's correlation (correlation.h) of curves whose correlation is known.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "solver/base/correlation.h"

namespace walk {

TEST_CASE("correlation: 1 for a scaled and shifted copy, −1 mirrored, 0 square or flat") {
  std::vector<double> a, scaled, mirrored, square, flat;
  for (int k = 0; k < 100; ++k) {
    const double u = 2 * 3.141592653589793 * k / 100;
    a.push_back(std::sin(u));
    scaled.push_back(3 * std::sin(u) + 7);
    mirrored.push_back(-0.5 * std::sin(u));
    square.push_back(std::cos(u));  // orthogonal over whole periods
    flat.push_back(2.0);
  }
  CHECK(correlation(a, scaled) == Approx(1.0));
  CHECK(correlation(a, mirrored) == Approx(-1.0));
  CHECK(correlation(a, square) == Approx(0.0).margin(1e-12));
  CHECK(correlation(a, flat) == 0.0);
}

}  // namespace walk
