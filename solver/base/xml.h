// Text made safe inside XML, SVG and HTML (the plots and the handout).
#pragma once

#include <string>
#include <string_view>

namespace walk {

// & < > " become entities.
std::string xml_escape(std::string_view text);

}  // namespace walk
