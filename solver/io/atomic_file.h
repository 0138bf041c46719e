// Every output file of the three programs is written here, atomically.
#pragma once

#include <string>
#include <string_view>

namespace walk {

// Writes `contents` to `path` atomically: to a temporary name in the same folder, then
// rename(2). A crash or an error never leaves a half-written file at `path`.
// Throws InputError naming the path when it cannot be written.
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace walk
