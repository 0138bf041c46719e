#include "solver/cli/walk_options.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "solver/base/enum_names.h"
#include "solver/base/input_error.h"
#include "solver/course/lesson.h"
#include "solver/io/standard_output.h"

namespace walk {

void add_walk_options(CLI::App& app, WalkOptions& options) {
  auto given = [](bool& flag) { return [&flag](const std::string&) { flag = true; }; };
  check_name(app.add_option("--figure", options.figure,
                            "the figure that walks (with --gait natural: stick unless given)"),
             figure_names(), "figure")
      ->capture_default_str()
      ->each(given(options.figure_given));
  check_range(app.add_option("--steps", options.steps, "number of steps K"), 1, kMaxSteps)
      ->capture_default_str()
      ->each(given(options.steps_given));
  check_name(app.add_option("--ik", options.ik,
                            "exact: each frame solved; seed: the paper's one step a frame"),
             names(kIkModeNames), "IK mode")
      ->capture_default_str()
      ->each(given(options.ik_given));
  check_name(app.add_option("--fall", options.fall, "quadratic: eq. 8; pendulum: gravity"),
             names(kFallModelNames), "fall model")
      ->capture_default_str()
      ->each(given(options.fall_given));
  check_name(app.add_option("--gait", options.gait,
                            "seed: the paper's four states; natural: a person's walk "
                            "(two-kneed figures, docs/natural.md)"),
             names(kGaitNames), "gait")
      ->capture_default_str()
      ->each(given(options.gait_given));
  app.add_option("--set", options.sets, "NAME=VALUE, a parameter in its written unit (repeatable)");
  check_not_empty(app.add_option("--lesson", options.lesson, "a lesson TOML whose walk to use"));
}

void add_frame_options(CLI::App& app, std::optional<int>& frame, std::optional<std::string>& at) {
  // Far above any walk's frame count (kMaxSteps steps of four states of at most 10000
  // frames); the walk itself says how many it has.
  constexpr double kMaxFrame = 1 << 30;
  auto* frame_option =
      check_range(app.add_option("--frame", frame, "the frame K to show, from 0"), 0, kMaxFrame);
  app.add_option("--at", at,
                 "STATE:FRACTION[:STEP], e.g. step:0.5 (mid-stride, first step) or pullup:1:1")
      ->excludes(frame_option)
      ->each([](const std::string& text) {
        try {
          parse_state_at(text);
        } catch (const InputError& e) {
          // parse_state's "unknown state" does not say where the state was written.
          const std::string message = e.what();
          throw InputError(message.rfind("--at ", 0) == 0
                               ? message
                               : "--at " + quoted_text(text) + ": " + message);
        }
      });
}

CLI::Option* add_size_option(CLI::App& app, int& width, int& height, SideLimits limits,
                             const std::string& description) {
  auto* option = app.add_option_function<std::string>(
      "--size",
      [&width, &height, limits](const std::string& text) {
        const ImageSize size = parse_image_size("--size", text, limits);
        width = size.width;
        height = size.height;
      },
      description);
  option->type_name("WxH")->default_str(std::to_string(width) + "x" + std::to_string(height));
  option->check(CLI::Validator(
      [limits](std::string& text) {
        parse_image_size("--size", text, limits);  // throws InputError
        return std::string();
      },
      "each side in [" + std::to_string(limits.min_side) + ", " + std::to_string(limits.max_side) +
          "]"));
  return option;
}

WalkSpec make_walk_spec(const WalkOptions& options) {
  if (options.lesson.empty()) return make_walk_spec(options, nullptr);
  const WalkSpec lesson_walk = load_lesson(options.lesson).walk;
  return make_walk_spec(options, &lesson_walk);
}

WalkSpec make_walk_spec(const WalkOptions& options, const WalkSpec* lesson_walk) {
  WalkSpec spec;
  if (lesson_walk != nullptr) {
    spec = *lesson_walk;
    if (options.figure_given) {
      spec.figure = parse_figure(options.figure);
      spec.params = default_params(spec.figure);
    }
  } else {
    // The natural gait needs a knee in each leg: asked for alone it walks the stick person,
    // the figure it is a person's walk for, rather than refusing the default monster.
    const bool natural_alone = !options.figure_given && parse_gait(options.gait) == Gait::Natural;
    spec.figure = natural_alone ? FigureKind::Stick : parse_figure(options.figure);
    spec.params = default_params(spec.figure);
  }
  const bool no_lesson = lesson_walk == nullptr;
  if (options.steps_given || no_lesson) spec.steps = options.steps;
  if (options.ik_given || no_lesson) spec.ik = parse_ik_mode(options.ik);
  if (options.fall_given || no_lesson) spec.fall = parse_fall_model(options.fall);
  if (options.gait_given || no_lesson) spec.gait = parse_gait(options.gait);
  for (const std::string& assignment : options.sets) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--set " + quoted_text(assignment) +
                       " is not NAME=VALUE (e.g. --set theta1=35)");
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
  const CheckedStandardOutput standard_output;
  try {
    const int status = body();
    flush_standard_output();  // a full disk or a closed stdout is a failure, not exit 0
    return status;
  } catch (const InputError& e) {
    // Messages quote user text already; escaping the whole line once more keeps any that a
    // library wrote (an OS error naming a path) to one line too.
    std::cerr << program << ": " << escaped_text(e.what(), kMaxMessageLength) << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << escaped_text(e.what(), kMaxMessageLength)
              << '\n';
    return 1;
  }
}

}  // namespace walk
