// The whole state of the class view, and the changes its keys make (keys.cpp says which key
// makes which). Pure logic: the keys that need GL or a process (screenshot, render, quit)
// are left as requests for the window.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "preview/camera.h"
#include "preview/lesson_panel.h"
#include "preview/onion.h"
#include "preview/param_panel.h"
#include "preview/player.h"
#include "preview/session.h"
#include "solver/model/figure.h"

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
  explicit ViewState(Session walk) : session(std::move(walk)), start(session.spec()) {}

  Session session;
  // The walk the command line (or the lesson) asked for: what 0 goes back to, and what q
  // compares with before it quits.
  walk::WalkSpec start;
  bool quit_asked = false;   // q with changes said what would be lost: a second q quits
  std::string session_path;  // --session FILE: where w saves the class's state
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

// A key by name, as the window and --keys get it: while a value is being typed the keys
// edit it (Enter sets it, Esc cancels), otherwise its handler from the key table.
void press(ViewState& state, std::string_view key);

// The class compares figures walking the same way: the parameters changed from the old
// figure's defaults go along when the new figure can walk with them.
void switch_figure(ViewState& state, walk::FigureKind figure);

// A parameter moved by `delta` in its written unit (degrees, metres), the notice naming it
// by `label`.
void nudge_param(ViewState& state, const char* name, const char* label, double delta);

// N ± delta frames a state over the same time (dt follows).
void change_frames(ViewState& state, int delta);

// m, b, g and F7: exact / seed IK, the companion walk beside this one, the seed's / the
// natural gait, the quadratic / pendulum fall; when one cannot be done, the notice says why.
void toggle_ik_mode(ViewState& state);
void toggle_compare(ViewState& state);
void toggle_gait(ViewState& state);
void toggle_fall(ViewState& state);

// The camera zoomed in (direction +1) or out (−1); with the parameter panel open, its
// selected parameter stepped instead.
void zoom(ViewState& state, int direction);

// Starts typing the selected parameter's value (the panel opens).
void start_typing(ViewState& state);

// The selected parameter moved by `direction` steps (nudge_step), or set to a typed value.
void step_param(ViewState& state, int index, int direction);
void set_param_text(ViewState& state, int index, const std::string& text);

// What differs from the start's walk ("the figure, theta1, the gait"), "" when nothing does.
std::string changes_since_start(const ViewState& state);

// Esc: closes the topmost thing open (the panel, then the help card); it never quits, since
// a class loses every change when the program ends. (A value being typed is cancelled by
// press.)
void close_topmost(ViewState& state);

// q: quits at once when nothing was changed, else says what would be lost and quits on a
// second q (press: any other key keeps the program).
void ask_quit(ViewState& state);

// 0: back to the start's walk (figure, gait, IK, fall, steps, parameters); the view, the
// overlays and the place in the walk stay.
void reset_walk(ViewState& state);

// Scrolls the lesson by `lines` (the layout clamps it to the text it has).
void scroll_lesson(ViewState& state, int lines);

}  // namespace preview
