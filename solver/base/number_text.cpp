#include "solver/base/number_text.h"

#include <fmt/format.h>

#include <cstdlib>

namespace walk {

std::string full_number(double value) {
  if (value == 0.0) return "0";  // also folds −0
  return fmt::format("{:.12g}", value);
}

// Through the text on purpose: the rounding is then printf's (of the binary value, ties
// to even), not that of value · 10^k, which itself rounds.
double rounded_to_digits(double value, int digits) {
  return std::strtod(fmt::format("{:.{}g}", value, digits).c_str(), nullptr);
}

double rounded_to_decimals(double value, int decimals) {
  return std::strtod(fmt::format("{:.{}f}", value, decimals).c_str(), nullptr);
}

double rounded_to_full_number(double value) {
  return value == 0.0 ? 0.0 : rounded_to_digits(value, 12);
}

}  // namespace walk
