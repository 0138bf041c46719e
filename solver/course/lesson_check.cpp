#include "solver/course/lesson_check.h"

#include <cmath>
#include <map>
#include <memory>

#include "solver/base/input_error.h"
#include "solver/course/probe.h"
#include "solver/model/state_machine.h"

namespace walk {

namespace {

// Two walks are the same walk when every setting and parameter is; examples share the
// lesson's walk, so a lesson solves only a handful of timelines.
std::string walk_key(const WalkSpec& spec) {
  std::string key = std::string(figure_name(spec.figure)) + "|" + gait_name(spec.gait) + "|" +
                    ik_mode_name(spec.ik) + "|" + fall_model_name(spec.fall) + "|" +
                    std::to_string(spec.steps);
  for (const ParamSpec& p : param_specs()) {
    key += '|';  // (appending a char, not "|" + …, also keeps GCC 12's -Wrestrict quiet)
    key += full_number(p.get(spec.params));
  }
  return key;
}

class SolveCache {
 public:
  const Timeline& operator()(const WalkSpec& spec) {
    auto& slot = cache_[walk_key(spec)];
    if (!slot) slot = std::make_unique<Timeline>(solve_walk(spec));
    return *slot;
  }

 private:
  std::map<std::string, std::unique_ptr<Timeline>> cache_;
};

}  // namespace

LessonReport check_lesson(const Lesson& lesson, const std::string& only) {
  LessonReport report;
  SolveCache cache;
  const SolveWalk solve = [&cache](const WalkSpec& spec) -> const Timeline& { return cache(spec); };
  for (const LessonExample& example : lesson.examples) {
    if (!only.empty() && example.id != only) continue;
    ExampleResult r;
    r.example = &example;
    r.actual = NAN;
    try {
      r.walk = lesson.example_walk(example);
      r.actual = evaluate_probe(parse_probe(example.probe), r.walk, solve);
      r.passed = std::abs(r.actual - example.expected) <= example.tolerance;
    } catch (const InputError& e) {
      r.error = escaped_text(lesson.path, kMaxPathShown) + ":" + std::to_string(example.line) +
                ": example " + quoted_text(example.id) + ": " + e.what();
    }
    (r.passed ? report.passed : report.failed)++;
    report.results.push_back(std::move(r));
  }
  if (!only.empty() && report.results.empty()) {
    std::vector<std::string> ids;
    for (const LessonExample& e : lesson.examples) ids.push_back(e.id);
    std::string message =
        escaped_text(lesson.path, kMaxPathShown) + ": no example with id " + quoted_text(only);
    const std::string guess = nearest_name(only, ids);
    if (!guess.empty()) message += "; did you mean '" + guess + "'?";
    throw InputError(message);
  }
  return report;
}

std::string format_report(const Lesson& lesson, const LessonReport& report) {
  // Every string from the lesson file is escaped as an error message's are: a unit of
  // "\x1b[2J…\nwalk-solve: all passed" must not clear the terminal or forge a line here.
  auto shown = [](std::string_view text) { return escaped_text(text, kMaxMessageLength); };
  std::string text;
  for (const ExampleResult& r : report.results) {
    const LessonExample& e = *r.example;
    const std::string unit = e.unit.empty() ? "" : " " + shown(e.unit);
    text += r.passed ? "passed  " : "FAILED  ";
    text += shown(e.id) + "  " + shown(e.probe);
    if (!r.error.empty()) {
      text += ": " + shown(r.error);
    } else {
      text += " = " + full_number(r.actual) + unit + " (expected " + full_number(e.expected) +
              unit + ", tolerance " + full_number(e.tolerance) + ")";
    }
    if (!r.passed && !e.solver_bug.empty()) {
      text += " [known solver bug: " + shown(e.solver_bug) + "]";
    }
    text += "\n";
  }
  text += escaped_text(lesson.path, kMaxPathShown) + ": " + std::to_string(report.passed) + " of " +
          std::to_string(report.results.size()) + " worked examples passed";
  text += report.failed ? ", " + std::to_string(report.failed) + " failed\n" : "\n";
  return text;
}

}  // namespace walk
