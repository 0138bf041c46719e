// The lessons' plain-text equation notation as presentation MathML, for the handout.
#pragma once

#include <string>

namespace walk {

// "x₁ = L sin θ₁", "J⁺ = V D⁺ Uᵀ", "y_hip − 2L" as one <math display="block">: names in
// <mi> (function names and words of three letters or more whole, shorter runs of Latin
// letters one <mi> a letter, since "dx" is a product), numbers in <mn>, everything else in
// <mo> (escaped; an ASCII '-' becomes the minus sign U+2212). Unicode sub- and superscript
// digits, ⁺ ⁻ ᵀ, and a_b / a^b (b one word or number) script the element before them as
// <msub>/<msup>. The notation is linear: a/b stays a slash and [[a, b], [c, d]] brackets
// and commas, as the lesson wrote them.
std::string equation_mathml(const std::string& text);

}  // namespace walk
