// Assembling numbered frames into a video with ffmpeg (run as a process, never through a
// shell). Checked before rendering starts, so a missing ffmpeg costs nothing.
#pragma once

#include <string>

namespace walk::rt {

// Throws InputError when ffmpeg is not on PATH.
void require_ffmpeg();

// `pattern` is printf-style ("out/turntable/frame_%04d.png"); writes `video` (.mp4: H.264,
// .gif: with its own palette) atomically. Throws InputError when ffmpeg fails.
void make_video(const std::string& pattern, int first_number, int fps, const std::string& video);

}  // namespace walk::rt
