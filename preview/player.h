// Where the class is in the walk: the current frame, and how it moves (play, step by frame,
// jump by state). Pure logic on a Timeline; no GL, so tests can drive it directly.
#pragma once

#include "solver/model/timeline.h"

namespace preview {

class Player {
 public:
  int frame() const { return frame_; }
  bool playing() const { return playing_; }
  bool looping() const { return loop_; }
  double speed() const { return speed_; }

  void toggle_play(const walk::Timeline& timeline);
  void toggle_loop() { loop_ = !loop_; }
  void faster();
  void slower();

  void step_frames(const walk::Timeline& timeline, int delta);
  void next_state(const walk::Timeline& timeline);
  void previous_state(const walk::Timeline& timeline);
  void to_start() { seek(0); }
  void to_end(const walk::Timeline& timeline);
  void seek(int frame);  // the caller keeps it inside the timeline

  // Playback: `seconds` of wall time have passed. Frames advance at speed / dt per second.
  void tick(const walk::Timeline& timeline, double seconds);

  // After a re-solve: stay at the same step, state and fraction of the state.
  void follow(const walk::Timeline& before, const walk::Timeline& after);

  static constexpr double kMinSpeed = 0.125, kMaxSpeed = 4.0;

 private:
  int frame_ = 0;
  bool playing_ = false;
  bool loop_ = true;
  double speed_ = 1.0;
  double pending_frames_ = 0.0;  // playback's fraction of a frame not shown yet
};

// The span that holds `frame` (index into timeline.spans).
int span_of(const walk::Timeline& timeline, int frame);

}  // namespace preview
