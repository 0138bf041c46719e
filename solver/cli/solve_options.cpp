#include "solver/cli/solve_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <vector>

#include "solver/io/bvh.h"
#include "solver/io/trc.h"
#include "solver/model/params.h"

namespace walk {

namespace {

constexpr TimelineFormat kTimelineFormats[] = {
    {"csv", "writing the CSV, frame", to_csv},
    {"json", "writing the JSON, frame", to_json},
    {"bvh", "writing the BVH, frame",
     [](const Timeline& timeline, const WriteProgress& /*progress: one pass, quick*/) {
       return to_bvh(timeline);
     }},
    {"trc", "writing the TRC, frame", to_trc},
};

std::vector<std::string> timeline_format_names() {
  std::vector<std::string> names;
  for (const TimelineFormat& format : kTimelineFormats) names.emplace_back(format.name);
  return names;
}

std::string parameter_help() {
  std::string text = "Parameters for --set NAME=VALUE (unit, allowed range, meaning):\n";
  for (const auto& spec : param_specs()) {
    std::string name = spec.name;
    name.resize(std::max<size_t>(name.size(), 15), ' ');
    text += "  " + name + range_text(spec) + ": " + spec.meaning + "\n";
  }
  return text;
}

}  // namespace

std::span<const TimelineFormat> timeline_formats() {
  return kTimelineFormats;
}

const TimelineFormat& timeline_format(std::string_view name) {
  for (const TimelineFormat& format : kTimelineFormats) {
    if (format.name == name) return format;
  }
  throw InputError("--format: unknown timeline format " + quoted_text(std::string(name)));
}

std::optional<SolveOptions> parse_solve_options(int argc, char** argv, PlotTypes plot_types) {
  CLI::App app{
      "walk-solve: solve a walk cycle (the seed's IK state machine) and write its timeline.\n"
      "Every frame: state, swing leg, t, alpha, joint angles and positions, IK diagnostics."};
  app.footer(parameter_help());
  SolveOptions o;
  add_walk_options(app, o.walk);
  check_name(app.add_option("--format", o.format,
                            "the timeline's format; bvh is for Blender (File > Import > Motion "
                            "Capture), trc (a natural walk's gait-lab markers) for OpenSim"),
             timeline_format_names(), "format")
      ->capture_default_str();
  check_not_empty(
      app.add_option("-o,--output", o.output, "output file (default: standard output)"));
  const std::string types =
      plot_types.png ? ".svg or .png" : ".svg (this build has no librsvg/cairo for .png)";
  check_not_empty(
      app.add_option("--plot", o.plot, "also draw the joint-angle curves to FILE (" + types + ")")
          ->check(CLI::Validator(
              [=](std::string& path) {
                const bool ok =
                    path.ends_with(".svg") || (plot_types.png && path.ends_with(".png"));
                return ok ? std::string() : quoted_text(path) + " must end in " + types;
              },
              "FILE")));
  app.add_flag("--report", o.report, "print a gait report beside the values of adult walking");
  add_lesson_options(app, o.lesson);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    // CLI11's messages quote the value as given: escape it (a newline, ESC).
    throw UsageError(escaped_text(e.what(), kMaxMessageLength) + " (see walk-solve --help)");
  }
  o.format_given = app.count("--format") > 0;
  o.lesson.lesson = o.walk.lesson;
  return o;
}

bool writes_timeline(const SolveOptions& options) {
  const bool lesson_mode = !options.walk.lesson.empty();
  return (!lesson_mode && !options.report && options.plot.empty()) || !options.output.empty() ||
         options.format_given;
}

}  // namespace walk
