// dump_json: the layout rules on small documents written out by hand, and numbers that read
// back as the values they were (nlohmann parses them) in the form printf's %g gives them.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "solver/base/number_text.h"
#include "solver/io/json_layout.h"

namespace walk {
namespace {

using nlohmann::ordered_json;

TEST_CASE("one-line containers separate items with \", \", keys in the order added") {
  const ordered_json doc = {{"z", 1}, {"a", "b"}, {"v", {1, 2.5, true}}, {"n", nullptr}};
  CHECK(dump_json(doc, {}) == R"({"z": 1, "a": "b", "v": [1, 2.5, true], "n": null})");
  JsonLayout tight;
  tight.tight_arrays = true;
  CHECK(dump_json(doc, tight) == R"({"z": 1, "a": "b", "v": [1,2.5,true], "n": null})");
  CHECK(dump_json(ordered_json::object(), {}) == "{}");
  CHECK(dump_json(ordered_json::array(), {}) == "[]");
}

TEST_CASE("broken containers put a member a line, two spaces in from where they open") {
  const ordered_json doc = {
      {"list", {{{"x", 1}}, {{"x", 2}}}}, {"empty", ordered_json::array()}, {"o", {{"k", 3}}}};
  const JsonLayout layout{{"", "/list", "/empty"}, {}, false};
  CHECK(dump_json(doc, layout) ==
        "{\n"
        "  \"list\": [\n"
        "    {\"x\": 1},\n"
        "    {\"x\": 2}\n"
        "  ],\n"
        "  \"empty\": [],\n"
        "  \"o\": {\"k\": 3}\n"
        "}");
  // A broken container inside a one-line one indents from the line it opens on.
  const ordered_json nested = {{"a", {{"b", 1}, {"c", {1, 2}}}}};
  CHECK(dump_json(nested, {{"", "/a/c"}, {}, false}) ==
        "{\n"
        "  \"a\": {\"b\": 1, \"c\": [\n"
        "    1,\n"
        "    2\n"
        "  ]}\n"
        "}");
}

TEST_CASE("wrapped members start a line one column in from their object's brace") {
  const ordered_json doc = {{"rows", {{{"i", 0}, {"more", {{"x", 1}}}}}}};
  const JsonLayout layout{{"", "/rows"}, {"/rows/*/more"}, false};
  CHECK(dump_json(doc, layout) ==
        "{\n"
        "  \"rows\": [\n"
        "    {\"i\": 0,\n"
        "     \"more\": {\"x\": 1}}\n"
        "  ]\n"
        "}");
}

TEST_CASE("a member appended at its place reads as the whole document writes it there") {
  // to_json writes a walk's frames one at a time this way (the whole document as one value
  // was 1.8 GB at the frame cap).
  const ordered_json row = {{"i", 7}, {"more", {{"x", 1.5}, {"y", {1, 2}}}}};
  const ordered_json doc = {{"rows", {row, row}}};
  const JsonLayout layout{{"", "/rows"}, {"/rows/*/more"}, true};
  std::string text = "{\n  \"rows\": [\n    ";
  append_json_at(text, row, layout, "/rows/*", 4);
  text += ",\n    ";
  append_json_at(text, row, layout, "/rows/*", 4);
  text += "\n  ]\n}";
  CHECK(text == dump_json(doc, layout));
  // The wrapped member lines up one column in from its own row's brace, not the document's.
  CHECK(text.find("\n     \"more\": {\"x\": 1.5, \"y\": [1,2]}}") != std::string::npos);
}

TEST_CASE("strings are escaped, UTF-8 kept, a malformed byte replaced") {
  CHECK(dump_json({"a\"b\\c\n\x01"}, {}) == R"(["a\"b\\c\n\u0001"])");
  CHECK(dump_json({"θ₁ = 40°"}, {}) == "[\"θ₁ = 40°\"]");
  CHECK(dump_json({"x\xFFy"}, {}) == "[\"x\xEF\xBF\xBDy\"]");
}

TEST_CASE("doubles are written shortest, as %g would, non-finite ones as null") {
  auto text = [](double x) { return dump_json(ordered_json(x), {}); };
  CHECK(text(2.0) == "2");
  CHECK(text(-0.0) == "-0");
  CHECK(text(0.86) == "0.86");
  CHECK(text(1e-5) == "1e-05");
  CHECK(text(1e-8) == "1e-08");
  CHECK(text(1e300) == "1e+300");
  CHECK(text(std::numeric_limits<double>::infinity()) == "null");
  CHECK(text(std::nan("")) == "null");
  // nlohmann's own dump() is not always shortest; this double is one it writes in 17 digits.
  CHECK(text(2.16023447713e-14) == "2.16023447713e-14");
}

TEST_CASE("a value rounded to %.9g's digits is written as %.9g writes it, -0 included") {
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-40, 8);
  char expected[64];
  for (int k = 0; k < 100000; ++k) {
    const double x = k == 0 ? -0.0 : mantissa(random) * std::pow(10.0, exponent(random));
    if (std::abs(x) >= 1e9) continue;
    std::snprintf(expected, sizeof expected, "%.9g", x);
    REQUIRE(dump_json(ordered_json(rounded_to_digits(x, 9)), {}) == expected);
  }
}

TEST_CASE("a value rounded to full_number's digits is written as full_number writes it") {
  // Below 1e12 in magnitude, where %.12g has no exponent for integers.
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 11);
  for (int k = 0; k < 100000; ++k) {
    const double x = mantissa(random) * std::pow(10.0, exponent(random));
    if (std::abs(x) >= 1e12) continue;
    const std::string written = dump_json(ordered_json(rounded_to_full_number(x)), {});
    REQUIRE(written == full_number(x));
    REQUIRE(ordered_json::parse(written).get<double>() == rounded_to_full_number(x));
  }
}

}  // namespace
}  // namespace walk
