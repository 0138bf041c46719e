#include "tests/fuzz/readers.h"

#include <fstream>

#include "solver/base/input_error.h"
#include "solver/cli/solve_options.h"
#include "solver/cli/walk_options.h"
#include "solver/course/lesson.h"
#if WALK_HAVE_RENDER
#include "raytrace/app/options.h"
#include "raytrace/app/scene_json.h"
#endif
#if WALK_HAVE_PREVIEW
#include "preview/options.h"
#endif

namespace walk::fuzz {

namespace {

// Runs `read`; an InputError is the promised refusal, anything else escapes.
template <typename Read>
bool accepted(const Read& read) {
  try {
    read();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// argv as the programs get it: pointers into `arguments`, which must outlive it.
std::vector<char*> argv_of(const char* program, std::vector<std::string>& arguments) {
  arguments.insert(arguments.begin(), program);
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  return argv;
}

void solve_without_lesson(WalkOptions walk) {
  walk.lesson.clear();
  make_walk_spec(walk);
}

}  // namespace

std::vector<std::string> split_arguments(std::string_view text) {
  std::vector<std::string> arguments;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    arguments.emplace_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return arguments;
}

bool feed_lesson(std::string_view text, const std::string& scratch_path) {
  std::ofstream(scratch_path, std::ios::binary | std::ios::trunc)
      .write(text.data(), static_cast<std::streamsize>(text.size()));
  return accepted([&] { load_lesson(scratch_path); });
}

bool feed_scene([[maybe_unused]] std::string_view text) {
#if WALK_HAVE_RENDER
  return accepted([&] { rt::scene_from_json(text, "fuzz.json"); });
#else
  return false;
#endif
}

bool feed_solve_args(std::string_view text) {
  std::vector<std::string> arguments = split_arguments(text);
  std::vector<char*> argv = argv_of("walk-solve", arguments);
  return accepted([&] {
    // With --plot FILE.png allowed, as a build with librsvg/cairo has it.
    const auto options =
        parse_solve_options(static_cast<int>(argv.size()) - 1, argv.data(), PlotTypes{true});
    if (options) solve_without_lesson(options->walk);
  });
}

bool feed_render_args([[maybe_unused]] std::string_view text) {
#if WALK_HAVE_RENDER
  std::vector<std::string> arguments = split_arguments(text);
  std::vector<char*> argv = argv_of("walk-render", arguments);
  return accepted([&] {
    const auto options = rt::parse_options(static_cast<int>(argv.size()) - 1, argv.data());
    if (options) solve_without_lesson(options->walk);
  });
#else
  return false;
#endif
}

bool feed_preview_args([[maybe_unused]] std::string_view text) {
#if WALK_HAVE_PREVIEW
  std::vector<std::string> arguments = split_arguments(text);
  std::vector<char*> argv = argv_of("walk-preview", arguments);
  return accepted([&] {
    const preview::PreviewOptions options =
        preview::parse_options(static_cast<int>(argv.size()) - 1, argv.data());
    if (!options.help_shown) solve_without_lesson(options.walk);
  });
#else
  return false;
#endif
}

}  // namespace walk::fuzz
