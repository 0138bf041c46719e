// Filling the handout's page template: placeholders inline and as blocks, comments, and the
// mistakes of a template and its values that must not pass unnoticed.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "solver/course/page_template.h"

using walk::fill_page_template;

TEST_CASE("page template: inline placeholders take their values", "[handout]") {
  CHECK(fill_page_template("<b>{{a}}</b> and {{b}}.", {{"a", "one"}, {"b", "two"}}) ==
        "<b>one</b> and two.");
  // A name may appear twice; a page without placeholders is itself.
  CHECK(fill_page_template("{{x}}{{x}}", {{"x", "ab"}}) == "abab");
  CHECK(fill_page_template("plain\n", {}) == "plain\n");
}

TEST_CASE("page template: one pass, so a value's braces stay as written", "[handout]") {
  CHECK(fill_page_template("[{{a}}]", {{"a", "{{b}}"}}) == "[{{b}}]");
}

TEST_CASE("page template: a placeholder alone on its line is a block", "[handout]") {
  const char* page = "<body>\n{{list}}\n</body>\n";
  CHECK(fill_page_template(page, {{"list", "<p>1</p>\n<p>2</p>\n"}}) ==
        "<body>\n<p>1</p>\n<p>2</p>\n</body>\n");
  // An empty block leaves no blank line.
  CHECK(fill_page_template(page, {{"list", ""}}) == "<body>\n</body>\n");
  // At the very start of the page, too.
  CHECK(fill_page_template("{{head}}\nrest", {{"head", "h\n"}}) == "h\nrest");
  // Not alone on its line: inline, the newline stays.
  CHECK(fill_page_template("x {{v}}\ny", {{"v", "1"}}) == "x 1\ny");
}

TEST_CASE("page template: comments go, with their line when alone on it", "[handout]") {
  CHECK(fill_page_template("{{! about\n   the page }}\n<html>{{! inline }}\n", {}) == "<html>\n");
}

TEST_CASE("page template: mismatches are errors of the program", "[handout]") {
  CHECK_THROWS_AS(fill_page_template("{{a}} {{b}}", {{"a", "1"}}), std::logic_error);
  CHECK_THROWS_AS(fill_page_template("{{a}}", {{"a", "1"}, {"unused", "2"}}), std::logic_error);
  CHECK_THROWS_AS(fill_page_template("text {{a", {{"a", "1"}}), std::logic_error);
  // A block whose value does not end its line would glue it to the next one.
  CHECK_THROWS_AS(fill_page_template("{{a}}\nnext", {{"a", "no newline"}}), std::logic_error);
  CHECK_THROWS_WITH(fill_page_template("{{title}}", {}), Catch::Contains("no value for {{title}}"));
}
