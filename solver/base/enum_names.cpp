#include "solver/base/enum_names.h"

namespace walk {

std::string unknown_name_message(std::string_view what, std::string_view text,
                                 const std::vector<std::string>& allowed) {
  std::string message = "unknown " + std::string(what) + " " + quoted_text(text);
  if (const std::string guess = nearest_name(text, allowed); !guess.empty()) {
    message += "; did you mean '" + guess + "'?";
  }
  std::string list;
  for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
  return message + " (allowed: " + list + ")";
}

}  // namespace walk
