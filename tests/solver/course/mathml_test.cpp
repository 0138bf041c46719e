// The lessons' equation notation as MathML: each expectation is the notation's rule
// (mathml.h) applied by hand to a short input.
#include <catch2/catch.hpp>

#include <string>

#include "solver/course/mathml.h"

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The <mrow> of the block equation, as the conversion writes it around every equation.
std::string math(const std::string& row) {
  return "<math display=\"block\"><mrow>" + row + "</mrow></math>";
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

TEST_CASE("mathml: an empty equation is an empty row", "[mathml]") {
  CHECK(walk::equation_mathml("") == math(""));
  CHECK(walk::equation_mathml("  \t\n") == math(""));
}

TEST_CASE("mathml: subscripts", "[mathml]") {
  SECTION("a Unicode subscript digit") {
    CHECK(walk::equation_mathml("x₂") == math("<msub><mi>x</mi><mrow><mn>2</mn></mrow></msub>"));
  }
  SECTION("a run of subscript digits is one script, a digit each") {
    CHECK(walk::equation_mathml("a₁₀") ==
          math("<msub><mi>a</mi><mrow><mn>1</mn><mn>0</mn></mrow></msub>"));
  }
  SECTION("a_word and a_number") {
    CHECK(walk::equation_mathml("r_head") ==
          math("<msub><mi>r</mi><mrow><mi>head</mi></mrow></msub>"));
    CHECK(walk::equation_mathml("c_12") == math("<msub><mi>c</mi><mrow><mn>12</mn></mrow></msub>"));
  }
  SECTION("a subscript with nothing before it scripts an empty row") {
    CHECK(walk::equation_mathml("₃") == math("<msub><mrow></mrow><mrow><mn>3</mn></mrow></msub>"));
  }
}

TEST_CASE("mathml: superscripts", "[mathml]") {
  SECTION("squares and cubes") {
    CHECK(walk::equation_mathml("t² + t³") ==
          math("<msup><mi>t</mi><mrow><mn>2</mn></mrow></msup><mo>+</mo>"
               "<msup><mi>t</mi><mrow><mn>3</mn></mrow></msup>"));
  }
  SECTION("the inverse: a minus sign and a one in one script") {
    CHECK(walk::equation_mathml("J⁻¹") ==
          math("<msup><mi>J</mi><mrow><mo>&#x2212;</mo><mn>1</mn></mrow></msup>"));
  }
  SECTION("a^b") {
    CHECK(walk::equation_mathml("e^2") == math("<msup><mi>e</mi><mrow><mn>2</mn></mrow></msup>"));
  }
  SECTION("a sub- then a superscript nest, the subscripted name as the base") {
    CHECK(walk::equation_mathml("c₂t²") == math("<msub><mi>c</mi><mrow><mn>2</mn></mrow></msub>"
                                                "<msup><mi>t</mi><mrow><mn>2</mn></mrow></msup>"));
    CHECK(walk::equation_mathml("x₁²") ==
          math("<msup><msub><mi>x</mi><mrow><mn>1</mn></mrow></msub><mrow><mn>2</mn></mrow>"
               "</msup>"));
  }
}

TEST_CASE("mathml: Greek letters are names, one a letter", "[mathml]") {
  CHECK(walk::equation_mathml("α + β") == math("<mi>α</mi><mo>+</mo><mi>β</mi>"));
  // δθ is the product of δ and θ, as the seed writes an increment.
  CHECK(walk::equation_mathml("δθ") == math("<mi>δ</mi><mi>θ</mi>"));
  CHECK(walk::equation_mathml("Ω ω") == math("<mi>Ω</mi><mi>ω</mi>"));
}

TEST_CASE("mathml: Latin names, functions and numbers", "[mathml]") {
  // Short runs are products of one-letter variables; functions and long words stay whole.
  CHECK(walk::equation_mathml("dx") == math("<mi>d</mi><mi>x</mi>"));
  CHECK(walk::equation_mathml("sin θ") == math("<mi>sin</mi><mi>θ</mi>"));
  CHECK(walk::equation_mathml("ln L") == math("<mi>ln</mi><mi>L</mi>"));
  CHECK(walk::equation_mathml("neck") == math("<mi>neck</mi>"));
  CHECK(walk::equation_mathml("0.25 L") == math("<mn>0.25</mn><mi>L</mi>"));
  CHECK(walk::equation_mathml("90°") == math("<mn>90</mn><mo>°</mo>"));
}

TEST_CASE("mathml: minus signs", "[mathml]") {
  // ASCII '-' is typeset as the minus sign; a minus sign written as U+2212 stays itself.
  CHECK(walk::equation_mathml("a - b") == math("<mi>a</mi><mo>&#x2212;</mo><mi>b</mi>"));
  CHECK(walk::equation_mathml("a − b") == math("<mi>a</mi><mo>−</mo><mi>b</mi>"));
}

TEST_CASE("mathml: a fraction is written inline, as the lesson writes it", "[mathml]") {
  CHECK(walk::equation_mathml("(x₂ − x₁)/N") ==
        math("<mo>(</mo><msub><mi>x</mi><mrow><mn>2</mn></mrow></msub><mo>−</mo>"
             "<msub><mi>x</mi><mrow><mn>1</mn></mrow></msub><mo>)</mo><mo>/</mo><mi>N</mi>"));
}

TEST_CASE("mathml: a list of rows is a bracketed matrix, not a nested list", "[mathml]") {
  // Issue 13: J printed as [[2L, −L], [0, 0]], brackets and commas.
  CHECK(walk::equation_mathml("[[2L, 0], [0, L]]") ==
        math("<mrow><mo>[</mo><mtable><mtr><mtd><mn>2</mn><mi>L</mi></mtd><mtd><mn>0</mn></mtd>"
             "</mtr><mtr><mtd><mn>0</mn></mtd><mtd><mi>L</mi></mtd></mtr></mtable><mo>]</mo>"
             "</mrow>"));
  // Not a matrix: rows of different lengths, or an index, stay as written.
  CHECK(walk::equation_mathml("[[a], [b, c]]").find("<mtable>") == std::string::npos);
  CHECK(walk::equation_mathml("J[1][0]").find("<mtable>") == std::string::npos);
}

TEST_CASE("mathml: a script after a closing bracket scripts the whole group", "[mathml]") {
  // Issue 13: "(δx, δy)ᵀ" had ᵀ on the ")" alone, so a tall "(" and a small ")" printed.
  CHECK(walk::equation_mathml("(δx, δy)ᵀ") ==
        math("<msup><mrow><mo>(</mo><mi>δ</mi><mi>x</mi><mo>,</mo><mi>δ</mi><mi>y</mi>"
             "<mo>)</mo></mrow><mrow><mi>T</mi></mrow></msup>"));
  CHECK(walk::equation_mathml("a(b)² + c") ==
        math("<mi>a</mi><msup><mrow><mo>(</mo><mi>b</mi><mo>)</mo></mrow><mrow><mn>2</mn></mrow>"
             "</msup><mo>+</mo><mi>c</mi>"));
  // Nested: the outer group is the base, the inner one stays inside it.
  const std::string nested = walk::equation_mathml("((a)ᵀ b)ᵀ");
  CHECK(nested.rfind("<math display=\"block\"><mrow><msup><mrow><mo>(</mo><msup><mrow><mo>(</mo>",
                     0) == 0);
}

TEST_CASE("mathml: a long equation is broken into lines at commas, then at + and −", "[mathml]") {
  // Eq. (9) ran past the printed page's right margin.
  const std::string eq9 = walk::equation_mathml(
      "x = 2L cos α + L sin(θ − (90° − α)) + L sin(θ − (90° − α) − ζ), "
      "y = 2L sin α − L cos(θ − (90° − α)) − L cos(θ − (90° − α) − ζ)");
  CHECK(eq9.find("<mtable class=\"lines\">") != std::string::npos);
  size_t rows = 0;
  for (size_t at = eq9.find("<mtr>"); at != std::string::npos; at = eq9.find("<mtr>", at + 1)) {
    ++rows;
  }
  CHECK(rows == 4);  // x = … + …, then + …; y = … − …, then − …
  // Never inside brackets: every line's brackets balance.
  for (size_t at = eq9.find("<mtd>"); at != std::string::npos; at = eq9.find("<mtd>", at + 1)) {
    const std::string line = eq9.substr(at, eq9.find("</mtd>", at) - at);
    size_t open = 0, close = 0;
    for (size_t k = line.find("<mo>(</mo>"); k != std::string::npos;
         k = line.find("<mo>(</mo>", k + 1)) {
      ++open;
    }
    for (size_t k = line.find("<mo>)</mo>"); k != std::string::npos;
         k = line.find("<mo>)</mo>", k + 1)) {
      ++close;
    }
    INFO(line);
    CHECK(open == close);
  }
  // A short one stays one row.
  CHECK(walk::equation_mathml("x = L sin θ + L sin(θ − ζ)").find("<mtable") == std::string::npos);
}

TEST_CASE("mathml: < > & and quotes are escaped", "[mathml]") {
  CHECK(walk::equation_mathml("a < b & c > d") ==
        math("<mi>a</mi><mo>&lt;</mo><mi>b</mi><mo>&amp;</mo><mi>c</mi><mo>&gt;</mo><mi>d</mi>"));
  CHECK(walk::equation_mathml("\"q\"") == math("<mo>&quot;</mo><mi>q</mi><mo>&quot;</mo>"));
}
