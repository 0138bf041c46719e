// The options every CLI shares to say which walk: --figure, --steps, --ik, --fall,
// --set NAME=VALUE and --lesson. walk-solve, walk-render and walk-preview all use these,
// so the three read a walk the same way.
#pragma once

#include <functional>
#include <string>
#include <vector>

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
  std::vector<std::string> sets;  // NAME=VALUE
  std::string lesson;             // a lesson file whose walk to use (figure, params, steps)
  bool figure_given = false, steps_given = false, ik_given = false, fall_given = false;
};

// Adds the options to a CLI11 app (header-only CLI11 is included only in the .h's users).
void add_walk_options(CLI::App& app, WalkOptions& options);

// Turns parsed options into a WalkSpec: the figure's defaults, then the lesson's walk (if
// any), then each --set in order. Throws InputError naming the bad option.
WalkSpec make_walk_spec(const WalkOptions& options);

// Every CLI's main(): runs `body`, turning an InputError into its one-line message and exit
// status 2, and anything unexpected into "internal error" and status 1 — never a crash.
int guarded_main(const char* program, const std::function<int()>& body);

}  // namespace walk
