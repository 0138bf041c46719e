// The handout's page template and stylesheet, solver/course/handout.html and handout.css,
// compiled in at build time (cmake/embed_text.cmake), so a handout needs no source tree.
#pragma once

#include <string_view>

namespace walk {

extern const std::string_view kHandoutHtml;
extern const std::string_view kHandoutCss;

}  // namespace walk
