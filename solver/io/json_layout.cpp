#include "solver/io/json_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace walk {

namespace {

using nlohmann::ordered_json;

bool listed(const std::vector<std::string>& pointers, const std::string& pointer) {
  return std::find(pointers.begin(), pointers.end(), pointer) != pointers.end();
}

class Writer {
 public:
  // Appends to `out`, whose last line is indented by `indent`.
  Writer(const JsonLayout& layout, std::string& out, size_t indent)
      : layout_(layout), out_(out), line_indent_(indent) {}

  void value(const ordered_json& v, const std::string& pointer) {
    if (!v.is_structured()) return leaf(v);
    const bool object = v.is_object();
    out_ += object ? '{' : '[';
    if (v.empty()) {
      out_ += object ? '}' : ']';
      return;
    }
    if (listed(layout_.broken, pointer)) {
      broken(v, pointer);
    } else {
      one_line(v, pointer);
    }
    out_ += object ? '}' : ']';
  }

 private:
  void leaf(const ordered_json& v) {
    if (v.is_number_float()) {
      // fmt's shortest form (Dragonbox) rather than nlohmann's Grisu2, which now and then
      // is not shortest: 2.1602344771299998e-14 for the double nearest 2.16023447713e-14.
      const double x = v.get<double>();
      if (std::isfinite(x)) {
        fmt::format_to(std::back_inserter(out_), "{}", x);
      } else {
        out_ += "null";
      }
      return;
    }
    out_ += v.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
  }

  void key(const std::string& k) {
    leaf(ordered_json(k));
    out_ += ": ";
  }

  static std::string child(const std::string& pointer, const ordered_json& container,
                           const std::string& key) {
    return pointer + "/" + (container.is_array() ? std::string("*") : key);
  }

  void new_line(size_t indent) {
    out_ += '\n';
    out_.append(indent, ' ');
    line_indent_ = indent;
  }

  void broken(const ordered_json& v, const std::string& pointer) {
    const size_t indent = line_indent_;
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!first) out_ += ',';
      first = false;
      new_line(indent + 2);
      if (v.is_object()) key(it.key());
      value(*it, child(pointer, v, v.is_object() ? it.key() : ""));
    }
    new_line(indent);
  }

  void one_line(const ordered_json& v, const std::string& pointer) {
    const size_t brace_column = out_.size() - 1 - (out_.rfind('\n') + 1);
    const char* separator = v.is_array() && layout_.tight_arrays ? "," : ", ";
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string at = child(pointer, v, v.is_object() ? it.key() : "");
      if (v.is_object() && !first && listed(layout_.wrapped, at)) {
        out_ += ',';
        new_line(brace_column + 1);
      } else if (!first) {
        out_ += separator;
      }
      first = false;
      if (v.is_object()) key(it.key());
      value(*it, at);
    }
  }

  const JsonLayout& layout_;
  std::string& out_;
  size_t line_indent_ = 0;  // of the line being written
};

}  // namespace

std::string dump_json(const nlohmann::ordered_json& value, const JsonLayout& layout) {
  std::string text;
  append_json_at(text, value, layout, "", 0);
  return text;
}

void append_json_at(std::string& out, const nlohmann::ordered_json& value, const JsonLayout& layout,
                    const std::string& pointer, size_t indent) {
  Writer writer(layout, out, indent);
  writer.value(value, pointer);
}

}  // namespace walk
