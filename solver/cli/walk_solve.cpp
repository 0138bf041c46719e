// walk-solve: the solver on the command line. Writes the timeline as CSV, JSON or BVH.
//
//   walk-solve [--lesson F] [--figure NAME] [--steps K] [--ik exact|seed]
//              [--fall pendulum|quadratic] [--set NAME=VALUE]... [--format csv|json|bvh] [-o FILE]
//              [--example ID] [--handout DIR] [--plot FILE.svg|FILE.png] [--report]
// With --lesson it also checks the lesson's worked examples (solver/lesson_command.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "solver/cli/lesson_command.h"
#include "solver/cli/option_checks.h"
#include "solver/cli/output_set.h"
#include "solver/cli/walk_options.h"
#include "solver/io/bvh.h"
#include "solver/io/export.h"
#include "solver/io/gait_compare.h"
#include "solver/io/plot.h"
#include "solver/model/input_error.h"
#include "solver/model/state_machine.h"
#ifdef WALK_HAVE_PNG_PLOT
#include "solver/io/plot_png.h"
#endif

namespace {

std::string parameter_help() {
  std::string text = "Parameters for --set NAME=VALUE (unit, allowed range, meaning):\n";
  for (const auto& spec : walk::param_specs()) {
    std::string name = spec.name;
    name.resize(std::max<size_t>(name.size(), 15), ' ');
    text += "  " + name + walk::range_text(spec) + ": " + spec.meaning + "\n";
  }
  return text;
}

#ifdef WALK_HAVE_PNG_PLOT
constexpr bool kPngPlots = true;
constexpr const char* kPlotTypes = ".svg or .png";
#else
constexpr bool kPngPlots = false;
constexpr const char* kPlotTypes = ".svg (this build has no librsvg/cairo for .png)";
#endif

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// --plot FILE: the joint-angle plot, SVG written by the solver, PNG by walk_plot_png.
std::string plot_contents(const walk::Timeline& timeline, const std::string& path) {
  const walk::PlotScene scene = walk::plot_scene(timeline);
#ifdef WALK_HAVE_PNG_PLOT
  if (ends_with(path, ".png")) return walk::plot_png(scene);
#endif
  return walk::to_svg(scene);
}

int run(int argc, char** argv) {
  CLI::App app{
      "walk-solve: solve a walk cycle (the seed's IK state machine) and write its timeline.\n"
      "Every frame: state, swing leg, t, alpha, joint angles and positions, IK diagnostics."};
  app.footer(parameter_help());
  walk::WalkOptions options;
  walk::add_walk_options(app, options);
  std::string format = "csv";
  std::string output;
  walk::check_name(
      app.add_option("--format", format,
                     "the timeline's format; bvh is for Blender (File > Import > Motion Capture)"),
      {"csv", "json", "bvh"}, "format")
      ->capture_default_str();
  walk::check_not_empty(
      app.add_option("-o,--output", output, "output file (default: standard output)"));
  std::string plot;
  walk::check_not_empty(
      app.add_option("--plot", plot,
                     "also draw the joint-angle curves to FILE (" + std::string(kPlotTypes) + ")")
          ->check(CLI::Validator(
              [](std::string& path) {
                const bool ok = ends_with(path, ".svg") || (kPngPlots && ends_with(path, ".png"));
                return ok ? std::string() : walk::quoted_text(path) + " must end in " + kPlotTypes;
              },
              "FILE")));
  bool report = false;
  app.add_flag("--report", report, "print a gait report beside the values of adult walking");
  walk::LessonCommand lesson_command;
  walk::add_lesson_options(app, lesson_command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    // CLI11's messages quote the value as given: escape it (a newline, ESC).
    std::cerr << "walk-solve: " << walk::escaped_text(e.what(), walk::kMaxMessageLength)
              << " (see walk-solve --help)\n";
    return 2;
  }
  const walk::WalkSpec spec = walk::make_walk_spec(options);
  const walk::Timeline timeline = walk::solve_walk(spec);
  // With --lesson alone, standard output gets the examples' report instead of the timeline.
  const bool lesson_mode = !options.lesson.empty();
  // So does --report or --plot alone: the timeline is then written only when asked for.
  const bool write_timeline =
      (!lesson_mode && !report && plot.empty()) || !output.empty() || app.count("--format") > 0;
  const std::string text = !write_timeline    ? std::string()
                           : format == "json" ? walk::to_json(timeline)
                           : format == "bvh"  ? walk::to_bvh(timeline)
                                              : walk::to_csv(timeline);
  // Every file's contents first, then all of them or none (output_set.h).
  walk::OutputSet files;
  if (!output.empty()) files.add(output, text);
  if (!plot.empty()) files.add(plot, plot_contents(timeline, plot));
  files.check_all();  // before anything is printed, too
  if (output.empty()) std::cout << text;
  if (report) {
    const bool timeline_on_stdout = write_timeline && output.empty();
    (timeline_on_stdout ? std::cerr : std::cout) << walk::compare_gaits(spec);
  }
  if (spec.ik == walk::IkMode::Seed) {
    std::cerr << "walk-solve: seed mode drift: largest miss of a target or jump into rest "
              << timeline.max_drift << " L (see the JSON spans for each state)\n";
  }
  int status = 0;
  if (lesson_mode) {
    lesson_command.lesson = options.lesson;
    status =
        walk::run_lesson_command(lesson_command, timeline, write_timeline ? std::cerr : std::cout);
  }
  // Last, so that a bad lesson or handout leaves no file either.
  files.write_all();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  return walk::guarded_main("walk-solve", [&] { return run(argc, argv); });
}
