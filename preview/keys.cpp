#include "preview/keys.h"

#include <algorithm>

#include "preview/controller.h"
#include "preview/session_file.h"
#include "solver/base/input_error.h"
#include "solver/model/figure.h"

namespace preview {

namespace {

// A help-card row of one key.
KeyBinding row(std::string_view label, std::string_view help, std::vector<std::string_view> names,
               KeyHandler handler) {
  return {label, help, {Key{std::move(names), std::move(handler)}}};
}

// A key, named as its label, that asks the window for a picture (Requests).
KeyBinding picture_row(std::string_view label, std::string_view help, bool Requests::*request) {
  return {
      label, help, {Key{{label}, [request](ViewState& s) { s.requests.*request = true; }, true}}};
}

// A figure's key, from its traits: a figure added there gets its key here.
KeyBinding figure_row(const walk::FigureTraits& figure) {
  return row(figure.key, figure.key_help, {figure.key},
             [kind = figure.value](ViewState& s) { switch_figure(s, kind); });
}

std::vector<KeyBinding> make_key_bindings() {
  std::vector<KeyBinding> rows = {
      row("space", "play / pause", {"space"},
          [](ViewState& s) { s.player.toggle_play(s.timeline()); }),
      row("\u2192", "next frame", {"right"},
          [](ViewState& s) { s.player.step_frames(s.timeline(), 1); }),
      row("\u2190", "previous frame", {"left"},
          [](ViewState& s) { s.player.step_frames(s.timeline(), -1); }),
      row("\u2191 n", "next state", {"up", "n"},
          [](ViewState& s) { s.player.next_state(s.timeline()); }),
      row("\u2193 p", "previous state", {"down", "p"},
          [](ViewState& s) { s.player.previous_state(s.timeline()); }),
      row("Home", "start of the walk", {"home"}, [](ViewState& s) { s.player.to_start(); }),
      row("End", "end of the walk", {"end"}, [](ViewState& s) { s.player.to_end(s.timeline()); }),
      row("[", "slower", {"["}, [](ViewState& s) { s.player.slower(); }),
      row("]", "faster", {"]"}, [](ViewState& s) { s.player.faster(); }),
      row("l", "loop on / off", {"l"}, [](ViewState& s) { s.player.toggle_loop(); }),
  };
  for (const walk::FigureTraits& figure : walk::kFigureTraits) rows.push_back(figure_row(figure));
  const std::vector<KeyBinding> rest = {
      row("m", "IK mode exact / seed", {"m"}, toggle_ik_mode),
      row("b", "seed | exact (natural: seed | natural) side by side", {"b"}, toggle_compare),
      row("g", "gait: the seed's / a person's (natural)", {"g"}, toggle_gait),
      row("a", "joint-angle plot with a playhead", {"a"}, [](ViewState& s) { s.plot = !s.plot; }),
      row("k", "onion skin: the step's ghosts", {"k"},
          [](ViewState& s) {
            s.onion.on = !s.onion.on;
            s.notice = s.onion.on ? "onion skin: " + onion_name(s.onion) : "onion skin off";
          }),
      row("o", "3/4 orbit view (drag)", {"o"},
          [](ViewState& s) { s.camera.mode = ViewMode::Orbit; }),
      row("v", "side view (y\u2013x), footprints", {"v"},
          [](ViewState& s) { s.camera.mode = ViewMode::Side; }),
      row("f", "front view (y\u2013z)", {"f"},
          [](ViewState& s) { s.camera.mode = ViewMode::Front; }),
      row("c", "reset camera", {"c"}, [](ViewState& s) { s.camera.reset(); }),
      row("+ wheel", "zoom in (panel: value +)", {"+", "="}, [](ViewState& s) { zoom(s, +1); }),
      row("- wheel", "zoom out (panel: value \u2212)", {"-"}, [](ViewState& s) { zoom(s, -1); }),
      {"F1 F2",
       "\u03b8\u2081 \u2212 / + 5\u00b0",
       {{{"f1"}, [](ViewState& s) { nudge_param(s, "theta1", "\u03b8\u2081", -5); }},
        {{"f2"}, [](ViewState& s) { nudge_param(s, "theta1", "\u03b8\u2081", +5); }}}},
      {"F3 F4",
       "s \u2212 / + 0.05 m",
       {{{"f3"}, [](ViewState& s) { nudge_param(s, "s", "s", -0.05); }},
        {{"f4"}, [](ViewState& s) { nudge_param(s, "s", "s", +0.05); }}}},
      {"F5 F6",
       "N \u2212 / + 5 frames, same time a state",
       {{{"f5"}, [](ViewState& s) { change_frames(s, -5); }},
        {{"f6"}, [](ViewState& s) { change_frames(s, +5); }}}},
      row("F7", "fall quadratic / pendulum", {"f7"}, toggle_fall),
      row("e", "parameter panel (every parameter)", {"e"},
          [](ViewState& s) {
            s.params.open = !s.params.open;
            s.params.typing.reset();
          }),
      {"Tab . ,",
       "next / previous parameter",
       {{{"tab", "."},
         [](ViewState& s) {
           s.params.open = true;
           s.params.select(s.params.selected + 1);
         }},
        // "comma" in --keys, whose lists a ',' splits.
        {{",", "comma"},
         [](ViewState& s) {
           s.params.open = true;
           s.params.select(s.params.selected - 1);
         }}}},
      row("Enter", "type the parameter's value", {"enter"}, start_typing),
      {"PgUp PgDn",
       "scroll the lesson (or wheel)",
       {{{"pageup"}, [](ViewState& s) { scroll_lesson(s, -3); }},
        {{"pagedown"}, [](ViewState& s) { scroll_lesson(s, +3); }}}},
      picture_row("s", "screenshot to out/", &Requests::screenshot),
      picture_row("r", "ray-trace this frame", &Requests::render),
      row("h", "this help", {"h"}, [](ViewState& s) { s.help = !s.help; }),
      row("w", "save the session (--session FILE)", {"w"}, save_session),
      row("0", "reset: the walk it started with", {"0"}, reset_walk),
      row("Esc", "close: typing, panel, help", {"esc"}, close_topmost),
      row("q", "quit (asks if changed)", {"q"}, ask_quit),
  };
  rows.insert(rows.end(), rest.begin(), rest.end());
  return rows;
}

// Keys with no binding of their own that a typed value uses.
bool is_typing_key(std::string_view name) {
  return name == "backspace" ||
         (name.size() == 1 &&
          std::string_view("0123456789.-+e").find(name[0]) != std::string_view::npos);
}

}  // namespace

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> bindings = make_key_bindings();
  return bindings;
}

const Key* find_key(std::string_view name) {
  for (const KeyBinding& binding : key_bindings()) {
    for (const Key& key : binding.keys) {
      if (std::find(key.names.begin(), key.names.end(), name) != key.names.end()) return &key;
    }
  }
  return nullptr;
}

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
    if (!find_key(name) && !is_typing_key(name)) {
      std::vector<std::string> names;
      for (const KeyBinding& binding : key_bindings()) {
        for (const Key& key : binding.keys) {
          for (std::string_view n : key.names) names.emplace_back(n);
        }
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

}  // namespace preview
