#include "preview/gl/text.h"

#include "preview/glyphs.h"

#include "solver/base/utf8.h"

#include <GL/freeglut.h>
#include <GL/gl.h>

#include <cmath>
#include <unordered_map>
#include <vector>

#if WALK_PREVIEW_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#endif

namespace preview {

namespace {

// GLUT's monospaced stroke font: always there, ASCII only (Greek spelled out).
class StrokeText final : public TextRenderer {
 public:
  void draw(double x, double y, std::string_view utf8, double px, const Rgb& colour,
            float opacity) const override {
    const std::string ascii = transliterate(utf8);
    const double scale = px / kEm;
    glColor4f(colour[0], colour[1], colour[2], opacity);
    glLineWidth(static_cast<float>(std::max(1.5, px / 14)));
    glPushMatrix();
    glTranslated(x, y, 0);
    glScaled(scale, -scale, 1);  // the font's y is up; the screen's is down
    for (char c : ascii) glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, c);
    glPopMatrix();
  }
  double width(std::string_view utf8, double px) const override {
    return static_cast<double>(transliterate(utf8).size()) * kAdvance * px / kEm;
  }
  const char* kind() const override { return "GLUT stroke font"; }

 private:
  static constexpr double kEm = 150.0, kAdvance = 104.76;
  static std::string transliterate(std::string_view utf8) {
    static const std::unordered_map<char32_t, const char*> words = {
        {U'α', "a"},   {U'β', "b"},    {U'θ', "th"}, {U'ζ', "z"},   {U'σ', "s"},
        {U'κ', "k"},   {U'°', " deg"}, {U'·', "-"},  {U'₁', "1"},   {U'−', "-"},
        {U'–', "-"},   {U'→', ">"},    {U'←', "<"},  {U'↑', "^"},   {U'↓', "v"},
        {U'∞', "inf"}, {U'⎡', "["},    {U'⎣', "["},  {U'⎤', "]"},   {U'⎦', "]"},
        {U'δ', "d"},   {U'⁺', "+"},    {U'ẋ', "x'"}, {U'ẍ', "x''"}, {U'²', "^2"}};
    std::string out;
    for (char32_t c : walk::decode_utf8(utf8)) {
      if (c < 0x80) {
        out += static_cast<char>(c);
      } else if (const auto it = words.find(c); it != words.end()) {
        out += it->second;
      } else {
        out += '?';
      }
    }
    return out;
  }
};

#if WALK_PREVIEW_FREETYPE
constexpr int kAtlasPx = 48;  // glyphs are drawn scaled from this size (mipmapped)

struct Glyph {
  float u0, v0, u1, v1;  // in the atlas
  int width, height;     // bitmap size, px at kAtlasPx
  int left, top;         // bearing from the pen position
  double advance;        // px at kAtlasPx
};

class AtlasText final : public TextRenderer {
 public:
  static std::unique_ptr<AtlasText> load() {
    FT_Library library;
    if (FT_Init_FreeType(&library)) return nullptr;
    FT_Face face;
    if (FT_New_Face(library, kAtlasFontPath, 0, &face)) {
      FT_Done_FreeType(library);
      return nullptr;
    }
    FT_Set_Pixel_Sizes(face, 0, kAtlasPx);
    const std::u32string& codes = drawable_characters();  // preview/glyphs.h
    auto text = std::unique_ptr<AtlasText>(new AtlasText);
    text->build(face, codes);
    FT_Done_Face(face);
    FT_Done_FreeType(library);
    return text;
  }
  ~AtlasText() override { glDeleteTextures(1, &texture_); }

  void draw(double x, double y, std::string_view utf8, double px, const Rgb& colour,
            float opacity) const override {
    const double scale = px / kAtlasPx;
    // On a whole pixel row: a thin horizontal stroke (the minus of the ruler's "−1 m", a
    // pixel tall at 10 px) on a fractional baseline was spread over two rows at half
    // strength and read "1 m" at 640x480.
    y = std::round(y);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(colour[0], colour[1], colour[2], opacity);
    glBegin(GL_QUADS);
    for (char32_t c : walk::decode_utf8(utf8)) {
      const Glyph& g = glyph(c);
      const double gx = x + g.left * scale, gy = y - g.top * scale;
      const double gw = g.width * scale, gh = g.height * scale;
      glTexCoord2f(g.u0, g.v0);
      glVertex2d(gx, gy);
      glTexCoord2f(g.u1, g.v0);
      glVertex2d(gx + gw, gy);
      glTexCoord2f(g.u1, g.v1);
      glVertex2d(gx + gw, gy + gh);
      glTexCoord2f(g.u0, g.v1);
      glVertex2d(gx, gy + gh);
      x += g.advance * scale;
    }
    glEnd();
    glDisable(GL_TEXTURE_2D);
  }
  double width(std::string_view utf8, double px) const override {
    double w = 0;
    for (char32_t c : walk::decode_utf8(utf8)) w += glyph(c).advance;
    return w * px / kAtlasPx;
  }
  const char* kind() const override { return "DejaVu Sans Mono (FreeType atlas)"; }

 private:
  AtlasText() = default;

  const Glyph& glyph(char32_t c) const {
    const auto it = glyphs_.find(c);
    return it != glyphs_.end() ? it->second : glyphs_.at(U'?');
  }

  void build(FT_Face face, const std::u32string& codes) {
    constexpr int kWidth = 1024, kPad = 2;
    std::vector<unsigned char> pixels;
    int pen_x = kPad, pen_y = kPad, row_height = 0, height = 0;
    struct Placed {
      char32_t code;
      Glyph glyph;
      int x, y;
      std::vector<unsigned char> bits;
    };
    std::vector<Placed> placed;
    for (char32_t code : codes) {
      if (FT_Load_Char(face, code, FT_LOAD_RENDER)) continue;
      const FT_GlyphSlot slot = face->glyph;
      const int w = static_cast<int>(slot->bitmap.width), h = static_cast<int>(slot->bitmap.rows);
      if (pen_x + w + kPad > kWidth) {
        pen_x = kPad;
        pen_y += row_height + kPad;
        row_height = 0;
      }
      Placed p{code,
               {0, 0, 0, 0, w, h, slot->bitmap_left, slot->bitmap_top,
                static_cast<double>(slot->advance.x) / 64.0},
               pen_x,
               pen_y,
               {}};
      for (int r = 0; r < h; ++r) {
        const unsigned char* row = slot->bitmap.buffer + r * slot->bitmap.pitch;
        p.bits.insert(p.bits.end(), row, row + w);
      }
      placed.push_back(std::move(p));
      pen_x += w + kPad;
      row_height = std::max(row_height, h);
      height = pen_y + row_height + kPad;
    }
    int atlas_height = 64;
    while (atlas_height < height) atlas_height *= 2;
    pixels.assign(static_cast<size_t>(kWidth) * atlas_height, 0);
    for (Placed& p : placed) {
      for (int r = 0; r < p.glyph.height; ++r) {
        std::copy_n(p.bits.begin() + r * p.glyph.width, p.glyph.width,
                    pixels.begin() + (p.y + r) * kWidth + p.x);
      }
      const auto u = [&](int x) { return static_cast<float>(x) / kWidth; };
      const auto v = [&](int y) {
        return static_cast<float>(y) / static_cast<float>(atlas_height);
      };
      p.glyph.u0 = u(p.x);
      p.glyph.v0 = v(p.y);
      p.glyph.u1 = u(p.x + p.glyph.width);
      p.glyph.v1 = v(p.y + p.glyph.height);
      glyphs_[p.code] = p.glyph;
    }
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, kWidth, atlas_height, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                 pixels.data());
  }

  std::unordered_map<char32_t, Glyph> glyphs_;
  GLuint texture_ = 0;
};
#endif

}  // namespace

std::unique_ptr<TextRenderer> make_text_renderer() {
#if WALK_PREVIEW_FREETYPE
  if (auto atlas = AtlasText::load()) return atlas;
#endif
  return std::make_unique<StrokeText>();
}

}  // namespace preview
