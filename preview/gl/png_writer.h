// Saves a picture as PNG through the one image writer walk-render uses too
// (solver/io/image_file.h): every write checked, read back before it replaces anything, so a
// failure (a full disk: "no space left writing ...") never leaves a half-written file; a
// symlink stays a link and a device a device.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace preview {

// `rgb` is 8-bit RGB, top row first. Throws walk::InputError naming the path on failure.
void write_png_atomically(const std::string& path, int width, int height,
                          const std::vector<std::uint8_t>& rgb);

// out/preview-<figure>-<state>-fNNNN.png, with -2, -3 ... so nothing is overwritten.
std::string next_screenshot_path(const std::string& folder, const std::string& stem);

}  // namespace preview
