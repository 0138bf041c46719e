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

// User text (a name, a key, a value, a path) as a message shows it: control characters
// and bytes that are not UTF-8 escaped (\n, \t, \x1b, \u009b for a C1 control or a
// bidirectional override), so that a value cannot forge a second line or drive the
// terminal; and cut after `max_code_points` with "…", so that a 1 MB value does not make a
// 1 MB message. escaped_text() gives the text alone, quoted_text() in single quotes.
inline constexpr size_t kMaxShownCodePoints = 80;
// A path, which must stay long enough to be found.
inline constexpr size_t kMaxPathShown = 400;
// A whole message, when the programs escape it once more before printing it.
inline constexpr size_t kMaxMessageLength = 1000;
std::string escaped_text(std::string_view text, size_t max_code_points = kMaxShownCodePoints);
std::string quoted_text(std::string_view text, size_t max_code_points = kMaxShownCodePoints);

// The candidate closest to `word` by edit distance, or "" when none is close enough to
// be a plausible typo (used for "did you mean ...?").
std::string nearest_name(std::string_view word, const std::vector<std::string>& candidates);

// Words as a sentence lists them: "a", "a or b", "a, b or c" (`last_joiner` "or", "and").
std::string spoken_list(const std::vector<std::string>& words, std::string_view last_joiner);

// Formats a double for messages without trailing noise ("0.5", "1e-09", "90"), to
// `significant_digits` (advice such as "use s <= 0.5298 m" reads better with 4).
std::string format_number(double value, int significant_digits = 10);

// An angle in degrees (the caller converts with degrees()) as a message prints it: rounded to
// `decimals` places, so "72.5°", not "72.49999999°". With TinyAngles::Shown a nonzero angle that
// would round to 0 keeps 3 significant digits instead ("zeta_max = 0.00018°" must not read "0°").
enum class TinyAngles { RoundedToZero, Shown };
std::string format_degrees(double degrees_value, int decimals, TinyAngles tiny);

// A length for a message, to 4 significant digits: "0.5298 m".
std::string format_metres(double value);

// The whole text as a number, or nothing: "12abc" is no number (std::stod alone would read
// 12), nor is "" or an out-of-range value.
std::optional<double> parse_whole_number(const std::string& text);

}  // namespace walk
