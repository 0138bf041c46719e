// The names --keys replays (preview/keys.h): each help row's key by its name, the ',' key
// as "comma" (a comma splits the list), and a bad name refused in one line.
#include <catch2/catch.hpp>

#include <string>

#include "preview/keys.h"
#include "solver/base/input_error.h"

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

}  // namespace

TEST_CASE("walk-preview --keys: every named key parses to its action, ',' written as 'comma'") {
  for (const KeyBinding& binding : key_bindings()) {
    for (std::string_view name : binding.names) {
      if (name == ",") continue;  // the list's separator: named "comma" instead
      INFO(name);
      const std::vector<std::string> keys = parse_key_list(name);
      REQUIRE(keys.size() == 1);
      CHECK(action_for_key(keys.front()) == binding.action);
    }
  }
  // "a,,,b" split into a, "", "", b: the ',' key could not be replayed at all.
  CHECK(parse_key_list("tab,comma,comma") == std::vector<std::string>{"tab", "comma", "comma"});
  CHECK(action_for_key("comma") == action_for_key(","));
  CHECK(action_for_key("comma") == Action::PreviousParam);
  // Typed digits and the editing keys pass through to the panel's field.
  CHECK(parse_key_list("enter,1,.,5,backspace,enter").size() == 6);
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
