#include "solver/io/drawing.h"

#include <cmath>

namespace walk {

Rgb Colour::hex() const {
  const auto byte = [](float c) { return static_cast<Rgb>(std::lround(c * 255.0)); };
  return byte(r) << 16 | byte(g) << 8 | byte(b);
}

}  // namespace walk
