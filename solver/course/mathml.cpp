#include "solver/course/mathml.h"

#include <cctype>
#include <utility>
#include <vector>

#include "solver/io/utf8.h"
#include "solver/io/xml.h"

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

std::string equation_mathml(const std::string& text) {
  std::vector<std::string> items;  // one MathML element each
  // Wraps the last element as the base of a sub- or superscript.
  auto attach = [&items](const char* tag, const std::string& script) {
    const std::string base = items.empty() ? "<mrow></mrow>" : items.back();
    if (!items.empty()) items.pop_back();
    items.push_back(std::string("<") + tag + ">" + base + "<mrow>" + script + "</mrow></" + tag +
                    ">");
  };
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
      for (size_t j = i; j < text.size();) {
        const std::string more = script_of(next_code_point(text, j));
        if (more.empty()) break;
        script += more;
        i = j;
      }
      attach(tag, script);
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
             (number ? "<mn>" : "<mi>") + xml_escape(word) + (number ? "</mn>" : "</mi>"));
      continue;
    }
    if (is_digit(cp)) {
      while (i < text.size() && is_digit(static_cast<unsigned char>(text[i]))) ++i;
      items.push_back("<mn>" + text.substr(start, i - start) + "</mn>");
      continue;
    }
    if (cp < 0x80 && is_letter(cp)) {
      while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
      const std::string word = text.substr(start, i - start);
      // Functions and words read upright; short runs like "dx" are products of variables.
      if (is_function(word) || word.size() >= 3) {
        items.push_back("<mi>" + word + "</mi>");
      } else {
        for (const char c : word) items.push_back(std::string("<mi>") + c + "</mi>");
      }
      continue;
    }
    if (is_letter(cp)) {
      items.push_back("<mi>" + encode_utf8(cp) + "</mi>");
      continue;
    }
    const std::string op = cp == '-' ? "&#x2212;" : xml_escape(encode_utf8(cp));
    items.push_back("<mo>" + op + "</mo>");
  }
  std::string out = "<math display=\"block\"><mrow>";
  for (const std::string& item : items) out += item;
  return out + "</mrow></math>";
}

}  // namespace walk
