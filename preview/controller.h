// The whole state of the class view, and what each key does to it. Pure logic: the keys
// that need GL or a process (screenshot, render, quit) are left as requests for the window.
#pragma once

#include <optional>
#include <string>

#include "preview/camera.h"
#include "preview/keys.h"
#include "preview/lesson_panel.h"
#include "preview/onion.h"
#include "preview/param_panel.h"
#include "preview/player.h"
#include "preview/session.h"

namespace preview {

struct Requests {
  bool screenshot = false;
  bool render = false;
  bool quit = false;
};

// How far the lesson's text is scrolled, in lines; it starts at the top in each new state.
struct LessonScroll {
  int span = -1;  // the state (index into the timeline's spans) the offset belongs to
  int offset = 0;
};

struct ViewState {
  explicit ViewState(Session walk) : session(std::move(walk)) {}

  Session session;
  Player player;
  Camera camera;
  bool help = false;
  bool compare = false;  // seed | exact side by side
  bool flat = false;     // unlit material colours, no ground, no text: for tests
  bool plot = false;     // the joint-angle plot under the views
  OnionSkin onion;       // ghost poses of the current step
  std::optional<LessonPanel> lesson;
  LessonScroll lesson_scroll;
  ParamEditor params;
  std::string notice;         // the last message for the screen (a refused value, a saved file)
  std::string render_status;  // the last `r`: where its image is, or how far it has got
  Requests requests;

  const walk::Timeline& timeline() const { return session.timeline(); }
  const walk::Frame& frame() const { return timeline().frames[player.frame()]; }
};

// Applies one key's action; re-solves when it changes the walk.
void apply(ViewState& state, Action action);

// A key by name, as the window and --keys get it: while a value is being typed the keys
// edit it (Enter sets it, Esc cancels), otherwise its action from the key table.
void press(ViewState& state, std::string_view key);

// The selected parameter moved by `direction` steps (nudge_step), or set to a typed value.
void step_param(ViewState& state, int index, int direction);
void set_param_text(ViewState& state, int index, const std::string& text);

// Scrolls the lesson by `lines` (the layout clamps it to the text it has).
void scroll_lesson(ViewState& state, int lines);

}  // namespace preview
