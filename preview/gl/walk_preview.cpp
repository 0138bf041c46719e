// walk-preview: the class view of a walk cycle (see docs/preview.md).
//
//   walk-preview [--figure NAME] [--lesson F] [--steps K] [--ik M] [--fall F] [--set N=V]...
//                [--snapshot FILE.png [--frame K | --at STATE:FRACTION[:STEP]] [--size WxH]]
//                [--keys K1,K2,...] [--session FILE] [--print-status] [--print-joints] [--bench-fps
//                N]
//                [--video FILE.mp4|FILE.gif [--size WxH]]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "preview/controller.h"
#include "preview/gl/bench.h"
#include "preview/gl/display_check.h"
#include "preview/gl/frame_draw.h"
#include "preview/gl/gl_context.h"
#include "preview/gl/snapshot.h"
#include "preview/gl/video.h"
#include "preview/gl/window.h"
#include "preview/keys.h"
#include "preview/options.h"
#include "preview/render_launcher.h"
#include "preview/session_file.h"
#include "preview/status_json.h"
#include "solver/base/input_error.h"
#include "solver/cli/walk_options.h"
#include "solver/course/lesson.h"
#include "solver/model/natural_gait.h"

namespace {

using namespace preview;

// The frame --frame or --at asks for (the walk's start otherwise).
int start_frame(const PreviewOptions& options, const walk::Timeline& timeline) {
  const int frames = static_cast<int>(timeline.frames.size());
  if (options.frame) {
    if (*options.frame >= frames) {
      throw walk::InputError("--frame " + std::to_string(*options.frame) +
                             " is out of range; allowed [0, " + std::to_string(frames - 1) +
                             "] for this walk");
    }
    return *options.frame;
  }
  if (options.at.empty()) return 0;
  const walk::StateAt at = walk::parse_state_at(options.at);
  return timeline.at_state(at.state, at.fraction, at.step).index;
}

int run(int argc, char** argv) {
  const PreviewOptions options = parse_options(argc, argv);
  if (options.help_shown) return 0;
  // A --lesson file is read once: its walk and its words for the panel.
  std::optional<walk::Lesson> lesson;
  if (!options.walk.lesson.empty()) lesson = walk::load_lesson(options.walk.lesson);
  const walk::WalkSpec spec = walk::make_walk_spec(options.walk, lesson ? &lesson->walk : nullptr);
  // The command line's walk as walk-solve takes it: a natural one with --ik seed is refused
  // there, not solved exactly without a word (m and g in the window say why they do not).
  if (spec.gait == walk::Gait::Natural) walk::validate_natural_walk(spec);
  ViewState state{Session(spec)};
  state.flat = options.flat;
  state.camera.mode = options.view;
  state.plot = options.plot;
  state.onion = options.onion;
  if (lesson) state.lesson = LessonPanel(*lesson);
  state.player.seek(start_frame(options, state.timeline()));
  // A saved session puts the class back where it was (its frame over --frame and --at).
  state.session_path = options.session;
  if (!options.session.empty() && std::filesystem::exists(options.session)) {
    open_session(state, options.session);
  }
  const std::vector<std::string> keys =
      options.keys.empty() ? std::vector<std::string>{} : parse_key_list(options.keys);
  const bool keys_draw = std::any_of(keys.begin(), keys.end(), [](const std::string& key) {
    const Key* pressed = find_key(key);
    return pressed && pressed->draws;
  });
  // --video: ffmpeg and the target checked (and its temporary made) before any display.
  std::optional<VideoOutput> video;
  if (!options.video.empty()) video.emplace(options.video);
  const bool headless = !options.snapshot.empty() || options.bench_frames > 0 ||
                        options.print_status || options.print_joints || video;
  if (options.print_status && options.snapshot.empty() && options.bench_frames == 0 && !keys_draw) {
    // No picture wanted: no display. A quit ends the replay, as it ends the window.
    for (const std::string& key : keys) {
      if (state.requests.quit) break;
      press(state, key);
    }
    std::cout << status_json(state) << std::endl;
    return 0;
  }
  DisplayProbe display = probe_display();
  if (!display) {
    std::cerr << "walk-preview: no display (DISPLAY is unset or cannot be opened); "
                 "for pictures without one, run it under xvfb-run -a\n";
    return 2;
  }
  open_gl_window(argv[0], options.size.width, options.size.height, "walk-preview");
  display.reset();
  if (!headless) {
    run_window(state, options, keys);
    return 0;
  }
  // Headless: replay the keys (screenshots included), then the snapshot or the bench.
  const FrameDrawer drawer;
  RenderLauncher launcher;
  const auto print_joints = [&](const std::string& path) {
    if (!options.print_joints) return;
    const Layout layout = drawer.layout(state, options.size.width, options.size.height);
    std::cout << joints_json(path, joint_pixels(state, layout, options.size.height)) << std::endl;
  };
  for (const std::string& key : keys) {
    if (state.requests.quit) break;
    press(state, key);
    serve_requests(state, drawer, launcher, options.size, options.picture_samples, print_joints);
  }
  if (options.bench_frames > 0) std::cout << run_bench(state, options, drawer) << std::endl;
  if (video) return video->write(drawer, state, options.size, options.picture_samples);
  if (!options.snapshot.empty()) {
    write_snapshot(drawer, state, options.size, options.picture_samples, options.snapshot);
    print_joints(options.snapshot);
  }
  if (options.print_status) std::cout << status_json(state) << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return walk::guarded_main("walk-preview", [&] { return run(argc, argv); });
}
