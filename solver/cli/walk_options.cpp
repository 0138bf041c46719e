#include "solver/cli/walk_options.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "solver/course/lesson.h"
#include "solver/model/input_error.h"

namespace walk {

void add_walk_options(CLI::App& app, WalkOptions& options) {
  app.add_option("--figure", options.figure, "monster | monster2 | snowman | stick")
      ->each([&options](const std::string&) { options.figure_given = true; });
  app.add_option("--steps", options.steps,
                 "number of steps K, 1 to " + std::to_string(kMaxSteps) + " (default 2)")
      ->each([&options](const std::string&) { options.steps_given = true; });
  app.add_option("--ik", options.ik,
                 "exact (default: each frame solved) | seed (the paper's one step a frame)")
      ->each([&options](const std::string&) { options.ik_given = true; });
  app.add_option("--fall", options.fall, "quadratic (eq. 8, default) | pendulum (gravity)")
      ->each([&options](const std::string&) { options.fall_given = true; });
  app.add_option("--set", options.sets, "NAME=VALUE, a parameter in its written unit (repeatable)");
  app.add_option("--lesson", options.lesson, "a lesson TOML whose walk to use");
}

WalkSpec make_walk_spec(const WalkOptions& options) {
  WalkSpec spec;
  if (!options.lesson.empty()) {
    spec = load_lesson(options.lesson).walk;
    if (options.figure_given) {
      spec.figure = parse_figure(options.figure);
      spec.params = default_params(spec.figure);
    }
  } else {
    spec.figure = parse_figure(options.figure);
    spec.params = default_params(spec.figure);
  }
  if (options.steps_given || options.lesson.empty()) spec.steps = options.steps;
  if (options.ik_given || options.lesson.empty()) spec.ik = parse_ik_mode(options.ik);
  if (options.fall_given || options.lesson.empty()) spec.fall = parse_fall_model(options.fall);
  for (const std::string& assignment : options.sets) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--set '" + assignment + "' is not NAME=VALUE (e.g. --set theta1=35)");
    }
    set_param(spec.params, assignment.substr(0, equals), assignment.substr(equals + 1), "--set");
  }
  if (spec.steps < 1 || spec.steps > kMaxSteps) {
    throw InputError("--steps = " + std::to_string(spec.steps) + " is out of range; allowed [1, " +
                     std::to_string(kMaxSteps) + "]");
  }
  return spec;
}

int guarded_main(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace walk
