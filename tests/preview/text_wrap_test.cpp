// Text the class must read whole (issue 13: lesson 3's State 3 ended in "…" and a refusal
// was cut at four lines): wrapping keeps every character, scrolling reaches every line.
#include <catch2/catch.hpp>

#include <string>

#include "preview/text_wrap.h"
#include "solver/base/utf8.h"

using namespace preview;

namespace {
// One unit a code point, as a monospaced font measures.
const Measure kColumns = [](std::string_view t) { return double(walk::code_point_count(t)); };

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : " ") + line;
  return out;
}
}  // namespace

TEST_CASE("wrapped lines fit the width and keep every word in order", "[wrap]") {
  const std::string text = "the stance leg and the body fall forward together, as one rigid body";
  const auto lines = wrap_words(text, 12, kColumns);
  CHECK(lines.size() == 7);
  for (const std::string& line : lines) CHECK(kColumns(line) <= 12);
  CHECK(joined(lines) == text);
  CHECK(lines.front() == "the stance");
}

TEST_CASE("a word wider than the line is split, never dropped or cut with an ellipsis", "[wrap]") {
  const std::string word = "θθθθθθθθθθ";  // 10 code points, 20 bytes
  const auto lines = wrap_words("a " + word + " b", 4, kColumns);
  REQUIRE(lines.size() == 4);
  CHECK(lines[0] == "a");
  CHECK(lines[1] == "θθθθ");
  CHECK(lines[2] == "θθθθ");
  CHECK(lines[3] == "θθ b");
}

TEST_CASE("a line break in the text starts a new line", "[wrap]") {
  CHECK(wrap_words("one two\nthree", 40, kColumns) == std::vector<std::string>{"one two", "three"});
}

TEST_CASE("the scroll window stops at both ends and says what is out of view", "[wrap]") {
  const ScrollWindow top = scroll_window(17, 5, -3);
  CHECK(top.first == 0);
  CHECK_FALSE(top.more_above());
  CHECK(top.more_below());
  const ScrollWindow end = scroll_window(17, 5, 100);
  CHECK(end.first == 12);  // the last 5 of 17 lines
  CHECK(end.shown == 5);
  CHECK(end.more_above());
  CHECK_FALSE(end.more_below());
  const ScrollWindow all = scroll_window(3, 5, 2);
  CHECK(all.first == 0);
  CHECK(all.shown == 3);
  CHECK_FALSE(all.more_below());
}
