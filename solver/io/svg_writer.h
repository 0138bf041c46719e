// A Drawing as SVG text: one element a mark, in the order drawn, spelt as the drawing's
// SvgSpelling says (the plot's and the handout's files stay what they were).
#pragma once

#include <string>

#include "solver/io/drawing.h"

namespace walk {

std::string to_svg(const Drawing& drawing);

}  // namespace walk
