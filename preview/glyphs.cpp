#include "preview/glyphs.h"

#include "solver/base/utf8.h"

namespace preview {

namespace {
// Everything beyond ASCII that the lessons, the HUD and the help text write, and the
// time derivatives and means a lesson writes as physics does (ẋ, ẍ, ȳ: lesson 9's
// ½ẋ² + g·y drew "½?²"). DejaVu Sans Mono (the atlas's font) has a glyph for each
// (glyphs_test.cpp reads its character map).
constexpr char32_t kBeyondAscii[] =
    U"αβγδεζηθικλμπρστφχψωΔΘΣΦΨΩ°±·×÷−–—‐′″…§½¹²³⁰⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ᵀᵏᵢⱼ₀₁₂₃₄₅₆₇₈₉₊₋ₖₙ"
    U"→←↑↓↔⇒⎡⎣⎤⎦⎢⎥│∂√∝∞≈≠≤≥∈∑∫⌈⌉⌊⌋ĀāŪūẋẍẏÿȳ⟂";
}  // namespace

const std::u32string& drawable_characters() {
  static const std::u32string characters = [] {
    std::u32string s;
    for (char32_t c = 32; c < 127; ++c) s += c;
    return s + kBeyondAscii;
  }();
  return characters;
}

std::u32string undrawable(std::string_view utf8) {
  std::u32string missing;
  for (char32_t c : walk::decode_utf8(utf8)) {
    if (c == U'\n' || c == U'\t') continue;  // layout, not glyphs
    if (drawable_characters().find(c) == std::u32string::npos &&
        missing.find(c) == std::u32string::npos) {
      missing += c;
    }
  }
  return missing;
}

}  // namespace preview
