// The characters the class view can draw: printable ASCII and the Greek, sub- and
// superscripts, arrows and mathematical signs the equations, lessons, HUD and help use.
// The font atlas (preview/gl/text.cpp) is built from exactly this set, so a test can check,
// without a display, that every character any lesson or HUD line uses is in it (a missing
// one drew as "?": lesson 5's "M⁺ = V D⁺ Uᵀ" read "U?").
#pragma once

#include <string>
#include <string_view>

namespace preview {

// The font the atlas is drawn from (Debian's fonts-dejavu-core).
inline constexpr const char* kAtlasFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

const std::u32string& drawable_characters();

// The characters of `utf8` that are not drawable, each once, in order of appearance.
std::u32string undrawable(std::string_view utf8);

}  // namespace preview
