#include "solver/course/page_template.h"

#include <set>
#include <stdexcept>

namespace walk {

std::string fill_page_template(std::string_view page, const TemplateValues& values) {
  std::string out;
  std::set<std::string_view> used;
  size_t at = 0;
  while (at < page.size()) {
    const size_t open = page.find("{{", at);
    if (open == std::string_view::npos) {
      out += page.substr(at);
      break;
    }
    const size_t close = page.find("}}", open + 2);
    if (close == std::string_view::npos) {
      throw std::logic_error("page template: {{ without }} at offset " + std::to_string(open));
    }
    out += page.substr(at, open - at);
    const std::string_view name = page.substr(open + 2, close - open - 2);
    at = close + 2;
    const bool block =
        (open == 0 || page[open - 1] == '\n') && at < page.size() && page[at] == '\n';
    if (block) ++at;
    if (name.starts_with('!')) continue;
    const auto value = values.find(name);
    if (value == values.end()) {
      throw std::logic_error("page template: no value for {{" + std::string(name) + "}}");
    }
    if (block && !value->second.empty() && value->second.back() != '\n') {
      throw std::logic_error("page template: {{" + std::string(name) +
                             "}} is a block but its value does not end its line");
    }
    used.insert(value->first);
    out += value->second;
  }
  for (const auto& [name, value] : values) {
    if (used.count(name) == 0) {
      throw std::logic_error("page template: a value for {{" + name + "}}, which it lacks");
    }
  }
  return out;
}

}  // namespace walk
