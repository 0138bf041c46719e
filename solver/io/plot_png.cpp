#include "solver/io/plot_png.h"

#include <ft2build.h>
#include <png.h>
#include <unistd.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "solver/model/input_error.h"

namespace walk {

namespace {

std::u32string decode_utf8(const std::string& s) {
  std::u32string out;
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int extra = b < 0x80 ? 0 : b < 0xE0 ? 1 : b < 0xF0 ? 2 : 3;
    char32_t code = extra == 0 ? b : b & (0x3F >> extra);
    for (int k = 1; k <= extra && i + k < s.size(); ++k) {
      code = (code << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    }
    out.push_back(code);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

// The two faces the plot uses, loaded once a plot and freed with it.
class Fonts {
 public:
  Fonts() {
    if (FT_Init_FreeType(&library_) != 0)
      throw InputError("cannot start FreeType for the PNG plot");
    regular_ = load("DejaVuSans.ttf");
    bold_ = load("DejaVuSans-Bold.ttf");
  }
  ~Fonts() {
    if (regular_) FT_Done_Face(regular_);
    if (bold_) FT_Done_Face(bold_);
    FT_Done_FreeType(library_);
  }
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;
  FT_Face face(bool bold) const { return bold ? bold_ : regular_; }

 private:
  FT_Face load(const std::string& file) {
    const std::string path = "/usr/share/fonts/truetype/dejavu/" + file;
    FT_Face face = nullptr;
    if (FT_New_Face(library_, path.c_str(), 0, &face) != 0) {
      throw InputError("cannot load the font " + path +
                       " for the PNG plot (install fonts-dejavu-core, or write an .svg)");
    }
    return face;
  }
  FT_Library library_ = nullptr;
  FT_Face regular_ = nullptr, bold_ = nullptr;
};

struct Colour {
  float r, g, b;
};
Colour colour(Rgb c) {
  return {static_cast<float>((c >> 16) & 0xff) / 255.0f,
          static_cast<float>((c >> 8) & 0xff) / 255.0f, static_cast<float>(c & 0xff) / 255.0f};
}

// An RGB float canvas; values are display (sRGB-encoded) colours, blended as they are,
// the way the SVG's renderer blends them.
class Canvas {
 public:
  Canvas(int width, int height, Rgb background)
      : w_(width),
        h_(height),
        pixels_(static_cast<size_t>(width) * height * 3),
        coverage_(static_cast<size_t>(width) * height, 0.0f) {
    const Colour c = colour(background);
    for (size_t i = 0; i < pixels_.size(); i += 3) {
      pixels_[i] = c.r;
      pixels_[i + 1] = c.g;
      pixels_[i + 2] = c.b;
    }
  }

  // A filled rectangle with exact fractional coverage of the edge pixels.
  void rect(const PlotRect& r) {
    const int x0 = std::max(0, static_cast<int>(std::floor(r.x)));
    const int x1 = std::min(w_, static_cast<int>(std::ceil(r.x + r.w)));
    const int y0 = std::max(0, static_cast<int>(std::floor(r.y)));
    const int y1 = std::min(h_, static_cast<int>(std::ceil(r.y + r.h)));
    for (int y = y0; y < y1; ++y) {
      const double cy = std::min<double>(y + 1, r.y + r.h) - std::max<double>(y, r.y);
      for (int x = x0; x < x1; ++x) {
        const double cx = std::min<double>(x + 1, r.x + r.w) - std::max<double>(x, r.x);
        blend(x, y, colour(r.fill), static_cast<float>(cx * cy * r.opacity));
      }
    }
  }

  // A stroke: each pixel covered by 1 − (distance to the stroke's edge), so edges are
  // antialiased; coverage is the maximum over the stroke's segments, so joints and
  // overlapping dashes are not blended twice.
  void stroke(const PlotLine& line) {
    int bx0 = w_, by0 = h_, bx1 = -1, by1 = -1;
    const double half = 0.5 * line.width;
    for (const auto& piece : dash_pieces(line.points, line.dash)) {
      for (size_t i = 1; i < piece.size(); ++i) {
        const Vec2 a = piece[i - 1], b = piece[i];
        const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - half - 1)));
        const int x1 =
            std::min(w_ - 1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + half + 1)));
        const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - half - 1)));
        const int y1 =
            std::min(h_ - 1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + half + 1)));
        const Vec2 d = b - a;
        const double dd = std::max(d.squaredNorm(), 1e-12);
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0; x <= x1; ++x) {
            const Vec2 c(x + 0.5, y + 0.5);
            const double u = std::clamp((c - a).dot(d) / dd, 0.0, 1.0);
            const double dist = (c - (a + u * d)).norm();
            const float cover = static_cast<float>(std::clamp(half + 0.5 - dist, 0.0, 1.0));
            float& slot = coverage_[static_cast<size_t>(y) * w_ + x];
            slot = std::max(slot, cover);
          }
        }
        bx0 = std::min(bx0, x0);
        by0 = std::min(by0, y0);
        bx1 = std::max(bx1, x1);
        by1 = std::max(by1, y1);
      }
    }
    const Colour c = colour(line.colour);
    for (int y = by0; y <= by1; ++y) {
      for (int x = bx0; x <= bx1; ++x) {
        float& slot = coverage_[static_cast<size_t>(y) * w_ + x];
        if (slot > 0.0f) blend(x, y, c, slot);
        slot = 0.0f;
      }
    }
  }

  // Text through FreeType: OIIO 2.4's render_text keeps only the low 7 bits of each code
  // point (θ comes out as "8"), and the plot's labels are Greek. Glyphs are blended by
  // their 8-bit coverage, placed on the baseline at `t.at` and aligned by their advance.
  void text(const PlotText& t, FT_Face face) {
    const std::u32string codes = decode_utf8(t.text);
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::lround(t.size)));
    double advance = 0.0;
    for (char32_t c : codes) {
      if (FT_Load_Char(face, c, FT_LOAD_DEFAULT) == 0)
        advance += static_cast<double>(face->glyph->advance.x) / 64.0;
    }
    double pen = t.at.x() - (t.anchor == TextAnchor::Start    ? 0.0
                             : t.anchor == TextAnchor::Middle ? 0.5 * advance
                                                              : advance);
    const int baseline = static_cast<int>(std::lround(t.at.y()));
    const Colour c = colour(t.colour);
    for (char32_t code : codes) {
      if (FT_Load_Char(face, code, FT_LOAD_RENDER) != 0) continue;
      const FT_GlyphSlot g = face->glyph;
      const int x0 = static_cast<int>(std::lround(pen)) + g->bitmap_left;
      const int y0 = baseline - g->bitmap_top;
      for (unsigned row = 0; row < g->bitmap.rows; ++row) {
        for (unsigned col = 0; col < g->bitmap.width; ++col) {
          const int x = x0 + static_cast<int>(col), y = y0 + static_cast<int>(row);
          if (x < 0 || y < 0 || x >= w_ || y >= h_) continue;
          const unsigned char a =
              g->bitmap.buffer[row * static_cast<unsigned>(g->bitmap.pitch) + col];
          if (a) blend(x, y, c, static_cast<float>(a) / 255.0f);
        }
      }
      pen += static_cast<double>(g->advance.x) / 64.0;
    }
  }

  // 8-bit RGB rows, top to bottom, as PNG stores them.
  std::vector<unsigned char> bytes() const {
    std::vector<unsigned char> out(pixels_.size());
    for (size_t i = 0; i < pixels_.size(); ++i) {
      out[i] = static_cast<unsigned char>(std::lround(255.0f * std::clamp(pixels_[i], 0.0f, 1.0f)));
    }
    return out;
  }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  void blend(int x, int y, const Colour& c, float a) {
    float* p = &pixels_[(static_cast<size_t>(y) * w_ + x) * 3];
    p[0] += a * (c.r - p[0]);
    p[1] += a * (c.g - p[1]);
    p[2] += a * (c.b - p[2]);
  }

  int w_, h_;
  std::vector<float> pixels_;
  std::vector<float> coverage_;
};

}  // namespace

void write_plot_png(const PlotScene& scene, const std::string& path) {
  Canvas canvas(scene.width, scene.height, scene.background);
  for (const PlotRect& r : scene.rects) canvas.rect(r);
  for (const PlotLine& l : scene.lines) canvas.stroke(l);
  const Fonts fonts;
  for (const PlotText& t : scene.texts) canvas.text(t, fonts.face(t.bold));
  // libpng's simplified API; the temporary name and the rename make the write atomic,
  // like every other output (input_error.h).
  const std::vector<unsigned char> rgb = canvas.bytes();
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(canvas.width());
  image.height = static_cast<png_uint_32>(canvas.height());
  image.format = PNG_FORMAT_RGB;
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  if (!png_image_write_to_file(&image, temporary.c_str(), 0, rgb.data(), 0, nullptr)) {
    const std::string reason = image.message;
    png_image_free(&image);
    std::remove(temporary.c_str());
    throw InputError("cannot write '" + path + "': " + reason);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw InputError("cannot write '" + path + "': " + reason);
  }
}

}  // namespace walk
