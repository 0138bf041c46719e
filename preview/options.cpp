#include "preview/options.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <iostream>

#include "solver/model/input_error.h"

namespace preview {

namespace {
constexpr int kMinSide = 64, kMaxSide = 8192;

std::optional<int> parse_int(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

ViewMode parse_view(const std::string& name) {
  for (ViewMode mode : {ViewMode::Orbit, ViewMode::Side, ViewMode::Front}) {
    if (name == view_name(mode)) return mode;
  }
  throw walk::InputError("--view '" + name + "' is unknown; allowed: orbit, side, front");
}
}  // namespace

Size parse_size(const std::string& text) {
  const std::string allowed = "; allowed WxH with each side in [" + std::to_string(kMinSide) +
                              ", " + std::to_string(kMaxSide) + "], e.g. 1280x720";
  const size_t x = text.find('x');
  if (x == std::string::npos) throw walk::InputError("--size '" + text + "' is not WxH" + allowed);
  const int width = parse_int(text.substr(0, x)).value_or(-1);
  const int height = parse_int(text.substr(x + 1)).value_or(-1);
  if (width < 0 || height < 0) throw walk::InputError("--size '" + text + "' is not WxH" + allowed);
  if (width < kMinSide || width > kMaxSide || height < kMinSide || height > kMaxSide) {
    throw walk::InputError("--size '" + text + "' is out of range" + allowed);
  }
  return {width, height};
}

PreviewOptions parse_options(int argc, char** argv) {
  CLI::App app{
      "walk-preview: the class view of a walk cycle. Step through it state by state, see the\n"
      "IK at work, change parameters live (press h in the window for the keys)."};
  PreviewOptions options;
  walk::add_walk_options(app, options.walk);
  std::string size, view = "orbit";
  int frame = -1;
  app.add_option("--snapshot", options.snapshot, "draw one frame off-screen to this PNG and exit");
  auto* frame_option = app.add_option("--frame", frame, "the frame to show, from 0");
  app.add_option("--at", options.at,
                 "STATE:FRACTION[:STEP], e.g. step:0.5 (mid-stride, first step) or pullup:1:1")
      ->excludes(frame_option);
  app.add_option("--size", size, "WxH of the snapshot or window (default 1280x720)");
  app.add_option("--keys", options.keys, "keys replayed first, e.g. \"space,right,n\"");
  app.add_flag("--print-status", options.print_status,
               "print one JSON status line (after --keys; without --snapshot, then exit)");
  app.add_flag("--print-joints", options.print_joints,
               "print the joints' pixel positions, a JSON line for each picture written");
  app.add_flag("--flat", options.flat, "unlit material colours, no ground or text (for tests)");
  app.add_option("--view", view, "orbit | side | front (default orbit)");
  app.add_option("--bench-fps", options.bench_frames, "draw N frames in a window, print the rate");
  int samples = 0;
  auto* samples_option = app.add_option(
      "--samples", samples, "multisampling: 1, 2, 4 or 8 (default 4 in files, 1 in the window)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    options.help_shown = true;
    return options;
  } catch (const CLI::ParseError& e) {
    throw walk::InputError(std::string(e.what()) + " (see walk-preview --help)");
  }
  if (frame_option->count() > 0) {
    if (frame < 0) {
      throw walk::InputError("--frame " + std::to_string(frame) + " is out of range; allowed >= 0");
    }
    options.frame = frame;
  }
  if (!size.empty()) options.size = parse_size(size);
  options.view = parse_view(view);
  if (samples_option->count() > 0) {
    options.picture_samples = options.window_samples = samples;
  }
  if (samples_option->count() > 0 && samples != 1 && samples != 2 && samples != 4 && samples != 8) {
    throw walk::InputError("--samples " + std::to_string(samples) +
                           " is not allowed; allowed 1, 2, 4 or 8");
  }
  if (options.bench_frames < 0 || options.bench_frames > 100000) {
    throw walk::InputError("--bench-fps " + std::to_string(options.bench_frames) +
                           " is out of range; allowed [1, 100000]");
  }
  if (!options.snapshot.empty()) {
    const std::string& path = options.snapshot;
    if (path.size() < 4 || path.compare(path.size() - 4, 4, ".png") != 0) {
      throw walk::InputError("--snapshot '" + path + "' must name a .png file");
    }
  }
  return options;
}

}  // namespace preview
