#include "preview/keys.h"

#include <GL/freeglut.h>

#include <algorithm>

#include "solver/base/input_error.h"

namespace preview {

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> bindings = {
      {{"space"}, "space", Action::TogglePlay, "play / pause"},
      {{"right"}, "\u2192", Action::NextFrame, "next frame"},
      {{"left"}, "\u2190", Action::PreviousFrame, "previous frame"},
      {{"up", "n"}, "\u2191 n", Action::NextState, "next state"},
      {{"down", "p"}, "\u2193 p", Action::PreviousState, "previous state"},
      {{"home"}, "Home", Action::Start, "start of the walk"},
      {{"end"}, "End", Action::End, "end of the walk"},
      {{"["}, "[", Action::Slower, "slower"},
      {{"]"}, "]", Action::Faster, "faster"},
      {{"l"}, "l", Action::ToggleLoop, "loop on / off"},
      {{"1"}, "1", Action::FigureMonster, "monster (phase 1)"},
      {{"2"}, "2", Action::FigureMonster2, "monster2 (phase 2)"},
      {{"3"}, "3", Action::FigureSnowman, "snowman (phase 3)"},
      {{"4"}, "4", Action::FigureStick, "stick person (phase 3)"},
      {{"m"}, "m", Action::ToggleIkMode, "IK mode exact / seed"},
      {{"b"}, "b", Action::ToggleCompare, "seed | exact (natural: seed | natural) side by side"},
      {{"g"}, "g", Action::ToggleGait, "gait: the seed's / a person's (natural)"},
      {{"a"}, "a", Action::TogglePlot, "joint-angle plot with a playhead"},
      {{"k"}, "k", Action::ToggleOnion, "onion skin: the step's ghosts"},
      {{"o"}, "o", Action::ViewOrbit, "3/4 orbit view (drag)"},
      {{"v"}, "v", Action::ViewSide, "side view (y\u2013x), footprints"},
      {{"f"}, "f", Action::ViewFront, "front view (y\u2013z)"},
      {{"c"}, "c", Action::ResetCamera, "reset camera"},
      {{"+", "="}, "+ wheel", Action::ZoomIn, "zoom in (panel: value +)"},
      {{"-"}, "- wheel", Action::ZoomOut, "zoom out (panel: value \u2212)"},
      {{"f1"}, "F1 F2", Action::Theta1Down, "\u03b8\u2081 \u2212 / + 5\u00b0"},
      {{"f2"}, "", Action::Theta1Up, ""},
      {{"f3"}, "F3 F4", Action::StepDown, "s \u2212 / + 0.05 m"},
      {{"f4"}, "", Action::StepUp, ""},
      {{"f5"}, "F5 F6", Action::FramesDown, "N \u2212 / + 5 frames, same time a state"},
      {{"f6"}, "", Action::FramesUp, ""},
      {{"f7"}, "F7", Action::ToggleFall, "fall quadratic / pendulum"},
      {{"e"}, "e", Action::ToggleParams, "parameter panel (every parameter)"},
      {{"tab", "."}, "Tab . ,", Action::NextParam, "next / previous parameter"},
      {{",", "comma"}, "", Action::PreviousParam, ""},  // "comma" in --keys, whose lists it splits
      {{"enter"}, "Enter", Action::TypeParam, "type the parameter's value"},
      {{"pageup"}, "PgUp PgDn", Action::LessonUp, "scroll the lesson (or wheel)"},
      {{"pagedown"}, "", Action::LessonDown, ""},
      {{"s"}, "s", Action::Screenshot, "screenshot to out/"},
      {{"r"}, "r", Action::Render, "ray-trace this frame"},
      {{"h"}, "h", Action::ToggleHelp, "this help"},
      {{"esc", "q"}, "Esc q", Action::Quit, "quit"},
  };
  return bindings;
}

std::optional<Action> action_for_key(std::string_view name) {
  for (const KeyBinding& binding : key_bindings()) {
    if (std::find(binding.names.begin(), binding.names.end(), name) != binding.names.end()) {
      return binding.action;
    }
  }
  return std::nullopt;
}

namespace {
// Keys with no action of their own that a typed value uses.
bool is_typing_key(std::string_view name) {
  return name == "backspace" ||
         (name.size() == 1 &&
          std::string_view("0123456789.-+e").find(name[0]) != std::string_view::npos);
}
}  // namespace

std::vector<std::string> parse_key_list(std::string_view list) {
  std::vector<std::string> keys;
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    const std::string_view name = list.substr(begin, end - begin);
    if (name.empty()) {
      throw walk::InputError(
          "--keys: an empty key name between commas; the ',' key is written 'comma'");
    }
    if (!action_for_key(name) && !is_typing_key(name)) {
      std::vector<std::string> names;
      for (const KeyBinding& binding : key_bindings()) {
        for (std::string_view n : binding.names) names.emplace_back(n);
      }
      std::string message = "--keys: unknown key '" + std::string(name) + "'";
      const std::string guess = walk::nearest_name(name, names);
      if (!guess.empty()) message += " (did you mean '" + guess + "'?)";
      throw walk::InputError(message + "; the keys are those of walk-preview's help (h)");
    }
    keys.emplace_back(name);
    begin = end + 1;
  }
  return keys;
}

std::string key_name_of_char(unsigned char key) {
  if (key == ' ') return "space";
  if (key == 27) return "esc";
  if (key == '\t') return "tab";
  if (key == '\r' || key == '\n') return "enter";
  if (key == 8 || key == 127) return "backspace";
  return std::string(1, static_cast<char>(key));
}

std::string key_name_of_special(int key) {
  switch (key) {
    case GLUT_KEY_LEFT:
      return "left";
    case GLUT_KEY_RIGHT:
      return "right";
    case GLUT_KEY_UP:
      return "up";
    case GLUT_KEY_DOWN:
      return "down";
    case GLUT_KEY_HOME:
      return "home";
    case GLUT_KEY_END:
      return "end";
    case GLUT_KEY_PAGE_UP:
      return "pageup";
    case GLUT_KEY_PAGE_DOWN:
      return "pagedown";
    default:
      break;
  }
  if (key >= GLUT_KEY_F1 && key <= GLUT_KEY_F12) return "f" + std::to_string(key - GLUT_KEY_F1 + 1);
  return "";
}

}  // namespace preview
