#include "solver/base/input_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "solver/base/utf8.h"

namespace walk {

namespace {
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}
// C1 controls (a terminal may read U+009B as CSI), line and paragraph separators, and the
// bidirectional embeddings, overrides and isolates that can reorder what a line shows.
bool is_invisible_control(char32_t c) {
  return (c >= 0x80 && c <= 0x9F) || c == 0x2028 || c == 0x2029 || (c >= 0x202A && c <= 0x202E) ||
         (c >= 0x2066 && c <= 0x2069);
}

std::string hex_escape(const char* format, unsigned value) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

std::string escaped_text(std::string_view text, size_t max_code_points) {
  std::string shown;
  size_t count = 0;
  for (size_t i = 0; i < text.size(); ++count) {
    if (count == max_code_points) return shown + "…";
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      switch (c) {
        case '\n':
          shown += "\\n";
          break;
        case '\r':
          shown += "\\r";
          break;
        case '\t':
          shown += "\\t";
          break;
        default:
          shown += c < 0x20 || c == 0x7F ? hex_escape("\\x%02x", c) : std::string(1, char(c));
      }
      ++i;
      continue;
    }
    const size_t start = i;
    const char32_t code_point = next_code_point(text, i);
    // A malformed byte decodes as U+FFFD and advances one byte (a real U+FFFD takes three).
    if (code_point == kReplacementCharacter && i - start == 1) {
      shown += hex_escape("\\x%02x", c);  // not UTF-8: the byte's value
    } else {
      shown += is_invisible_control(code_point) ? hex_escape("\\u%04x", code_point)
                                                : std::string(text.substr(start, i - start));
    }
  }
  return shown;
}

std::string quoted_text(std::string_view text, size_t max_code_points) {
  return "'" + escaped_text(text, max_code_points) + "'";
}

std::string nearest_name(std::string_view word, const std::vector<std::string>& candidates) {
  // A typo of a name is about as long as it; a longer word (a hostile 1 MB key) is none,
  // and its edit distances would take word.size() × name size each.
  constexpr size_t kLongestTypo = 64;
  if (word.size() > kLongestTypo) return {};
  std::string best;
  size_t best_distance = std::string::npos;
  for (const auto& candidate : candidates) {
    const size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  // A typo changes a few letters; beyond that a suggestion only confuses.
  const size_t limit = std::max<size_t>(2, word.size() / 2);
  return best_distance <= limit ? best : std::string{};
}

std::optional<double> parse_whole_number(const std::string& text) {
  size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::string spoken_list(const std::vector<std::string>& words, std::string_view last_joiner) {
  std::string text;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) text += i + 1 == words.size() ? " " + std::string(last_joiner) + " " : ", ";
    text += words[i];
  }
  return text;
}

std::string format_number(double value, int significant_digits) {
  std::ostringstream out;
  out.precision(significant_digits);
  out << value;
  return out.str();
}

std::string format_degrees(double d, int decimals, TinyAngles tiny) {
  const double scale = std::pow(10.0, decimals);
  if (tiny == TinyAngles::Shown && d != 0.0 && std::abs(d) < 0.5 / scale) {
    return format_number(d, 3) + "°";
  }
  return format_number(std::round(d * scale) / scale) + "°";
}

std::string format_metres(double value) {
  return format_number(value, 4) + " m";
}

}  // namespace walk
