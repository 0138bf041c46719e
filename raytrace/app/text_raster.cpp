#include "raytrace/app/text_raster.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

#include "solver/base/utf8.h"

namespace walk::rt {

struct TextRaster::Library {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Library() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

TextRaster::TextRaster(std::unique_ptr<Library> library) : library_(std::move(library)) {}
TextRaster::~TextRaster() = default;

std::unique_ptr<TextRaster> TextRaster::load(const std::string& path) {
  auto library = std::make_unique<Library>();
  if (FT_Init_FreeType(&library->library) != 0) return nullptr;
  if (FT_New_Face(library->library, path.c_str(), 0, &library->face) != 0) return nullptr;
  return std::unique_ptr<TextRaster>(new TextRaster(std::move(library)));
}

int TextRaster::draw(Srgb8Image& image, int x, int y, std::string_view utf8, int px,
                     const std::array<uint8_t, 3>& colour) const {
  FT_Face face = library_->face;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::max(px, 1)));
  const int start = x;
  for (const char32_t c : decode_utf8(utf8)) {
    if (FT_Load_Char(face, c, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    const FT_Bitmap& bitmap = g->bitmap;
    for (int row = 0; row < static_cast<int>(bitmap.rows); ++row) {
      const int iy = y - g->bitmap_top + row;
      if (iy < 0 || iy >= image.height) continue;
      for (int col = 0; col < static_cast<int>(bitmap.width); ++col) {
        const int ix = x + g->bitmap_left + col;
        if (ix < 0 || ix >= image.width) continue;
        const int coverage = bitmap.buffer[row * bitmap.pitch + col];
        uint8_t* p = &image.rgb[(size_t(iy) * size_t(image.width) + size_t(ix)) * 3];
        // Blended in sRGB, as text on screen is: the glyph's grey levels were hinted so.
        for (int k = 0; k < 3; ++k) {
          p[k] = static_cast<uint8_t>((colour[k] * coverage + p[k] * (255 - coverage) + 127) / 255);
        }
      }
    }
    x += static_cast<int>(g->advance.x >> 6);
  }
  return x - start;
}

int TextRaster::width(std::string_view utf8, int px) const {
  FT_Face face = library_->face;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::max(px, 1)));
  int w = 0;
  for (const char32_t c : decode_utf8(utf8)) {
    if (FT_Load_Char(face, c, FT_LOAD_DEFAULT) == 0)
      w += static_cast<int>(face->glyph->advance.x >> 6);
  }
  return w;
}

}  // namespace walk::rt
