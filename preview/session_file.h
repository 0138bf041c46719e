// The class's whole state in a small JSON file (--session FILE, key w): the walk (figure,
// gait, IK mode, fall, steps, every parameter), the frame, the view and the overlays, so a
// class prepared the evening before opens where it was left.
#pragma once

#include <string>
#include <string_view>

namespace preview {

struct ViewState;

// The state as the file holds it: one JSON object, parameters by name in written units.
std::string session_text(const ViewState& state);

// Puts the file's state on `state` (a walk the solver refuses, a bad name or value: a
// walk::InputError naming `path`, and nothing changes).
void restore_session(ViewState& state, std::string_view text, const std::string& path);

// --session FILE at the start: reads and restores it (unreadable: walk::InputError).
void open_session(ViewState& state, const std::string& path);

// w: writes session_text to the state's session file atomically, saying so in the notice
// (or why not, or that there is no --session).
void save_session(ViewState& state);

}  // namespace preview
