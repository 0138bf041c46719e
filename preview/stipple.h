// A drawing's dashes as OpenGL's line stipple has them, so the class view draws a dashed
// curve of walk::Drawing (the live plot) as the SVG plot dashes it.
#pragma once

#include <cstdint>
#include <vector>

namespace preview {

// A dash pattern as OpenGL's line stipple has it: 16 bits, each `factor` pixels long.
struct Stipple {
  std::uint16_t pattern = 0xffff;  // solid
  int factor = 1;
};
// The stipple nearest a dash array (on, off, on, off … in pixels; empty: solid).
Stipple stipple_of(const std::vector<double>& dash);

}  // namespace preview
