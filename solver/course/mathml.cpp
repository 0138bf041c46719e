#include "solver/course/mathml.h"

#include <cctype>
#include <optional>
#include <utility>
#include <vector>

#include "solver/base/utf8.h"
#include "solver/base/xml.h"

namespace walk {

namespace {

// Unicode sub- and superscript characters as MathML content ("" when cp is neither).
std::string subscript_of(char32_t cp) {
  if (cp >= 0x2080 && cp <= 0x2089) return "<mn>" + std::to_string(cp - 0x2080) + "</mn>";
  return "";
}
std::string superscript_of(char32_t cp) {
  switch (cp) {
    case 0x00B2:
      return "<mn>2</mn>";
    case 0x00B3:
      return "<mn>3</mn>";
    case 0x00B9:
      return "<mn>1</mn>";
    case 0x2070:
      return "<mn>0</mn>";
    case 0x207A:
      return "<mo>+</mo>";
    case 0x207B:
      return "<mo>&#x2212;</mo>";
    case 0x1D40:
      return "<mi>T</mi>";
    default:
      if (cp >= 0x2074 && cp <= 0x2079) return "<mn>" + std::to_string(cp - 0x2070) + "</mn>";
      return "";
  }
}

bool is_letter(char32_t cp) {
  return (cp >= 'a' && cp <= 'z') || (cp >= 'A' && cp <= 'Z') || (cp >= 0x0391 && cp <= 0x03C9);
}
bool is_digit(char32_t cp) {
  return (cp >= '0' && cp <= '9') || cp == '.';
}

bool is_function(const std::string& word) {
  for (const char* f : {"sin", "cos", "tan", "acos", "asin", "atan", "atan2", "max", "min", "ln",
                        "exp", "det", "diag"}) {
    if (word == f) return true;
  }
  return false;
}

}  // namespace

namespace {

// One element of the row, with what line breaking and bracket matching need to know.
struct Item {
  std::string xml;
  size_t columns = 1;  // code points of the notation it came from
  int depth = 0;       // brackets open around it (a bracket itself: those outside it)
  int match = -1;      // a closing bracket: the index of its opening one
  char32_t op = 0;     // an <mo>'s character ('+', '−', ',', '(' ...), else 0
};

std::string row_of(const std::vector<Item>& items, size_t begin, size_t end) {
  std::string out;
  for (size_t i = begin; i < end; ++i) out += items[i].xml;
  return out;
}

std::vector<Item> parse_items(const std::string& text);

// "[[a, b], [c, d]]" (from its outer '[' at `start`) as a bracketed table, or nothing when
// the text there is not a list of equally long rows. `end` is set past the closing "]]".
std::optional<std::string> matrix_mathml(const std::string& text, size_t start, size_t& end) {
  std::vector<std::vector<std::string>> rows;
  int depth = 0;
  size_t entry_start = 0;
  for (size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '[' || c == '(') {
      ++depth;
      if (c == '[' && depth == 2) {
        rows.emplace_back();
        entry_start = i + 1;
      }
    } else if (c == ']' || c == ')') {
      if (c == ']' && depth == 2) rows.back().push_back(text.substr(entry_start, i - entry_start));
      if (--depth == 0) {
        end = i + 1;
        break;
      }
    } else if (c == ',' && depth == 2) {
      rows.back().push_back(text.substr(entry_start, i - entry_start));
      entry_start = i + 1;
    } else if (depth == 1 && c != ',' && c != ' ') {
      return std::nullopt;  // something between the rows: not a matrix
    }
  }
  if (depth != 0 || rows.empty()) return std::nullopt;
  for (const auto& row : rows) {
    if (row.size() != rows.front().size()) return std::nullopt;
  }
  std::string out = "<mrow><mo>[</mo><mtable>";
  for (const auto& row : rows) {
    out += "<mtr>";
    for (const std::string& entry : row) {
      const std::vector<Item> items = parse_items(entry);
      out += "<mtd>" + row_of(items, 0, items.size()) + "</mtd>";
    }
    out += "</mtr>";
  }
  return out + "</mtable><mo>]</mo></mrow>";
}

std::vector<Item> parse_items(const std::string& text) {
  std::vector<Item> items;
  std::vector<size_t> open;  // indices of the brackets still open
  // Wraps the last element as the base of a sub- or superscript; a closing bracket takes
  // its whole group along, so "(δx, δy)ᵀ" scripts the vector, not its ")".
  auto attach = [&items](const char* tag, const std::string& script, size_t columns) {
    Item base{"<mrow></mrow>", 0, 0, -1, 0};
    if (!items.empty()) {
      const size_t from =
          items.back().match >= 0 ? static_cast<size_t>(items.back().match) : items.size() - 1;
      base = items[from];
      if (from + 1 < items.size()) {
        base.xml = "<mrow>" + row_of(items, from, items.size()) + "</mrow>";
        for (size_t k = from + 1; k < items.size(); ++k) base.columns += items[k].columns;
      }
      base.match = -1;
      base.op = 0;
      items.resize(from);
    }
    base.xml =
        std::string("<") + tag + ">" + base.xml + "<mrow>" + script + "</mrow></" + tag + ">";
    base.columns += columns;
    items.push_back(base);
  };
  const auto depth = [&open] { return static_cast<int>(open.size()); };
  size_t i = 0;
  while (i < text.size()) {
    const size_t start = i;
    const char32_t cp = next_code_point(text, i);
    if (cp == ' ' || cp == '\n' || cp == '\t') continue;
    // A run of Unicode sub- or superscript characters scripts the element before it.
    for (const auto& [tag, script_of] :
         {std::pair{"msub", &subscript_of}, std::pair{"msup", &superscript_of}}) {
      std::string script = script_of(cp);
      if (script.empty()) continue;
      size_t columns = 1;
      for (size_t j = i; j < text.size();) {
        const std::string more = script_of(next_code_point(text, j));
        if (more.empty()) break;
        script += more;
        ++columns;
        i = j;
      }
      attach(tag, script, columns);
      break;
    }
    if (!subscript_of(cp).empty() || !superscript_of(cp).empty()) continue;
    if ((cp == '_' || cp == '^') && i < text.size()) {
      // a_b, a_hip, a^2: the next word or number is the script.
      size_t j = i;
      std::string word;
      while (j < text.size()) {
        size_t k = j;
        const char32_t c = next_code_point(text, k);
        if (!is_letter(c) && !is_digit(c)) break;
        word += encode_utf8(c);
        j = k;
      }
      i = j;
      const bool number = !word.empty() && std::isdigit(static_cast<unsigned char>(word[0]));
      attach(cp == '_' ? "msub" : "msup",
             (number ? "<mn>" : "<mi>") + xml_escape(word) + (number ? "</mn>" : "</mi>"),
             code_point_count(word) + 1);
      continue;
    }
    if (cp == '[') {
      size_t end = start;
      if (const auto matrix = matrix_mathml(text, start, end)) {
        items.push_back({*matrix, end - start, depth(), -1, 0});
        i = end;
        continue;
      }
    }
    if (is_digit(cp)) {
      while (i < text.size() && is_digit(static_cast<unsigned char>(text[i]))) ++i;
      items.push_back({"<mn>" + text.substr(start, i - start) + "</mn>", i - start, depth()});
      continue;
    }
    if (cp < 0x80 && is_letter(cp)) {
      while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
      const std::string word = text.substr(start, i - start);
      // Functions and words read upright; short runs like "dx" are products of variables.
      if (is_function(word) || word.size() >= 3) {
        items.push_back({"<mi>" + word + "</mi>", word.size(), depth()});
      } else {
        for (const char c : word) items.push_back({std::string("<mi>") + c + "</mi>", 1, depth()});
      }
      continue;
    }
    if (is_letter(cp)) {
      items.push_back({"<mi>" + encode_utf8(cp) + "</mi>", 1, depth()});
      continue;
    }
    const bool closing = cp == ')' || cp == ']';
    int match = -1;
    if (closing && !open.empty()) {
      match = static_cast<int>(open.back());
      open.pop_back();
    }
    const Item item{
        "<mo>" + (cp == '-' ? std::string("&#x2212;") : xml_escape(encode_utf8(cp))) + "</mo>", 1,
        depth(), match, cp == '-' ? U'\u2212' : cp};
    items.push_back(item);
    if (cp == '(' || cp == '[') open.push_back(items.size() - 1);
  }
  return items;
}

// An equation wider than this many characters of notation is broken into lines: a page of
// the handout holds about 45 at its equations' size (eq. (9) ran past the margin in print).
constexpr size_t kLineColumns = 44;

size_t columns_of(const std::vector<Item>& items, size_t begin, size_t end) {
  size_t n = 0;
  for (size_t i = begin; i < end; ++i) n += items[i].columns + 1;
  return n;
}

// Where the lines start: after each top-level comma, then, for a line still too long,
// before a top-level + or − (not the first item of the line), as many as needed.
std::vector<size_t> line_starts(const std::vector<Item>& items) {
  if (columns_of(items, 0, items.size()) <= kLineColumns) return {0};  // fits: one line
  std::vector<size_t> starts = {0};
  for (size_t i = 0; i + 1 < items.size(); ++i) {
    if (items[i].op == ',' && items[i].depth == 0) starts.push_back(i + 1);
  }
  starts.push_back(items.size());
  std::vector<size_t> out;
  for (size_t l = 0; l + 1 < starts.size(); ++l) {
    size_t begin = starts[l];
    const size_t end = starts[l + 1];
    out.push_back(begin);
    while (columns_of(items, begin, end) > kLineColumns) {
      size_t cut = 0;
      for (size_t i = begin + 1; i < end; ++i) {
        const bool sign = (items[i].op == '+' || items[i].op == U'\u2212') && items[i].depth == 0;
        if (sign && columns_of(items, begin, i) <= kLineColumns) cut = i;
      }
      if (cut == 0) break;  // no place to break it: one long line
      out.push_back(cut);
      begin = cut;
    }
  }
  return out;
}

}  // namespace

std::string equation_mathml(const std::string& text) {
  const std::vector<Item> items = parse_items(text);
  const std::vector<size_t> starts = line_starts(items);
  std::string out = "<math display=\"block\">";
  if (starts.size() <= 1) return out + "<mrow>" + row_of(items, 0, items.size()) + "</mrow></math>";
  // Lines left-aligned, each continuation indented, as a printed derivation is.
  out += "<mtable class=\"lines\">";
  for (size_t l = 0; l < starts.size(); ++l) {
    const size_t end = l + 1 < starts.size() ? starts[l + 1] : items.size();
    const char32_t first = items[starts[l]].op;
    const bool continuation = first == '+' || first == U'\u2212';
    out += std::string("<mtr><mtd><mrow>") +
           (continuation ? "<mspace width=\"2em\"></mspace>" : "") + row_of(items, starts[l], end) +
           "</mrow></mtd></mtr>";
  }
  return out + "</mtable></math>";
}

}  // namespace walk
