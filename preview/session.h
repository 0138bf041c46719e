// The walk being shown: its spec and its solved timelines (exact and seed, so the two can
// be compared side by side). A change re-solves at once; a change the solver refuses
// leaves the last good walk in place and returns the reason for the screen.
#pragma once

#include <algorithm>

#include <array>
#include <functional>
#include <optional>
#include <string>

#include "solver/model/shapes.h"
#include "solver/model/timeline.h"

namespace preview {

// The box the camera frames: every primitive of every frame, and the ground under them.
struct SceneBox {
  walk::Vec3 min = walk::Vec3::Zero(), max = walk::Vec3::Zero();
  walk::Vec3 center() const { return 0.5 * (min + max); }
  double radius() const { return 0.5 * (max - min).norm(); }
};

class Session {
 public:
  explicit Session(const walk::WalkSpec& spec);  // throws walk::InputError

  const walk::WalkSpec& spec() const { return spec_; }
  const walk::Timeline& timeline() const { return timeline(spec_.ik); }
  const walk::Timeline& timeline(walk::IkMode mode) const;
  // Frame `index` of timeline(mode), or its last: a natural walk and the seed's walk shown
  // beside it have different lengths (the same index is the same time, dt being shared).
  const walk::Frame& frame_at(walk::IkMode mode, size_t index) const {
    const auto& frames = timeline(mode).frames;
    return frames[std::min(index, frames.size() - 1)];
  }
  const SceneBox& scene_box() const { return box_; }
  // The width (x) of the first two steps' box: how much of a longer walk the camera shows.
  double follow_width() const { return follow_width_; }

  // Edits a copy of the spec and re-solves both modes; on walk::InputError nothing changes
  // and the reason is returned.
  std::optional<std::string> change(const std::function<void(walk::WalkSpec&)>& edit);

  // Why the walk b shows beside this one (the other IK mode; the seed's walk beside a
  // natural one) cannot walk with its parameters, "" when it can: m and b then have nothing
  // to switch to or compare, and both timelines are this walk.
  const std::string& companion_refused() const { return companion_refused_; }
  // What that walk is: "seed IK", "exact IK" or "the seed's walk".
  std::string companion_name() const;

  // The IK mode picks one of the timelines already solved: no re-solve.
  void set_ik_mode(walk::IkMode mode) { spec_.ik = mode; }

 private:
  walk::WalkSpec spec_;
  walk::Timeline exact_, seed_;
  std::string companion_refused_;
  SceneBox box_;
  double follow_width_ = 0;
};

// The box of every frame of steps [0, steps) (all of them by default).
SceneBox scene_box_of(const walk::Timeline& timeline, int steps = 1 << 30);

}  // namespace preview
