// The handout page: written, with MathML, the examples table and the plot, and a note in
// place of the ray-traced figures when walk-render is missing or fails.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "solver/base/number_text.h"
#include "solver/course/handout.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "solver/io/plot.h"
#include "solver/model/state_machine.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using walk::testing::read_text;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// "" when every tag of `html` that opens is closed, in order (void elements like <img> and
// <meta> have no end tag); otherwise what is wrong first.
std::string unbalanced_tag(const std::string& html) {
  static const std::set<std::string> kVoid = {"area",   "base",  "br",    "col",  "embed",
                                              "hr",     "img",   "input", "link", "meta",
                                              "source", "track", "wbr"};
  std::vector<std::string> open;
  size_t at = 0;
  while ((at = html.find('<', at)) != std::string::npos) {
    const size_t end = html.find('>', at);
    if (end == std::string::npos) return "a tag without > at offset " + std::to_string(at);
    const std::string tag = html.substr(at + 1, end - at - 1);
    at = end + 1;
    if (tag.starts_with('!')) continue;  // <!DOCTYPE html>
    const size_t start = tag.starts_with('/') ? 1 : 0;
    const std::string name = tag.substr(start, tag.find_first_of(" \t\n/>", start) - start);
    if (start == 1) {
      if (open.empty()) return "</" + name + "> closes nothing";
      if (open.back() != name) return "</" + name + "> closes <" + open.back() + ">";
      open.pop_back();
    } else if (kVoid.count(name) == 0 && !tag.ends_with('/')) {
      open.push_back(name);
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> is never closed";
}

// A stand-in for walk-render that writes an empty file where -o says, so the page takes
// the key frames' <img> path without ray tracing.
fs::path fake_walk_render(const fs::path& dir) {
  const fs::path script = dir / "walk-render";
  std::ofstream(script) << "#!/bin/sh\nwhile [ $# -gt 0 ]; do [ \"$1\" = -o ] && : > \"$2\"; "
                           "shift; done\n";
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

}  // namespace

TEST_CASE("a lesson's handout has its narrative, equations, examples, plot and questions",
          "[lessons][handout]") {
  const walk::Lesson lesson =
      walk::load_lesson((fs::path(WALK_SOURCE_DIR) / "lessons" / "01-monster.toml").string());
  const walk::LessonReport report = walk::check_lesson(lesson);
  const walk::Timeline timeline = walk::solve_walk(lesson.walk);
  const fs::path dir =
      fs::temp_directory_path() / ("walk-handout-test-" + std::to_string(getpid()));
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
    // Each answer is folded on screen and written out for print (a closed <details>
    // prints closed: issue 13).
    CHECK(has(html, "<p class=\"print-answer\"><b>Answer.</b> "));
    CHECK(
        has(html, "@media print { details { display: none; } .print-answer { display: block; } }"));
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

TEST_CASE("the tag checker finds what it is for", "[handout]") {
  CHECK(unbalanced_tag("<p>a <b>b</b><img src=\"x\"><br/></p>") == "");
  CHECK(unbalanced_tag("<p><b>x</p>") == "</p> closes <b>");
  CHECK(unbalanced_tag("<div>") == "<div> is never closed");
  CHECK(unbalanced_tag("</i>") == "</i> closes nothing");
  CHECK_FALSE(unbalanced_tag("<p").empty());
}

TEST_CASE("the examples' numbers: decimals in threes, breakable between groups, whole when copied",
          "[lessons][handout]") {
  const walk::Lesson lesson =
      walk::load_lesson((fs::path(WALK_SOURCE_DIR) / "lessons" / "03-step.toml").string());
  const walk::LessonReport report = walk::check_lesson(lesson);
  const fs::path dir =
      fs::temp_directory_path() / ("walk-handout-numbers-test-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string html = read_text(
      walk::write_handout(lesson, report, walk::solve_walk(lesson.walk), dir.string(), ""));
  // Lesson 3's cos 72° = (√5 − 1)/4 = 0.309016994375 (12 digits): three groups after the
  // first three decimals, a break opportunity between each, the gap drawn by CSS.
  CHECK(has(html,
            "<td class=\"num\"><span class=\"g\">0.309</span><wbr><span class=\"g\">016</span>"
            "<wbr><span class=\"g\">994</span><wbr>375 m<br>± 1e-09</td>"));
  CHECK(has(html, "td.num span.g { margin-right: 0.2em; }"));
  // Without the tags, each number is full_number's text, as CSV and JSON write it.
  std::string text;
  bool in_tag = false;
  for (const char c : html) {
    if (c == '<') in_tag = true;
    if (!in_tag) text += c;
    if (c == '>') in_tag = false;
  }
  CHECK(has(text, "0.309016994375 m"));
  for (const walk::ExampleResult& r : report.results) {
    INFO(r.example->id);
    CHECK(has(text, walk::full_number(r.example->expected)));
    if (r.error.empty()) CHECK(has(text, walk::full_number(r.actual)));
  }
  fs::remove_all(dir);
}

TEST_CASE("every lesson's handout is the whole template filled and its tags balanced",
          "[lessons][handout]") {
  const fs::path tmp =
      fs::temp_directory_path() / ("walk-handout-pages-test-" + std::to_string(getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string css = read_text(fs::path(WALK_SOURCE_DIR) / "solver/course/handout.css");
  REQUIRE_FALSE(css.empty());
  const fs::path render = fake_walk_render(tmp);
  for (const fs::path& file : walk::testing::lesson_files()) {
    const walk::Lesson lesson = walk::load_lesson(file.string());
    const walk::LessonReport report = walk::check_lesson(lesson);
    const walk::Timeline timeline = walk::solve_walk(lesson.walk);
    for (const std::string& walk_render : {std::string(), render.string()}) {
      INFO(file.filename().string() << (walk_render.empty() ? ", no walk-render" : ", frames"));
      const fs::path dir = tmp / (file.stem().string() + (walk_render.empty() ? "" : "-frames"));
      const std::string html =
          read_text(walk::write_handout(lesson, report, timeline, dir.string(), walk_render));
      CHECK(html.rfind("<!DOCTYPE html>\n<html lang=\"en\">\n", 0) == 0);  // no comment left
      CHECK_FALSE(has(html, "{{"));
      CHECK_FALSE(has(html, "}}"));
      CHECK(unbalanced_tag(html) == "");
      // The stylesheet compiled in is the source's handout.css.
      CHECK(has(html, "<style>\n" + css + "</style>\n"));
      CHECK(has(html, "<h1>" + lesson.title + "</h1>"));
      CHECK(has(html, "--lesson " + lesson.path + " --handout"));
      // Every lesson, seed or natural, has a rest: its key frame is drawn when walk-render is.
      CHECK(has(html, "<img src=\"rest.png\"") == !walk_render.empty());
      // The plot is walk-solve --plot's, at the handout's size.
      CHECK(read_text(dir / "angles.svg") == walk::to_svg(walk::plot_scene(timeline, 1100, 520)));
    }
  }
  fs::remove_all(tmp);
}
