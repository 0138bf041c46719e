// JSON documents (built as nlohmann::ordered_json, which keeps the order keys were added in)
// written as text laid out for people and for line-based tools. nlohmann's dump() puts
// either every value on a line of its own or the whole document on one line; the files
// here put one record a line (a frame, a span, a material), so that a diff or a reader's
// LINE:COLUMN message points at a record.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace walk {

struct JsonLayout {
  // The containers that put each member on a line of its own, indented two spaces more
  // than the line the container opens on, and the closing bracket on a line of its own
  // (an empty one stays "[]"). Given as JSON pointers with "*" for any array index: ""
  // (the document itself), "/frames", "/time_steps/*/spheres". Every other container is
  // written on one line, members separated by ", ".
  std::vector<std::string> broken;
  // Members of one-line objects that start a continuation line, one column in from their
  // object's opening brace ("/frames/*/joints").
  std::vector<std::string> wrapped;
  // One-line arrays with "," between elements instead of ", " ("[0,0.86,0]").
  bool tight_arrays = false;
};

// `value` as text in `layout` (no newline at the end). Strings, integers and booleans are
// written as nlohmann's dump() writes them (strings escaped, UTF-8 kept, a malformed byte
// as U+FFFD); a double in its shortest round-trip form, as %g writes it when that is as
// short ("0.86", "2", "-0", "1e-08", "1e+300"), infinities and NaN as null.
std::string dump_json(const nlohmann::ordered_json& value, const JsonLayout& layout);

// One member of a larger document as dump_json writes it there: `value` at `pointer`
// ("/frames/*"), appended to `out`, whose last line (indented by `indent`) it continues. A
// long array can so be written a member at a time, without the whole document in memory.
void append_json_at(std::string& out, const nlohmann::ordered_json& value, const JsonLayout& layout,
                    const std::string& pointer, size_t indent);

}  // namespace walk
