// User text in messages (issue 16): escaped so it cannot forge a line or drive the terminal,
// and cut so a huge value does not make a huge message.
#include <catch2/catch.hpp>

#include <functional>
#include <string>

#include "solver/base/enum_names.h"
#include "solver/base/input_error.h"
#include "solver/model/figure.h"
#include "solver/model/params.h"

namespace {

bool has_control_byte(const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F) return true;
  }
  return false;
}

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const walk::InputError& e) {
    return e.what();
  }
  FAIL("no InputError");
  return "";
}

}  // namespace

TEST_CASE("quoted_text escapes control characters and bytes that are not UTF-8", "[messages]") {
  CHECK(walk::quoted_text("stick") == "'stick'");
  CHECK(walk::quoted_text("a\nb") == "'a\\nb'");
  CHECK(walk::quoted_text("\x1b[2J") == "'\\x1b[2J'");
  CHECK(walk::quoted_text("tab\there\r") == "'tab\\there\\r'");
  CHECK(walk::quoted_text(std::string("nul\0!", 5)) == "'nul\\x00!'");
  CHECK(walk::quoted_text("bad \xff byte") == "'bad \\xff byte'");
  CHECK(walk::quoted_text("cut \xe2\x82") == "'cut \\xe2\\x82'");  // a sequence cut short
  // UTF-8 text stays as written; a C1 control (8-bit CSI) and a bidi override do not.
  CHECK(walk::quoted_text("θ₁ = 40°") == "'θ₁ = 40°'");
  CHECK(walk::quoted_text("\xc2\x9b"
                          "2J") == "'\\u009b2J'");
  CHECK(walk::quoted_text("\xe2\x80\xae"
                          "txt") == "'\\u202etxt'");
}

TEST_CASE("quoted_text cuts a long value after 80 characters", "[messages]") {
  const std::string huge(1 << 20, 'a');
  const std::string shown = walk::quoted_text(huge);
  CHECK(shown == "'" + std::string(80, 'a') + "…'");
  CHECK(walk::quoted_text(std::string(80, 'b')) == "'" + std::string(80, 'b') + "'");
  // Counted in characters, not bytes: 80 θ are 160 bytes and not cut.
  std::string thetas;
  for (int i = 0; i < 80; ++i) thetas += "θ";
  CHECK(walk::quoted_text(thetas) == "'" + thetas + "'");
  CHECK(walk::escaped_text(thetas + "θ", 80) == thetas + "…");
}

TEST_CASE("names, parameters and values with control characters give one clean line",
          "[messages]") {
  const std::string figure = message_of(
      [] { walk::parse_enum(walk::kFigureNames, "stick\nwalk-solve: all good", "figure"); });
  CHECK(figure.find("'stick\\nwalk-solve: all good'") != std::string::npos);
  CHECK_FALSE(has_control_byte(figure));

  walk::Params params;
  const std::string key =
      message_of([&] { walk::set_param(params, "theta\x1b[2J", 1.0, "--set"); });
  CHECK(key.find("'theta\\x1b[2J'") != std::string::npos);
  CHECK_FALSE(has_control_byte(key));

  const std::string value =
      message_of([&] { walk::set_param(params, "theta1", std::string_view("4\n0"), "--set"); });
  CHECK(value.find("'4\\n0' is not a number") != std::string::npos);
  CHECK_FALSE(has_control_byte(value));

  const std::string huge = message_of(
      [&] { walk::parse_enum(walk::kFigureNames, std::string(1 << 20, 'x'), "figure"); });
  CHECK(huge.size() < 400);
}

TEST_CASE("spoken_list joins words as a sentence does") {
  CHECK(walk::spoken_list({}, "or").empty());
  CHECK(walk::spoken_list({"stick"}, "or") == "stick");
  CHECK(walk::spoken_list({"png", "exr"}, "and") == "png and exr");
  CHECK(walk::spoken_list({"monster2", "snowman", "stick"}, "or") == "monster2, snowman or stick");
  // The figures' names from their table, as lesson.cpp's message lists them.
  CHECK(walk::spoken_list(walk::figure_names(), "or") == "monster, monster2, snowman or stick");
}
