// The handout page: written, with MathML, the examples table and the plot, and a note in
// place of the ray-traced figures when walk-render is missing or fails.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/course/handout.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "solver/model/state_machine.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using walk::testing::read_text;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("the equation notation becomes MathML", "[lessons][handout]") {
  const std::string m = walk::equation_mathml("x₁ = L sin θ₁, J⁺ = V D⁺ Uᵀ, y_hip - 2L");
  CHECK(m.rfind("<math display=\"block\">", 0) == 0);
  CHECK(has(m, "<msub><mi>x</mi><mrow><mn>1</mn></mrow></msub>"));
  CHECK(has(m, "<mi>sin</mi>"));
  CHECK(has(m, "<msub><mi>θ</mi><mrow><mn>1</mn></mrow></msub>"));
  CHECK(has(m, "<msup><mi>J</mi><mrow><mo>+</mo></mrow></msup>"));
  CHECK(has(m, "<msup><mi>U</mi><mrow><mi>T</mi></mrow></msup>"));
  CHECK(has(m, "<msub><mi>y</mi><mrow><mi>hip</mi></mrow></msub>"));
  CHECK(has(m, "<mo>&#x2212;</mo><mn>2</mn><mi>L</mi>"));
}

TEST_CASE("a lesson's handout has its narrative, equations, examples, plot and questions",
          "[lessons][handout]") {
  const walk::Lesson lesson =
      walk::load_lesson((fs::path(WALK_SOURCE_DIR) / "lessons" / "01-monster.toml").string());
  const walk::LessonReport report = walk::check_lesson(lesson);
  const walk::Timeline timeline = walk::solve_walk(lesson.walk);
  const fs::path dir = fs::temp_directory_path() / "walk-handout-test";
  fs::remove_all(dir);

  SECTION("without walk-render: a note instead of figures") {
    const std::string page = walk::write_handout(lesson, report, timeline, dir.string(), "");
    const std::string html = read_text(page);
    CHECK(has(html, "<h1>Lesson 1: The abstraction"));
    CHECK(has(html, "State 1: the monster at rest."));  // the narrative
    CHECK(has(html, "<math display=\"block\">"));       // the equations
    CHECK(has(html, "<code>rest.start.hip.y</code>"));  // the examples table
    CHECK(has(html, "class=\"pass\">passed"));
    CHECK(has(html, "Why can the paper model"));  // the questions
    CHECK(has(html, "walk-render is not installed"));
    CHECK(fs::exists(dir / "angles.svg"));
    CHECK(has(read_text(dir / "angles.svg"), "<svg"));
    CHECK_FALSE(fs::exists(dir / "lift.png"));
  }
  SECTION("a walk-render that fails: a note, no broken images") {
    const std::string page =
        walk::write_handout(lesson, report, timeline, dir.string(), "/bin/false");
    const std::string html = read_text(page);
    CHECK(has(html, "walk-render failed"));
    CHECK_FALSE(has(html, "<img src=\"lift.png\""));
  }
}
