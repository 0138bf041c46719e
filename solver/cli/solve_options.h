// walk-solve's command line: the shared walk options (walk_options.h), the lesson command's
// (lesson_command.h) and walk-solve's own: --format, -o, --plot, --report. Parsed here, not
// in main(), so that the fuzzer (tests/fuzz/solve_args_fuzz.cpp) reaches every check.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "solver/base/input_error.h"
#include "solver/cli/lesson_command.h"
#include "solver/cli/walk_options.h"
#include "solver/io/export.h"

namespace walk {

// One format walk-solve writes a timeline in: --format's name for it, its writer, and what
// a long write's progress bar says. A new format is its writer (solver/io) and a row here.
struct TimelineFormat {
  std::string_view name;  // "csv"
  // The bar's label, "writing the CSV, frame" (a writer without progress shows it at the end).
  std::string_view progress_label;
  std::string (*write)(const Timeline& timeline, const WriteProgress& progress);
};

// Every timeline format, in the order --format lists them; the first is the default.
std::span<const TimelineFormat> timeline_formats();
// The row of --format `name` (one parse_solve_options accepted); throws InputError for
// another.
const TimelineFormat& timeline_format(std::string_view name);

struct SolveOptions {
  WalkOptions walk;
  LessonCommand lesson;        // its lesson is walk.lesson (one --lesson for both)
  std::string format = "csv";  // a timeline_formats() name
  bool format_given = false;
  std::string output;  // -o; empty: standard output
  std::string plot;    // --plot; empty: none
  bool report = false;
};

// What --plot may write: SVG always, PNG only when walk-solve links walk_plot_png.
struct PlotTypes {
  bool png = false;
};

// A command line CLI11 refused. what() is the whole line walk-solve prints after
// "walk-solve: " (the value escaped, with a pointer to --help); an InputError, so exit 2.
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

// Parses walk-solve's arguments. Returns nothing when --help was asked for (its text is
// printed on standard output). Throws UsageError for what CLI11 refuses, InputError for what
// the checks refuse (a range, an empty value), each naming the option.
std::optional<SolveOptions> parse_solve_options(int argc, char** argv, PlotTypes plot_types);

// Whether the timeline itself is written: with --lesson, --report or --plot alone, standard
// output gets their report instead, and the timeline only when -o or --format asks for it.
bool writes_timeline(const SolveOptions& options);

}  // namespace walk
