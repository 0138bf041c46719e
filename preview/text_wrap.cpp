#include "preview/text_wrap.h"

#include <algorithm>

#include "solver/base/utf8.h"

namespace preview {

namespace {

// Splits a word wider than the line between code points; the pieces fill whole lines.
void break_word(const std::string& word, double width, const Measure& measure,
                std::vector<std::string>& lines, std::string& line) {
  std::string piece;
  size_t i = 0;
  while (i < word.size()) {
    const size_t start = i;
    walk::next_code_point(word, i);
    const std::string next = piece + word.substr(start, i - start);
    if (!piece.empty() && measure(next) > width) {
      lines.push_back(piece);
      piece = word.substr(start, i - start);
    } else {
      piece = next;
    }
  }
  line = piece;  // the rest starts the next line
}

}  // namespace

std::vector<std::string> wrap_words(std::string_view text, double width, const Measure& measure) {
  std::vector<std::string> lines;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view paragraph = text.substr(begin, end - begin);
    std::string line, word;
    auto place = [&] {
      if (word.empty()) return;
      const std::string candidate = line.empty() ? word : line + " " + word;
      if (measure(candidate) <= width) {
        line = candidate;
      } else {
        if (!line.empty()) lines.push_back(line);
        line.clear();
        if (measure(word) <= width) {
          line = word;
        } else {
          break_word(word, width, measure, lines, line);
        }
      }
      word.clear();
    };
    for (const char c : paragraph) {
      if (c == ' ' || c == '\t' || c == '\r') {
        place();
      } else {
        word += c;
      }
    }
    place();
    if (!line.empty()) lines.push_back(line);
    begin = end + 1;
  }
  return lines;
}

ScrollWindow scroll_window(int total, int fits, int offset) {
  ScrollWindow window;
  window.total = std::max(total, 0);
  window.shown = std::clamp(fits, 0, window.total);
  window.first = std::clamp(offset, 0, window.last_offset());
  return window;
}

}  // namespace preview
