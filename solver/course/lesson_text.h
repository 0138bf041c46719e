// A lesson file's bytes, read and checked before the TOML parser sees them: toml++ 3.3 reads
// past what it can handle in hostile input (a number followed by a non-ASCII character,
// `theta1 = 40°`, reaches its TOML_UNREACHABLE), so what it is given is bounded and plain.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace walk {

// A lesson is a few kB; far above any real one, and a bound on what a file makes us hold.
inline constexpr size_t kMaxLessonBytes = size_t{1} << 20;

// The file's text. Refuses (InputError, one line naming the path) an empty name, a path
// that is not a regular file (a folder, a FIFO that would block the read, a device) and a
// file over kMaxLessonBytes.
std::string read_lesson_text(const std::string& path);

// Refuses, with "PATH:LINE:COLUMN: ...", text that is not UTF-8 and any non-ASCII character
// outside a string or a comment (TOML allows none there). A leading byte-order mark is fine.
void check_lesson_text(const std::string& path, std::string_view text);

}  // namespace walk
