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

TEST_CASE("mathml: a matrix is its brackets and commas", "[mathml]") {
  CHECK(walk::equation_mathml("[[2L, 0], [0, L]]") ==
        math("<mo>[</mo><mo>[</mo><mn>2</mn><mi>L</mi><mo>,</mo><mn>0</mn><mo>]</mo><mo>,</mo>"
             "<mo>[</mo><mn>0</mn><mo>,</mo><mi>L</mi><mo>]</mo><mo>]</mo>"));
  // A transposed vector: ᵀ scripts the closing parenthesis.
  CHECK(walk::equation_mathml("(δx, δy)ᵀ") ==
        math("<mo>(</mo><mi>δ</mi><mi>x</mi><mo>,</mo><mi>δ</mi><mi>y</mi>"
             "<msup><mo>)</mo><mrow><mi>T</mi></mrow></msup>"));
}

TEST_CASE("mathml: < > & and quotes are escaped", "[mathml]") {
  CHECK(walk::equation_mathml("a < b & c > d") ==
        math("<mi>a</mi><mo>&lt;</mo><mi>b</mi><mo>&amp;</mo><mi>c</mi><mo>&gt;</mo><mi>d</mi>"));
  CHECK(walk::equation_mathml("\"q\"") == math("<mo>&quot;</mo><mi>q</mi><mo>&quot;</mo>"));
}
