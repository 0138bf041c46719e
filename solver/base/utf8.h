// UTF-8 text, one code point at a time: the plots, the gait report, the handout and the class
// view's HUD all measure or decode labels such as "θ₁ = 40°" or "α · ζ".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace walk {

// What a byte that does not begin a well-formed sequence decodes to.
inline constexpr char32_t kReplacementCharacter = U'\uFFFD';

// The code point that starts at text[i]; advances i past it. A byte that does not begin a
// well-formed sequence (a stray continuation byte, a sequence cut short, an overlong form,
// a surrogate, beyond U+10FFFF) decodes as kReplacementCharacter and advances i by that one
// byte only, so that the text after it still decodes. i < text.size() is required.
char32_t next_code_point(std::string_view text, size_t& i);

// Every code point of `text`, as next_code_point reads them.
std::u32string decode_utf8(std::string_view text);

// One code point as UTF-8 (a surrogate or a value beyond U+10FFFF: kReplacementCharacter's).
std::string encode_utf8(char32_t code_point);

// How many code points `text` holds (each malformed byte counts as one).
size_t code_point_count(std::string_view text);

// Columns `text` takes in a monospaced table: one a code point, none for a combining mark
// (U+0300–U+036F, U+20D0–U+20FF), which draws over the character before it.
size_t display_width(std::string_view text);

}  // namespace walk
