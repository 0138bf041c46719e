// The readers a hostile input reaches, each behind one function that the libFuzzer
// harnesses (tests/fuzz/*_fuzz.cpp) and the regression test (regressions_test.cpp) share.
// Each returns whether the input was accepted; a refusal the product promises (one line,
// walk::InputError, exit status 2) returns false. Anything else escapes: a crash or a
// sanitizer report, or an exception other than InputError, which the programs would turn
// into "internal error", exit status 1, where bad input must get status 2.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace walk::fuzz {

// The lesson loader reads only files: `text` is written to `scratch_path` first.
bool feed_lesson(std::string_view text, const std::string& scratch_path);

// The scene reader of walk-render --scene (a --dump-scene file).
bool feed_scene(std::string_view text);

// The PNG reader (walk::decode_png) that walk-render --resume runs on the files it finds:
// the header and text alone, then the pixels. A refusal must say why in one line, and what
// it accepts must be as large as it says; anything else throws std::logic_error.
bool feed_png(std::string_view bytes);

// A command line, one argument per line of `text` (argv[0] is the program's name). Each
// parses it as its program does, then turns the walk options into a walk (make_walk_spec),
// but with --lesson dropped: the lesson loader is fuzzed on its own, and a fuzzed path
// could name a device that never ends.
bool feed_solve_args(std::string_view text);    // walk-solve's parse_solve_options
bool feed_render_args(std::string_view text);   // walk-render's parse_options
bool feed_preview_args(std::string_view text);  // walk-preview's parse_options

// The arguments of `text`, one a line (a final newline ends the last one, adds none).
std::vector<std::string> split_arguments(std::string_view text);

}  // namespace walk::fuzz
