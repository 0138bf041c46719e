// The key table (preview/keys.h): every row has its words and every key its handler, no two
// keys share a name, each figure has its key; the names --keys replays, the ',' key as
// "comma" (a comma splits the list), and a bad name refused in one line.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "preview/controller.h"
#include "preview/keys.h"
#include "solver/base/input_error.h"
#include "solver/model/figure.h"
#include "stick_view.h"

using namespace preview;

namespace {

std::string refusal(std::string_view list) {
  try {
    parse_key_list(list);
  } catch (const walk::InputError& e) {
    return e.what();
  }
  return "accepted";
}

ViewState stick() {
  return stick_view();
}

}  // namespace

TEST_CASE("every key of the table has words on the help card, a handler and its own name") {
  std::set<std::string_view> names;
  for (const KeyBinding& binding : key_bindings()) {
    INFO("row '" << binding.label << "'");
    CHECK_FALSE(binding.label.empty());
    CHECK_FALSE(binding.help.empty());
    REQUIRE_FALSE(binding.keys.empty());
    for (const Key& key : binding.keys) {
      CHECK_FALSE(key.names.empty());
      CHECK(key.handler);
      for (std::string_view name : key.names) {
        INFO("key '" << name << "'");
        CHECK_FALSE(name.empty());
        CHECK(names.insert(name).second);  // a second key of this name would never be pressed
      }
    }
  }
}

TEST_CASE("every figure has its key, which switches to it") {
  ViewState state = stick();
  for (const walk::FigureTraits& figure : walk::kFigureTraits) {
    INFO(figure.name);
    const Key* key = find_key(figure.key);
    REQUIRE(key != nullptr);
    press(state, figure.key);
    CHECK(state.session.spec().figure == figure.value);
  }
}

TEST_CASE("walk-preview --keys: every named key parses to its key, ',' written as 'comma'") {
  for (const KeyBinding& binding : key_bindings()) {
    for (const Key& key : binding.keys) {
      for (std::string_view name : key.names) {
        if (name == ",") continue;  // the list's separator: named "comma" instead
        INFO(name);
        const std::vector<std::string> keys = parse_key_list(name);
        REQUIRE(keys.size() == 1);
        CHECK(find_key(keys.front()) == &key);
      }
    }
  }
  // "a,,,b" split into a, "", "", b: the ',' key could not be replayed at all.
  CHECK(parse_key_list("tab,comma,comma") == std::vector<std::string>{"tab", "comma", "comma"});
  REQUIRE(find_key("comma") != nullptr);
  CHECK(find_key("comma") == find_key(","));
  // Typed digits and the editing keys pass through to the panel's field.
  CHECK(parse_key_list("enter,1,.,5,backspace,enter").size() == 6);
}

TEST_CASE("comma selects the previous parameter, tab the next, only s and r need a picture") {
  ViewState state = stick();
  press(state, "tab");
  press(state, "tab");
  CHECK(state.params.open);
  CHECK(state.params.selected == 2);
  press(state, "comma");
  CHECK(state.params.selected == 1);
  std::set<std::string_view> drawing;
  for (const KeyBinding& binding : key_bindings()) {
    for (const Key& key : binding.keys) {
      if (key.draws) drawing.insert(key.names.begin(), key.names.end());
    }
  }
  CHECK(drawing == std::set<std::string_view>{"s", "r"});
}

TEST_CASE(
    "walk-preview --keys: an empty or unknown name is refused in one line that says what to "
    "write") {
  for (std::string_view list : {"a,,b", ",", "a,", ""}) {
    INFO(list);
    const std::string m = refusal(list);
    CHECK(m.find("empty key name between commas; the ',' key is written 'comma'") !=
          std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
  }
  const std::string typo = refusal("space,rigth");
  CHECK(typo.find("unknown key 'rigth' (did you mean 'right'?)") != std::string::npos);
}
