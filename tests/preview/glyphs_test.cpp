// Every character the class view is asked to draw is in its font atlas (issue 13: lesson 5's
// "M⁺ = V D⁺ Uᵀ" drew "U?").
#include <catch2/catch.hpp>

#include <string>

#include "preview/glyphs.h"
#include "preview/hud_text.h"
#include "preview/keys.h"
#include "solver/io/utf8.h"
#include "solver/model/state_machine.h"
#include "tests/support/text_file.h"

namespace {

std::string utf8_of(const std::u32string& text) {
  std::string out;
  for (char32_t c : text) out += walk::encode_utf8(c);
  return out;
}

}  // namespace

TEST_CASE("every character of every lesson file is drawable", "[glyphs]") {
  const auto files = walk::testing::lesson_files();
  REQUIRE(files.size() >= 8);
  for (const auto& file : files) {
    INFO(file.string());
    CHECK(utf8_of(preview::undrawable(walk::testing::read_text(file))).empty());
  }
}

TEST_CASE("every HUD line of every figure's walk and every key's help is drawable", "[glyphs]") {
  for (walk::FigureKind figure : {walk::FigureKind::Monster, walk::FigureKind::Monster2,
                                  walk::FigureKind::Snowman, walk::FigureKind::Stick}) {
    walk::WalkSpec spec;
    spec.figure = figure;
    spec.params = walk::default_params(figure);
    spec.steps = 2;
    const walk::Timeline tl = walk::solve_walk(spec);
    for (const walk::Frame& f : tl.frames) {
      for (const preview::HudLine& line : preview::hud_lines(tl, f)) {
        INFO(line.text);
        CHECK(utf8_of(preview::undrawable(line.text)).empty());
      }
    }
  }
  for (const preview::KeyBinding& key : preview::key_bindings()) {
    CHECK(utf8_of(preview::undrawable(key.label)).empty());
    CHECK(utf8_of(preview::undrawable(key.help)).empty());
  }
}

TEST_CASE("undrawable names what is missing, each once", "[glyphs]") {
  // ᵀ is drawable now; a CJK character and an emoji are not.
  CHECK(preview::undrawable("M⁺ = V D⁺ Uᵀ").empty());
  CHECK(utf8_of(preview::undrawable("a\u6c34b\u6c34\U0001F600")) == "\u6c34\U0001F600");
}
