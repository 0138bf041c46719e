// --video FILE.mp4|FILE.gif: the class view as a film for slides. Every frame of the
// timeline is drawn off-screen as --snapshot draws it (HUD, IK overlay, lesson panel) and
// piped raw to ffmpeg, which encodes it as it comes.
#pragma once

#include <string>
#include <vector>

#include "preview/controller.h"
#include "preview/gl/frame_draw.h"
#include "preview/options.h"
#include "solver/io/atomic_file.h"
#include "solver/io/interrupt.h"

namespace preview {

// The video's frame rate as ffmpeg reads it: one video frame per timeline frame, so the
// film runs in the walk's own time, 1/dt frames a second, given as the exact rational
// "1000000/round(dt·10⁶)" (dt = 0.02 s: "1000000/20000", 50 fps).
std::string video_frame_rate(double dt);

// ffmpeg reading raw top-row-first RGB frames of `size` from stdin and writing `path`:
// a GIF through `palette` (paletteuse) when one is given, else H.264 in yuv420p (plays
// everywhere; the sides must be even).
std::vector<std::string> ffmpeg_video_args(Size size, const std::string& frame_rate,
                                           const std::string& path, const std::string& palette);
// The GIF's first pass: the same frames into one palette of the whole film (palettegen),
// written to `palette` (a PNG).
std::vector<std::string> ffmpeg_palette_args(Size size, const std::string& frame_rate,
                                             const std::string& palette);

// The video's file, checked before anything is drawn: ffmpeg on PATH, the folder there
// and writable (AtomicFile makes its temporary there now). Throws InputError, one line.
// From here on Ctrl-C is a request that write() answers, so the temporary never outlives
// the program.
class VideoOutput {
 public:
  explicit VideoOutput(const std::string& path);

  // Draws frames 0 … n−1 of the current walk at `size` and commits the file. A progress
  // bar with an ETA on a terminal. Returns the exit status: 0, or 130 after Ctrl-C (then,
  // as after any failure, no file is left). Throws InputError when ffmpeg fails.
  int write(const FrameDrawer& drawer, ViewState& state, Size size, int samples);

 private:
  walk::InterruptWatch interrupt_;  // before file_: a Ctrl-C after its temporary is ours
  walk::AtomicFile file_;
  bool gif_;
};

}  // namespace preview
