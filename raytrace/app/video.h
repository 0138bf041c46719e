// Assembling numbered frames into a video with ffmpeg (run as a process, never through a
// shell). Checked before rendering starts, so a missing ffmpeg costs nothing.
#pragma once

#include <cstdint>
#include <string>

#include "solver/io/atomic_file.h"

namespace walk::rt {

// A video's frames per second as ffmpeg takes it, num/den: a walk's frame rate is 1/dt,
// and dt = 0.0083 is 10000/83 frames a second, which no whole number is.
struct FrameRate {
  std::int64_t num = 24, den = 1;
  std::string text() const;  // "10000/83"
  bool operator==(const FrameRate&) const = default;
};

// The largest term ffmpeg keeps exact in a frame rate (av_parse_video_rate's bound).
inline constexpr std::int64_t kMaxFrameRateTerm = 1001000;

// 1/dt exactly, dt read as the decimal it prints as (0.02 → 50/1, 0.0083 → 10000/83), in
// lowest terms; the nearest fraction with both terms at most kMaxFrameRateTerm when the
// exact one has a larger term (dt = 0.1234567 s). dt in (0, 1], as the walk allows.
FrameRate frame_rate_of_step(double dt);

// Throws InputError when ffmpeg is not on PATH.
void require_ffmpeg();

// `pattern` is printf-style ("out/turntable/frame_%04d.png"); writes `video` (.mp4: H.264,
// .gif: with its own palette) of `frames` frames from `first_number` atomically. Throws
// InputError when ffmpeg fails, or when the video it wrote does not decode to `frames`
// frames (ffprobe, before it is put in place): ffmpeg stops at the first frame missing
// and exits 0. `naming` says who chose `video` (solver/io/atomic_file.h).
void make_video(const std::string& pattern, int first_number, int frames, FrameRate rate,
                const std::string& video, Naming naming = Naming::User);

}  // namespace walk::rt
