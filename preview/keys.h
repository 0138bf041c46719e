// Every key of the class view, in one table of help-card rows, each key with its handler:
// the window, `--keys` replay and the help card all read it, so a key cannot work without
// being listed, nor be listed without working. GLUT's key codes become these names in
// preview/gl/glut_keys.h.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace preview {

struct ViewState;

// What a key does to the class view (controller.h).
using KeyHandler = std::function<void(ViewState&)>;

struct Key {
  std::vector<std::string_view> names;  // as --keys spells it ("space", "right"; "up" and "n")
  KeyHandler handler;
  // It asks the window for a picture (a screenshot, a render), so --keys with it needs a
  // display even with --print-status.
  bool draws = false;
};

// One row of the help card: its label, its words, and the keys it stands for ("F1 F2":
// θ₁ down, then up).
struct KeyBinding {
  std::string_view label;  // as the help card shows the keys ("\u2191 n", "F1 F2")
  std::string_view help;
  std::vector<Key> keys;
};

const std::vector<KeyBinding>& key_bindings();

// The key of a name, or nullptr for a name no key has.
const Key* find_key(std::string_view name);

// "space,right,n" → key names; throws walk::InputError naming the first unknown key. A name
// is a key of the table or one typed into a parameter's value (digits, '.', "backspace").
std::vector<std::string> parse_key_list(std::string_view list);

}  // namespace preview
