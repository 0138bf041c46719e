#include "preview/keys.h"

#include <GL/freeglut.h>

#include <algorithm>

#include "solver/model/input_error.h"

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
      {{"b"}, "b", Action::ToggleCompare, "seed | exact side by side"},
      {{"o"}, "o", Action::ViewOrbit, "orbit view (drag)"},
      {{"v"}, "v", Action::ViewSide, "side view (y\u2013x)"},
      {{"f"}, "f", Action::ViewFront, "front view (y\u2013z)"},
      {{"c"}, "c", Action::ResetCamera, "reset camera"},
      {{"+", "="}, "+ wheel", Action::ZoomIn, "zoom in"},
      {{"-"}, "- wheel", Action::ZoomOut, "zoom out"},
      {{"f1"}, "F1 F2", Action::Theta1Down, "\u03b8\u2081 \u2212 / + 5\u00b0"},
      {{"f2"}, "", Action::Theta1Up, ""},
      {{"f3"}, "F3 F4", Action::StepDown, "s \u2212 / + 0.05 m"},
      {{"f4"}, "", Action::StepUp, ""},
      {{"f5"}, "F5 F6", Action::FramesDown, "N \u2212 / + 5 frames, same time a state"},
      {{"f6"}, "", Action::FramesUp, ""},
      {{"f7"}, "F7", Action::ToggleFall, "fall quadratic / pendulum"},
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

std::vector<Action> parse_key_list(std::string_view list) {
  std::vector<Action> actions;
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    const std::string_view name = list.substr(begin, end - begin);
    const auto action = action_for_key(name);
    if (!action) {
      std::vector<std::string> names;
      for (const KeyBinding& binding : key_bindings()) {
        for (std::string_view n : binding.names) names.emplace_back(n);
      }
      std::string message = "--keys: unknown key '" + std::string(name) + "'";
      const std::string guess = walk::nearest_name(name, names);
      if (!guess.empty()) message += " (did you mean '" + guess + "'?)";
      throw walk::InputError(message + "; the keys are those of walk-preview's help (h)");
    }
    actions.push_back(*action);
    begin = end + 1;
  }
  return actions;
}

std::string key_name_of_char(unsigned char key) {
  if (key == ' ') return "space";
  if (key == 27) return "esc";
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
      return "+";
    case GLUT_KEY_PAGE_DOWN:
      return "-";
    default:
      break;
  }
  if (key >= GLUT_KEY_F1 && key <= GLUT_KEY_F12) return "f" + std::to_string(key - GLUT_KEY_F1 + 1);
  return "";
}

}  // namespace preview
