// The whole state of the class view, and what each key does to it. Pure logic: the keys
// that need GL or a process (screenshot, render, quit) are left as requests for the window.
#pragma once

#include <optional>
#include <string>

#include "preview/camera.h"
#include "preview/keys.h"
#include "preview/lesson_panel.h"
#include "preview/player.h"
#include "preview/session.h"

namespace preview {

struct Requests {
  bool screenshot = false;
  bool render = false;
  bool quit = false;
};

struct ViewState {
  explicit ViewState(Session walk) : session(std::move(walk)) {}

  Session session;
  Player player;
  Camera camera;
  bool help = false;
  bool compare = false;  // seed | exact side by side
  bool flat = false;     // unlit material colours, no ground, no text: for tests
  std::optional<LessonPanel> lesson;
  std::string notice;  // the last message for the screen (a refused value, a saved file)
  Requests requests;

  const walk::Timeline& timeline() const { return session.timeline(); }
  const walk::Frame& frame() const { return timeline().frames[player.frame()]; }
};

// Applies one key's action; re-solves when it changes the walk.
void apply(ViewState& state, Action action);

}  // namespace preview
