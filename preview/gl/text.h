// Text for a classroom: DejaVu Sans Mono rendered once by FreeType into a texture atlas
// (large, anti-aliased, with the Greek of the equations), or GLUT's stroke font when the
// font or FreeType is missing. Coordinates are window pixels with the origin top-left.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "preview/palette.h"

namespace preview {

class TextRenderer {
 public:
  virtual ~TextRenderer() = default;
  // Draws `utf8` with its baseline at y, `px` the font's size in pixels.
  virtual void draw(double x, double y, std::string_view utf8, double px, const Rgb& colour,
                    float opacity = 1.0f) const = 0;
  virtual double width(std::string_view utf8, double px) const = 0;
  virtual const char* kind() const = 0;
};

// Needs a current GL context.
std::unique_ptr<TextRenderer> make_text_renderer();

}  // namespace preview
