// Onion skin (key k, --onion states|K): faint ghost poses behind the current one, at every
// state boundary of the current step (the last frame of each of its states, the seed's
// i = n) or at every K-th frame of it, so a class sees the path of the whole step at once.
#pragma once

#include <string>
#include <vector>

#include "solver/model/timeline.h"

namespace preview {

struct OnionSkin {
  bool on = false;
  int every = 0;  // 0: at the state boundaries; K > 0: every K frames
};

// "states" or a whole number of frames in [1, 1000]; throws walk::InputError otherwise.
OnionSkin parse_onion(const std::string& text);
std::string onion_name(const OnionSkin& onion);  // "states" or "every 5 frames"

// The frames whose poses are drawn as ghosts with `current` (never `current` itself), in
// order; none when the skin is off.
std::vector<int> onion_frames(const walk::Timeline& timeline, int current, const OnionSkin& onion);

}  // namespace preview
