// Every character the class view is asked to draw is in its font atlas (issue 13: lesson 5's
// "M⁺ = V D⁺ Uᵀ" drew "U?").
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "preview/glyphs.h"
#include "preview/hud_text.h"
#include "preview/keys.h"
#include "solver/base/utf8.h"
#include "solver/io/plot.h"
#include "solver/model/params.h"
#include "solver/model/state_machine.h"
#include "tests/support/text_file.h"

namespace {

std::string utf8_of(const std::u32string& text) {
  std::string out;
  for (char32_t c : text) out += walk::encode_utf8(c);
  return out;
}

// The string and character literals of a C++ source, as UTF-8 with their escapes decoded
// (\u03b1 is α): every text the class view can draw is written in one of them. Comments
// are skipped, so a formula in a comment does not count.
std::vector<std::string> literals_of(const std::string& src) {
  std::vector<std::string> found;
  size_t i = 0;
  const auto hex = [&](size_t from, size_t digits) {
    return static_cast<char32_t>(std::stoul(src.substr(from, digits), nullptr, 16));
  };
  while (i < src.size()) {
    if (src.compare(i, 2, "//") == 0) {
      i = src.find('\n', i);
      if (i == std::string::npos) break;
    } else if (src.compare(i, 2, "/*") == 0) {
      i = src.find("*/", i + 2);
      if (i == std::string::npos) break;
      i += 2;
    } else if (src.compare(i, 3, "R\"(") == 0) {  // a raw string with no delimiter
      const size_t end = src.find(")\"", i + 3);
      found.push_back(src.substr(i + 3, end - i - 3));
      i = end + 2;
    } else if (src[i] == '"' || (src[i] == '\'' && i > 0 && !std::isalnum(src[i - 1]))) {
      const char quote = src[i++];
      std::string text;
      while (i < src.size() && src[i] != quote) {
        if (src[i] != '\\') {
          text += src[i++];
          continue;
        }
        const char e = src[i + 1];
        if (e == 'u' || e == 'U') {
          const size_t digits = e == 'u' ? 4 : 8;
          text += walk::encode_utf8(hex(i + 2, digits));
          i += 2 + digits;
        } else {
          text += e == 'n' ? '\n' : e == 't' ? '\t' : e;  // \x.. is never non-ASCII text here
          i += 2;
        }
      }
      found.push_back(text);
      ++i;
    } else {
      ++i;
    }
  }
  return found;
}

// Whether a TrueType font's character map (cmap format 4 or 12, Unicode) gives `c` a
// glyph: read from the file itself, independently of FreeType and of the atlas.
class CharacterMap {
 public:
  explicit CharacterMap(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(in), {});
    if (bytes_.size() < 12) return;
    const uint32_t tables = u16(4);
    for (uint32_t t = 0; t < tables; ++t) {
      const size_t record = 12 + 16 * size_t(t);
      if (bytes_.compare(record, 4, "cmap") == 0) cmap_ = u32(record + 8);
    }
    if (cmap_ == 0) return;
    for (uint32_t e = 0, n = u16(cmap_ + 2); e < n; ++e) {
      const size_t record = cmap_ + 4 + 8 * size_t(e);
      const uint32_t platform = u16(record), encoding = u16(record + 2);
      const size_t sub = cmap_ + u32(record + 4);
      const uint32_t format = u16(sub);
      const bool unicode = platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10));
      if (unicode && format == 12) format12_ = sub;
      if (unicode && format == 4) format4_ = sub;
    }
  }
  bool loaded() const { return format4_ != 0 || format12_ != 0; }

  bool has(char32_t c) const {
    if (format12_ != 0) {
      for (uint32_t g = 0, n = u32(format12_ + 12); g < n; ++g) {
        const size_t group = format12_ + 16 + 12 * size_t(g);
        if (c >= u32(group) && c <= u32(group + 4)) return u32(group + 8) + (c - u32(group)) != 0;
      }
      return false;
    }
    if (format4_ == 0 || c > 0xFFFF) return false;
    const uint32_t segments = u16(format4_ + 6) / 2;
    const size_t ends = format4_ + 14, starts = ends + 2 * segments + 2;
    const size_t deltas = starts + 2 * segments, offsets = deltas + 2 * segments;
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t end = u16(ends + 2 * s), start = u16(starts + 2 * s);
      if (c > end) continue;
      if (c < start) return false;
      const uint32_t delta = u16(deltas + 2 * s), offset = u16(offsets + 2 * s);
      if (offset == 0) return ((c + delta) & 0xFFFF) != 0;
      const uint32_t glyph = u16(offsets + 2 * s + offset + 2 * (c - start));
      return glyph != 0 && ((glyph + delta) & 0xFFFF) != 0;
    }
    return false;
  }

 private:
  uint32_t u16(size_t at) const {
    return at + 2 > bytes_.size() ? 0
                                  : (uint32_t(uint8_t(bytes_[at])) << 8) | uint8_t(bytes_[at + 1]);
  }
  uint32_t u32(size_t at) const { return (u16(at) << 16) | u16(at + 2); }

  std::string bytes_;
  size_t cmap_ = 0, format4_ = 0, format12_ = 0;
};

}  // namespace

TEST_CASE("every text literal of the class view's sources is drawable", "[glyphs]") {
  // The HUD, the overlay's labels, the panels, the plot, the notices and the help are all
  // written in preview/ (the solver's own words reach the screen through the tests below).
  int files = 0, beyond_ascii = 0;
  const auto root = std::filesystem::path(WALK_SOURCE_DIR) / "preview";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".cpp" && ext != ".h") continue;
    ++files;
    for (const std::string& text : literals_of(walk::testing::read_text(entry.path()))) {
      INFO(entry.path().string() << ": \"" << text << "\"");
      CHECK(utf8_of(preview::undrawable(text)).empty());
      for (unsigned char c : text) beyond_ascii += c >= 0x80 ? 1 : 0;
    }
  }
  CHECK(files >= 40);
  CHECK(beyond_ascii > 100);  // the scanner sees the Greek of the HUD and the help
}

TEST_CASE("the literal scanner decodes escapes and skips comments", "[glyphs]") {
  const auto texts =
      literals_of("// \"\u1e8b\"\n/* '\u6c34' */ f(\"a\\u03b1\\\"\", 'x', R\"(ẍ)\");");
  REQUIRE(texts.size() == 3);
  CHECK(texts[0] == "a\u03b1\"");
  CHECK(texts[1] == "x");
  CHECK(texts[2] == "\u1e8d");
}

TEST_CASE("the dotted time derivatives a lesson writes are drawable", "[glyphs]") {
  // Lesson 9 wrote ½ẋ² + g·y until the atlas had no ẋ (commit 026cc37 wrote ½·(dx/dt)²).
  CHECK(
      preview::undrawable("\u00bd\u1e8b\u00b2 + g\u00b7y = \u00bdV\u00b2 + g\u00b7\u0233").empty());
  CHECK(preview::undrawable("\u1e8d = \u2212g").empty());
}

TEST_CASE("the atlas's font has a glyph for every drawable character", "[glyphs]") {
  const CharacterMap font(preview::kAtlasFontPath);
  if (!font.loaded()) {
    WARN("no " << preview::kAtlasFontPath << ": the view falls back to GLUT's stroke font");
    return;
  }
  CHECK_FALSE(font.has(U'\u6c34'));  // the map is read, not assumed: no CJK in DejaVu
  for (char32_t c : preview::drawable_characters()) {
    INFO("U+" << std::hex << uint32_t(c) << " " << walk::encode_utf8(c));
    CHECK(font.has(c));
  }
}

TEST_CASE("the solver's words the class view draws are drawable", "[glyphs]") {
  // The plot's legend and state bands, the parameter panel's names and units.
  for (walk::FigureKind figure : {walk::FigureKind::Monster, walk::FigureKind::Monster2,
                                  walk::FigureKind::Snowman, walk::FigureKind::Stick}) {
    for (walk::Gait gait : {walk::Gait::Seed, walk::Gait::Natural}) {
      for (const walk::AngleCurve& curve : walk::angle_curves(figure, gait)) {
        INFO(curve.label);
        CHECK(utf8_of(preview::undrawable(curve.label)).empty());
      }
    }
  }
  for (int s = 0; s < walk::kStateCount; ++s) {
    const walk::StateLook look = walk::state_look(static_cast<walk::StateKind>(s));
    CHECK(utf8_of(preview::undrawable(look.label)).empty());
  }
  for (const walk::ParamSpec& spec : walk::param_specs()) {
    INFO(spec.name);
    CHECK(utf8_of(preview::undrawable(spec.name)).empty());
    CHECK(utf8_of(preview::undrawable(spec.unit)).empty());
    CHECK(utf8_of(preview::undrawable(walk::range_text(spec))).empty());
  }
}

TEST_CASE("every character of every lesson file is drawable", "[glyphs]") {
  const auto files = walk::testing::lesson_files();
  REQUIRE(files.size() >= 8);
  for (const auto& file : files) {
    INFO(file.string());
    CHECK(utf8_of(preview::undrawable(walk::testing::read_text(file))).empty());
  }
}

TEST_CASE("every HUD line of every figure's walk and every key's help is drawable", "[glyphs]") {
  for (walk::FigureKind figure : {walk::FigureKind::Monster, walk::FigureKind::Monster2,
                                  walk::FigureKind::Snowman, walk::FigureKind::Stick}) {
    for (walk::Gait gait : {walk::Gait::Seed, walk::Gait::Natural}) {
      if (gait == walk::Gait::Natural && figure == walk::FigureKind::Monster) continue;
      walk::WalkSpec spec;
      spec.figure = figure;
      spec.gait = gait;
      spec.params = walk::default_params(figure);
      spec.steps = 2;
      const walk::Timeline tl = walk::solve_walk(spec);
      for (const walk::Frame& f : tl.frames) {
        for (const preview::HudLine& line : preview::hud_lines(tl, f)) {
          INFO(line.text);
          CHECK(utf8_of(preview::undrawable(line.text)).empty());
        }
      }
    }
  }
  for (const preview::KeyBinding& key : preview::key_bindings()) {
    CHECK(utf8_of(preview::undrawable(key.label)).empty());
    CHECK(utf8_of(preview::undrawable(key.help)).empty());
  }
}

TEST_CASE("undrawable names what is missing, each once", "[glyphs]") {
  // ᵀ is drawable now; a CJK character and an emoji are not.
  CHECK(preview::undrawable("M⁺ = V D⁺ Uᵀ").empty());
  CHECK(utf8_of(preview::undrawable("a\u6c34b\u6c34\U0001F600")) == "\u6c34\U0001F600");
}
