#include "preview/options.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "solver/base/enum_names.h"
#include "solver/base/input_error.h"

namespace preview {

PreviewOptions parse_options(int argc, char** argv) {
  CLI::App app{
      "walk-preview: the class view of a walk cycle. Step through it state by state, see the\n"
      "IK at work, change parameters live (press h in the window for the keys)."};
  PreviewOptions options;
  walk::add_walk_options(app, options.walk);
  std::string view = view_name(options.view);
  std::optional<std::string> at;
  walk::check_not_empty(app.add_option("--snapshot", options.snapshot,
                                       "draw one frame off-screen to this PNG and exit"));
  walk::add_frame_options(app, options.frame, at);
  walk::check_not_empty(
      app.add_option(
          "--video", options.video,
          "draw every frame off-screen into FILE.mp4 (H.264) or FILE.gif (ffmpeg) and exit"))
      ->excludes("--snapshot");
  walk::add_size_option(app, options.size.width, options.size.height, kSideLimits,
                        "the snapshot's or the window's size in pixels");
  app.add_option("--keys", options.keys, "keys replayed first, e.g. \"space,right,n\"");
  walk::check_not_empty(
      app.add_option(
          "--session", options.session,
          "the class's state (walk, frame, view, overlays): opened from FILE if it exists, saved "
          "there by w"))
      ->type_name("FILE");
  app.add_flag("--print-status", options.print_status,
               "print one JSON status line (after --keys; without --snapshot, then exit)");
  app.add_flag("--print-joints", options.print_joints,
               "print the joints' pixel positions, a JSON line for each picture written");
  app.add_flag("--flat", options.flat, "unlit material colours, no ground or text (for tests)");
  walk::check_name(app.add_option("--view", view, "the camera"), walk::names(kViewNames), "view")
      ->capture_default_str();
  app.add_flag("--plot", options.plot, "show the joint-angle plot with its playhead (key a)");
  std::optional<std::string> onion;
  walk::check_not_empty(app.add_option(
      "--onion", onion, "ghost poses: 'states' (each state's end in this step) or every K frames"));
  // Not given is off; a given 0 would open a window that never closes.
  walk::check_range(app.add_option("--bench-fps", options.bench_frames,
                                   "draw N frames in a window, print the rate"),
                    1, 100000);
  int samples = 0;
  auto* samples_option =
      app.add_option("--samples", samples,
                     "multisampling (default " + std::to_string(options.picture_samples) +
                         " in files, " + std::to_string(options.window_samples) + " in the window)")
          ->check(CLI::Validator(
              [](std::string& text) {
                for (const char* allowed : {"1", "2", "4", "8"}) {
                  if (text == allowed) return std::string();
                }
                return walk::quoted_text(text) + " is not allowed; allowed 1, 2, 4 or 8";
              },
              "{1,2,4,8}"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    options.help_shown = true;
    return options;
  } catch (const CLI::ParseError& e) {
    // CLI11 shows the value as given: escaped, it cannot forge a line.
    throw walk::InputError(walk::escaped_text(e.what(), walk::kMaxMessageLength) +
                           " (see walk-preview --help)");
  }
  if (at) options.at = *at;
  if (onion) options.onion = parse_onion(*onion);
  options.view = walk::parse_enum(kViewNames, view, "view");
  if (samples_option->count() > 0) {
    options.picture_samples = options.window_samples = samples;
  }
  if (!options.snapshot.empty()) {
    const std::string& path = options.snapshot;
    if (path.size() < 4 || path.compare(path.size() - 4, 4, ".png") != 0) {
      throw walk::InputError("--snapshot " + walk::quoted_text(path) + " must name a .png file");
    }
  }
  if (!options.video.empty()) {
    const std::string& path = options.video;
    const bool gif = path.ends_with(".gif");
    if (!gif && !path.ends_with(".mp4")) {
      throw walk::InputError("--video " + walk::quoted_text(path) +
                             " must name a .mp4 or .gif file");
    }
    // yuv420p halves the colour planes' sides; a padded video would not be the size asked.
    if (!gif && (options.size.width % 2 != 0 || options.size.height % 2 != 0)) {
      throw walk::InputError("--size " + std::to_string(options.size.width) + "x" +
                             std::to_string(options.size.height) +
                             " is odd; an H.264 --video needs even sides (or write a .gif)");
    }
  }
  return options;
}

}  // namespace preview
