// Every key of the class view, in one table: the GLUT callbacks, `--keys` replay and the
// help overlay all read it, so a key cannot work without being listed, or the reverse.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace preview {

enum class Action {
  TogglePlay,
  NextFrame,
  PreviousFrame,
  NextState,
  PreviousState,
  Start,
  End,
  Slower,
  Faster,
  ToggleLoop,
  FigureMonster,
  FigureMonster2,
  FigureSnowman,
  FigureStick,
  ToggleIkMode,
  ToggleCompare,
  ToggleGait,
  TogglePlot,
  ToggleOnion,
  ViewOrbit,
  ViewSide,
  ViewFront,
  ResetCamera,
  ZoomIn,
  ZoomOut,
  Theta1Down,
  Theta1Up,
  StepDown,
  StepUp,
  FramesDown,
  FramesUp,
  ToggleFall,
  ToggleParams,
  NextParam,
  PreviousParam,
  TypeParam,
  LessonUp,
  LessonDown,
  Screenshot,
  Render,
  ToggleHelp,
  Quit,
};

struct KeyBinding {
  std::vector<std::string_view> names;  // as --keys spells them ("space", "right", "n")
  std::string_view label;               // as the help overlay shows them
  Action action;
  std::string_view help;
};

const std::vector<KeyBinding>& key_bindings();

// The action of a key name, or nothing for a key with no binding.
std::optional<Action> action_for_key(std::string_view name);

// "space,right,n" → key names; throws walk::InputError naming the first unknown key. A name
// is a key of the table or one typed into a parameter's value (digits, '.', "backspace").
std::vector<std::string> parse_key_list(std::string_view list);

// GLUT's key codes as key names: an ASCII key, and a special key (GLUT_KEY_*).
std::string key_name_of_char(unsigned char key);
std::string key_name_of_special(int key);

}  // namespace preview
