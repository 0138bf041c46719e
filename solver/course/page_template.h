// Filling a page template's {{name}} placeholders (the handout's handout.html).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace walk {

using TemplateValues = std::map<std::string, std::string, std::less<>>;

// `page` with every {{name}} replaced by values[name], in one pass (a value's own text is
// never searched for placeholders). A placeholder alone on its line is a block: its value
// is empty or ends its own last line, and the line's newline goes, so an empty block leaves
// no blank line. {{! ...}} is a comment and goes, with its newline when alone on its line.
// A placeholder without a value, a value without a placeholder, a block value that does
// not end its line or an unclosed {{ are the program's mistakes, not the user's, and
// throw std::logic_error.
std::string fill_page_template(std::string_view page, const TemplateValues& values);

}  // namespace walk
