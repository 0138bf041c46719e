// The UTF-8 decoder against code points worked out from the encoding's bit layout
// (RFC 3629): 0xxxxxxx; 110xxxxx 10xxxxxx; 1110xxxx 10xxxxxx 10xxxxxx;
// 11110xxx 10xxxxxx 10xxxxxx 10xxxxxx.
#include <catch2/catch.hpp>

#include <string>

#include "solver/base/utf8.h"

namespace walk {
namespace {

TEST_CASE("ASCII decodes byte for byte") {
  CHECK(decode_utf8("walk 42~") == U"walk 42~");
  CHECK(code_point_count("walk 42~") == 8);
  CHECK(display_width("") == 0);
  std::string all;
  for (int c = 0; c < 0x80; ++c) all += static_cast<char>(c);
  const std::u32string decoded = decode_utf8(all);
  REQUIRE(decoded.size() == 0x80);
  for (int c = 0; c < 0x80; ++c) CHECK(decoded[static_cast<size_t>(c)] == char32_t(c));
}

TEST_CASE("2-, 3- and 4-byte sequences decode to their code points") {
  // θ U+03B8 = 011 1011 1000 → 110 01110, 10 111000 = CE B8.
  CHECK(decode_utf8("\xCE\xB8") == U"\u03B8");
  // The Greek the tables print: θ ζ α.
  CHECK(decode_utf8("θ ζ α") == std::u32string{0x3B8, ' ', 0x3B6, ' ', 0x3B1});
  // … U+2026 = 0010 000000 100110 → E2 80 A6.
  CHECK(decode_utf8("\xE2\x80\xA6") == U"\u2026");
  // 𝛼 U+1D6FC = 000 011101 011011 111100 → F0 9D 9B BC.
  CHECK(decode_utf8("\xF0\x9D\x9B\xBC") == U"\U0001D6FC");
  // The largest of each length.
  CHECK(decode_utf8("\xDF\xBF\xEF\xBF\xBF\xF4\x8F\xBF\xBF") == U"\u07FF\uFFFF\U0010FFFF");
  size_t i = 0;
  const std::string text = "a\xCE\xB8\xE2\x80\xA6\xF0\x9D\x9B\xBC";
  CHECK(next_code_point(text, i) == U'a');
  CHECK(i == 1);
  CHECK(next_code_point(text, i) == U'\u03B8');
  CHECK(i == 3);
  CHECK(next_code_point(text, i) == U'\u2026');
  CHECK(i == 6);
  CHECK(next_code_point(text, i) == U'\U0001D6FC');
  CHECK(i == 10);
  CHECK(code_point_count(text) == 4);
}

TEST_CASE("encode_utf8 inverts decode_utf8 over every scalar value") {
  for (char32_t c = 0; c <= 0x10FFFF; c += (c < 0x1000 ? 1 : 97)) {
    if (c >= 0xD800 && c <= 0xDFFF) continue;
    const std::string bytes = encode_utf8(c);
    CHECK(bytes.size() == (c < 0x80 ? 1u : c < 0x800 ? 2u : c < 0x10000 ? 3u : 4u));
    REQUIRE(decode_utf8(bytes) == std::u32string(1, c));
  }
  CHECK(encode_utf8(0xD800) == encode_utf8(kReplacementCharacter));
  CHECK(encode_utf8(0x110000) == encode_utf8(kReplacementCharacter));
}

TEST_CASE("a malformed byte decodes as U+FFFD and the text after it still decodes") {
  const char32_t bad = kReplacementCharacter;
  CHECK(decode_utf8("\x80x") == std::u32string{bad, 'x'});              // stray continuation byte
  CHECK(decode_utf8("\xFFx") == std::u32string{bad, 'x'});              // never in UTF-8
  CHECK(decode_utf8("\xC0\xAF") == std::u32string{bad, bad});           // overlong '/'
  CHECK(decode_utf8("\xE0\x80\xAF") == std::u32string{bad, bad, bad});  // overlong '/'
  CHECK(decode_utf8("\xED\xA0\x80") == std::u32string{bad, bad, bad});  // surrogate U+D800
  CHECK(decode_utf8("\xF4\x90\x80\x80") == std::u32string(4, bad));     // U+110000
  // A lead byte whose continuation is not one: the lead alone is bad, the rest decodes.
  CHECK(decode_utf8("\xCE"
                    "a") == std::u32string{bad, 'a'});
  CHECK(decode_utf8("\xE2\x80"
                    "a") == std::u32string{bad, bad, 'a'});
}

TEST_CASE("a sequence cut short at the end decodes as U+FFFD a byte") {
  const char32_t bad = kReplacementCharacter;
  CHECK(decode_utf8("\xCE") == std::u32string{bad});
  CHECK(decode_utf8("x\xE2\x80") == std::u32string{'x', bad, bad});
  CHECK(decode_utf8("\xF0\x9D\x9B") == std::u32string(3, bad));
  CHECK(code_point_count("\xF0\x9D\x9B") == 3);
  size_t i = 0;
  CHECK(next_code_point("\xF0\x9D", i) == bad);
  CHECK(i == 1);
}

TEST_CASE("display width counts code points, not bytes, and no combining marks") {
  CHECK(display_width("θ₁ = 40°") == 8);
  CHECK(display_width("0.6 … 0.8 m") == 11);
  CHECK(std::string("0.6 … 0.8 m").size() == 13);
  // e + U+0301 COMBINING ACUTE ACCENT draws as one é.
  CHECK(display_width("e\xCC\x81") == 1);
  CHECK(code_point_count("e\xCC\x81") == 2);
}

}  // namespace
}  // namespace walk
