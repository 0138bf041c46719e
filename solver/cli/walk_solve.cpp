// walk-solve: the solver on the command line. Writes the timeline as CSV, JSON, BVH or TRC.
//
//   walk-solve [--lesson F] [--figure NAME] [--steps K] [--ik exact|seed]
//              [--fall pendulum|quadratic] [--set NAME=VALUE]...
//              [--format csv|json|bvh|trc] [-o FILE]
//              [--example ID] [--handout DIR] [--plot FILE.svg|FILE.png] [--report]
// With --lesson it also checks the lesson's worked examples (solver/lesson_command.h).
#include <unistd.h>

#include <iostream>
#include <optional>
#include <string>

#include "solver/base/input_error.h"
#include "solver/cli/lesson_command.h"
#include "solver/cli/output_set.h"
#include "solver/cli/solve_options.h"
#include "solver/course/lesson.h"
#include "solver/io/bvh.h"
#include "solver/io/export.h"
#include "solver/io/gait_compare.h"
#include "solver/io/plot.h"
#include "solver/io/progress.h"
#include "solver/io/standard_output.h"
#include "solver/model/state_machine.h"
#ifdef WALK_HAVE_PNG_PLOT
#include "solver/io/plot_png.h"
#endif

namespace {

#ifdef WALK_HAVE_PNG_PLOT
constexpr walk::PlotTypes kPlotTypes{true};
#else
constexpr walk::PlotTypes kPlotTypes{false};
#endif

// Walks this long take over a second to write (a JSON frame ~50 µs): they show progress.
constexpr size_t kProgressFrames = 20000;

// --plot FILE: the joint-angle plot, SVG written by the solver, PNG by walk_plot_png.
std::string plot_contents(const walk::Timeline& timeline, const std::string& path) {
  const walk::Drawing scene = walk::plot_scene(timeline);
#ifdef WALK_HAVE_PNG_PLOT
  if (path.ends_with(".png")) return walk::plot_png(scene);
#endif
  return walk::to_svg(scene);
}

int run(int argc, char** argv) {
  std::optional<walk::SolveOptions> parsed;
  try {
    parsed = walk::parse_solve_options(argc, argv, kPlotTypes);
  } catch (const walk::UsageError& e) {
    std::cerr << "walk-solve: " << e.what() << "\n";  // escaped and cut already
    return 2;
  }
  if (!parsed) return 0;  // --help
  const walk::SolveOptions& o = *parsed;
  // The lesson file, parsed once: its walk, then its worked examples and handout.
  std::optional<walk::Lesson> lesson;
  if (!o.walk.lesson.empty()) lesson = walk::load_lesson(o.walk.lesson);
  const walk::WalkSpec spec = walk::make_walk_spec(o.walk, lesson ? &lesson->walk : nullptr);
  const walk::Timeline timeline = walk::solve_walk(spec);
  const bool write_timeline = walk::writes_timeline(o);
  // A long write shows a bar on a terminal (a JSON at the frame cap takes ~12 s); into a
  // pipe or a file, nothing: standard error stays the refusals' and the drift's.
  std::optional<walk::ProgressBar> bar;
  if (write_timeline && timeline.frames.size() >= kProgressFrames && isatty(STDERR_FILENO)) {
    bar.emplace("walk-solve", static_cast<int>(timeline.frames.size()), walk::ProgressStyle::Bar,
                stderr);
  }
  const walk::TimelineFormat& format = walk::timeline_format(o.format);
  const std::string label(format.progress_label);
  const walk::WriteProgress progress = [&](int frame) {
    if (bar) bar->update(frame, 0.0, label);
  };
  std::string text = write_timeline ? format.write(timeline, progress) : std::string();
  if (bar) {
    bar->update(static_cast<int>(timeline.frames.size()) - 1, 1.0, label);
    bar->finish();
  }
  // Every file's contents first, then all of them or none (output_set.h).
  walk::OutputSet files;
  // The timeline goes to the file or to standard output: moved, as a copy was 0.3 GB at
  // the frame cap.
  std::string printed;
  if (o.output.empty()) {
    printed = std::move(text);
  } else {
    files.add(o.output, std::move(text));
  }
  if (!o.plot.empty()) files.add(o.plot, plot_contents(timeline, o.plot));
  files.check_all();  // before anything is printed, too
  walk::write_standard_output(printed);
  if (o.report) {
    const bool timeline_on_stdout = write_timeline && o.output.empty();
    (timeline_on_stdout ? std::cerr : std::cout) << walk::compare_gaits(spec);
  }
  if (spec.ik == walk::IkMode::Seed) {
    std::cerr << "walk-solve: seed mode drift: largest miss of a target or jump into rest "
              << timeline.max_drift << " L (see the JSON spans for each state)\n";
  }
  int status = 0;
  if (lesson) {
    status = walk::run_lesson_command(o.lesson, *lesson, timeline,
                                      write_timeline ? std::cerr : std::cout);
  }
  // Last, so that a bad lesson or handout, or a standard output that took less than all it
  // was given, leaves no file either.
  walk::flush_standard_output();
  files.write_all();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  return walk::guarded_main("walk-solve", [&] { return run(argc, argv); });
}
