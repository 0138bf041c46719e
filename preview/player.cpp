#include "preview/player.h"

#include <algorithm>
#include <cmath>

namespace preview {

namespace {
int last_frame(const walk::Timeline& timeline) {
  return static_cast<int>(timeline.frames.size()) - 1;
}
}  // namespace

int span_of(const walk::Timeline& timeline, int frame) {
  const auto& spans = timeline.spans;
  const auto it = std::upper_bound(spans.begin(), spans.end(), frame,
                                   [](int f, const walk::StateSpan& s) { return f < s.first; });
  return std::max(0, static_cast<int>(it - spans.begin()) - 1);
}

void Player::toggle_play(const walk::Timeline& timeline) {
  playing_ = !playing_;
  pending_frames_ = 0.0;
  // Play from the end starts over, so space always shows motion.
  if (playing_ && frame_ >= last_frame(timeline)) frame_ = 0;
}

void Player::faster() {
  speed_ = std::min(kMaxSpeed, speed_ * 2.0);
}
void Player::slower() {
  speed_ = std::max(kMinSpeed, speed_ / 2.0);
}

void Player::seek(int frame) {
  frame_ = std::max(0, frame);
  pending_frames_ = 0.0;
}

void Player::step_frames(const walk::Timeline& timeline, int delta) {
  const int count = last_frame(timeline) + 1;
  int next = frame_ + delta;
  if (loop_) {
    next = ((next % count) + count) % count;
  } else {
    next = std::clamp(next, 0, count - 1);
  }
  seek(next);
}

void Player::next_state(const walk::Timeline& timeline) {
  const int span = span_of(timeline, frame_);
  const int spans = static_cast<int>(timeline.spans.size());
  if (span + 1 < spans) {
    seek(timeline.spans[span + 1].first);
  } else if (loop_) {
    seek(0);
  }
}

void Player::previous_state(const walk::Timeline& timeline) {
  const int span = span_of(timeline, frame_);
  const int first = timeline.spans[span].first;
  if (frame_ > first) {
    seek(first);  // first back to the start of this state, as a music player does
  } else if (span > 0) {
    seek(timeline.spans[span - 1].first);
  } else if (loop_) {
    seek(timeline.spans.back().first);
  }
}

void Player::to_end(const walk::Timeline& timeline) {
  seek(last_frame(timeline));
}

void Player::tick(const walk::Timeline& timeline, double seconds) {
  if (!playing_) return;
  pending_frames_ += seconds * speed_ / timeline.spec.params.dt;
  const int whole = static_cast<int>(std::floor(pending_frames_));
  if (whole == 0) return;
  const double keep = pending_frames_ - whole;
  const int last = last_frame(timeline);
  int next = frame_ + whole;
  if (next > last) {
    if (loop_) {
      next %= last + 1;
    } else {
      next = last;
      playing_ = false;
    }
  }
  seek(next);
  pending_frames_ = keep;
}

void Player::follow(const walk::Timeline& before, const walk::Timeline& after) {
  const int at = std::min(frame_, last_frame(before));
  const walk::StateSpan& span = before.spans[span_of(before, at)];
  const walk::Frame& frame = before.frames[static_cast<size_t>(at)];
  const double fraction = double(frame.frame_in_state) / frame.frames_in_state;  // i / n
  try {
    seek(after.at_state(span.state, fraction, span.step).index);
  } catch (const std::exception&) {
    seek(std::min(at, last_frame(after)));  // fewer steps now: stay in range
  }
}

}  // namespace preview
