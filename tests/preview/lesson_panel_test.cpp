// The lesson panel's words are the lesson file's, for every state a walk can show: the
// natural gait's double and single support too (lesson 9 has them; the panel read only the
// seed's four states, indexed past its arrays in the others, and the class view crashed).
#include <catch2/catch.hpp>

#include <string>

#include <toml++/toml.h>

#include "preview/lesson_panel.h"
#include "solver/model/timeline.h"
#include "tests/support/text_file.h"

using preview::LessonPanel;

TEST_CASE("every [states.NAME] of every lesson is what the panel shows in that state",
          "[lesson_panel]") {
  int natural_states = 0;
  for (const auto& file : walk::testing::lesson_files()) {
    INFO(file.string());
    const toml::table root = toml::parse_file(file.string());
    const LessonPanel panel = LessonPanel::load(file.string());
    CHECK(panel.title() == root["title"].value_or(std::string{}));
    const toml::table* states = root["states"].as_table();
    REQUIRE(states != nullptr);
    for (const auto& [key, entry] : *states) {
      const std::string name(key.str());
      INFO("state " << name);
      const walk::StateKind state = walk::parse_state(name);
      const toml::node_view<const toml::node> node{entry};
      CHECK(panel.narrative(state) == node["narrative"].value_or(std::string{}));
      CHECK(panel.equation(state) == node["equation"].value_or(std::string{}));
      if (state == walk::StateKind::Double || state == walk::StateKind::Single) ++natural_states;
    }
  }
  CHECK(natural_states >= 2);  // lesson 9's double and single support were read
}

TEST_CASE("lesson 9's double and single support have their own words", "[lesson_panel]") {
  const LessonPanel panel =
      LessonPanel::load(std::string(WALK_SOURCE_DIR) + "/lessons/09-natural.toml");
  CHECK(panel.narrative(walk::StateKind::Double).rfind("Double support:", 0) == 0);
  CHECK(panel.narrative(walk::StateKind::Single).rfind("Single support:", 0) == 0);
  CHECK(panel.equation(walk::StateKind::Single) == "v_x\u00b2 / 2 + g y = const");
  CHECK(panel.narrative(walk::StateKind::Lift).empty());  // the lesson says nothing there
}
