// walk-preview's command line: the shared walk options (--figure, --steps, --ik, --fall,
// --set, --lesson) and the preview's own. Bad input is a walk::InputError naming the
// option, the value and what is allowed.
#pragma once

#include <optional>
#include <string>

#include "preview/camera.h"
#include "preview/onion.h"
#include "solver/cli/walk_options.h"

namespace preview {

struct Size {
  int width = 1280, height = 720;
};

struct PreviewOptions {
  walk::WalkOptions walk;
  std::string snapshot;      // write this PNG and exit
  std::string video;         // --video FILE.mp4|FILE.gif: every frame, then exit
  std::optional<int> frame;  // --frame K
  std::string at;            // --at STATE:FRACTION[:STEP]; empty: not given
  Size size;
  std::string keys;     // replayed before anything is shown
  std::string session;  // --session FILE: restored at the start when it exists, saved by w
  bool print_status = false;
  bool print_joints = false;
  bool flat = false;
  int bench_frames = 0;  // --bench-fps N: draw N frames, print the rate
  ViewMode view = ViewMode::Side;
  bool plot = false;  // --plot: the joint-angle plot shown from the start (key a)
  OnionSkin onion;    // --onion states|K (key k)
  // Multisampling. Pictures written to files get 4 by default; the window draws straight
  // into its back buffer (1): a multisampled framebuffer costs llvmpipe two thirds of its
  // frame rate (docs/preview.md).
  int picture_samples = 4;
  int window_samples = 1;
  bool help_shown = false;  // --help was asked for and printed
};

// Throws walk::InputError for bad input; prints the help and sets help_shown for --help.
PreviewOptions parse_options(int argc, char** argv);

// The window's and the snapshot's sides walk-preview has always allowed (walk-render's are
// wider: it renders thumbnails down to 1 pixel and stills up to 16384).
inline constexpr walk::SideLimits kSideLimits{64, 8192};

}  // namespace preview
