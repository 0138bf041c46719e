// The options every CLI shares to say which walk: --figure, --steps, --ik, --fall, --gait,
// --set NAME=VALUE and --lesson. walk-solve, walk-render and walk-preview all use these,
// so the three read a walk the same way. walk-render and walk-preview also share how they
// say which frame (--frame K | --at STATE:FRACTION[:STEP]) and how big (--size WxH).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "solver/cli/option_checks.h"
#include "solver/model/timeline.h"

namespace CLI {
class App;
}

namespace walk {

struct WalkOptions {
  std::string figure = "monster";
  int steps = 2;
  std::string ik = "exact";
  std::string fall = "quadratic";
  std::string gait = "seed";
  std::vector<std::string> sets;  // NAME=VALUE
  std::string lesson;             // a lesson file whose walk to use (figure, params, steps)
  bool figure_given = false, steps_given = false, ik_given = false, fall_given = false,
       gait_given = false;
};

// Adds the options to a CLI11 app (header-only CLI11 is included only in the .h's users).
void add_walk_options(CLI::App& app, WalkOptions& options);

// --frame K (from 0) or --at STATE:FRACTION[:STEP], not both. A bad --at is the InputError of
// parse_state_at; whether the frame exists is known only once the walk is solved.
void add_frame_options(CLI::App& app, std::optional<int>& frame, std::optional<std::string>& at);

// --size WxH into width and height (their values are the default --help shows), each side
// in `limits`. Returns the option, so a program can ask whether it was given.
CLI::Option* add_size_option(CLI::App& app, int& width, int& height, SideLimits limits,
                             const std::string& description);

// Turns parsed options into a WalkSpec: the figure's defaults, then the lesson's walk (if
// any), then each --set in order. Throws InputError naming the bad option.
WalkSpec make_walk_spec(const WalkOptions& options);

// The same, with the walk of the lesson --lesson names already loaded (`lesson_walk`, its
// Lesson::walk; null without --lesson): for a program that reads the lesson for more than
// its walk, so that it parses the file once.
WalkSpec make_walk_spec(const WalkOptions& options, const WalkSpec* lesson_walk);

// Every CLI's main(): runs `body`, turning an InputError into its one-line message and exit
// status 2, and anything unexpected into "internal error" and status 1 — never a crash.
int guarded_main(const char* program, const std::function<int()>& body);

}  // namespace walk
