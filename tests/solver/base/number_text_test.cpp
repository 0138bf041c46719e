// full_number and the rounding helpers against printf, the format they promise.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "solver/base/number_text.h"

namespace walk {
namespace {

std::string printf_text(const char* format, double value) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

TEST_CASE("full_number writes %.12g, with -0 as 0") {
  CHECK(full_number(0.0) == "0");
  CHECK(full_number(-0.0) == "0");
  CHECK(full_number(72.0) == "72");
  CHECK(full_number(1e-5) == "1e-05");
  CHECK(full_number(-2.5e300) == "-2.5e+300");
  CHECK(full_number(1.0 / 3.0) == "0.333333333333");
  CHECK(full_number(std::numeric_limits<double>::infinity()) == "inf");
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-320, 305);
  for (int k = 0; k < 20000; ++k) {
    const double x = mantissa(random) * std::pow(10.0, exponent(random));
    REQUIRE(full_number(x) == (x == 0.0 ? "0" : printf_text("%.12g", x)));
  }
}

TEST_CASE("rounded_to_digits is the value %g writes") {
  CHECK(rounded_to_digits(0.1234567891234, 9) == 0.123456789);
  CHECK(rounded_to_digits(2.5, 1) == 2.0);  // ties to even, as printf rounds
  CHECK(std::signbit(rounded_to_digits(-0.0, 9)));
  CHECK(rounded_to_full_number(-0.0) == 0.0);
  CHECK(!std::signbit(rounded_to_full_number(-0.0)));
  CHECK(rounded_to_full_number(1.0 / 3.0) == 0.333333333333);
  CHECK(rounded_to_decimals(120.004, 2) == 120.0);
  CHECK(rounded_to_decimals(-3.14159, 2) == -3.14);
  CHECK(std::isinf(rounded_to_digits(std::numeric_limits<double>::infinity(), 9)));
}

}  // namespace
}  // namespace walk
