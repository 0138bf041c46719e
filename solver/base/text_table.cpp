#include "solver/base/text_table.h"

#include <algorithm>

#include "solver/base/utf8.h"

namespace walk {

std::string text_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> width;
  for (const auto& row : rows) {
    if (width.size() < row.size()) width.resize(row.size(), 0);
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], display_width(row[c]));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out = " ";
    for (size_t c = 0; c < cells.size(); ++c) {
      const bool last = c + 1 == cells.size();
      const size_t pad = last ? 0 : width[c] - display_width(cells[c]);
      out += " " + cells[c] + std::string(pad, ' ') + (last ? "" : " ");
    }
    return out + "\n";
  };
  std::string out;
  for (size_t r = 0; r < rows.size(); ++r) {
    out += line(rows[r]);
    if (r == 0) {
      std::vector<std::string> rule;
      for (size_t c = 0; c < rows[r].size(); ++c) {
        const bool last = c + 1 == rows[r].size();
        rule.emplace_back(last ? display_width(rows[r][c]) : width[c], '-');
      }
      out += line(rule);
    }
  }
  return out;
}

}  // namespace walk
