// Text drawn into 8-bit sRGB images (the strip's and the contact sheet's captions): DejaVu
// Sans rasterised glyph by glyph by FreeType and blended by its coverage. The class view
// draws its text through a GL texture atlas instead (preview/gl/text.cpp); what the two
// share is only FreeType's FT_Load_Char, so this is a rasterizer of its own.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace walk::rt {

inline constexpr const char* kCaptionFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// An 8-bit RGB image, top row first, to draw into.
struct Srgb8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width · height · 3
};

class TextRaster {
 public:
  // The font at `path`, or null when it (or FreeType) cannot load it.
  static std::unique_ptr<TextRaster> load(const std::string& path = kCaptionFont);
  ~TextRaster();
  TextRaster(const TextRaster&) = delete;
  TextRaster& operator=(const TextRaster&) = delete;

  // Draws `utf8` with its baseline starting at (x, y) (pixels, y down), `px` pixels to the
  // em, in `colour`; what falls outside the image is clipped. Returns the pen's advance.
  int draw(Srgb8Image& image, int x, int y, std::string_view utf8, int px,
           const std::array<uint8_t, 3>& colour) const;
  // How far `utf8` advances the pen at `px` pixels to the em.
  int width(std::string_view utf8, int px) const;

 private:
  struct Library;
  explicit TextRaster(std::unique_ptr<Library> library);
  std::unique_ptr<Library> library_;
};

}  // namespace walk::rt
