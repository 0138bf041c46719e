// Bad input is reported, never crashed on: every check throws InputError with one line
// that names the file/line (where there is one), the key, the value and the allowed range.
// The CLIs catch it, print it, and exit with status 2.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace walk {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The candidate closest to `word` by edit distance, or "" when none is close enough to
// be a plausible typo (used for "did you mean ...?").
std::string nearest_name(std::string_view word, const std::vector<std::string>& candidates);

// Formats a double for messages without trailing noise ("0.5", "1e-09", "90"), to
// `significant_digits` (advice such as "use s <= 0.5298 m" reads better with 4).
std::string format_number(double value, int significant_digits = 10);

// The whole text as a number, or nothing: "12abc" is no number (std::stod alone would read
// 12), nor is "" or an out-of-range value.
std::optional<double> parse_whole_number(const std::string& text);

}  // namespace walk
