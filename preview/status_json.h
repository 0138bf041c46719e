// One-line JSON for scripts and tests: where the player is and what the walk is
// (--print-status), and where the joints landed in a snapshot (--print-joints).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "preview/controller.h"

namespace preview {

std::string status_json(const ViewState& state);

// {"file": path, "joints": {"hip": [x, y], ...}} in pixels, origin top-left.
std::string joints_json(const std::string& path,
                        const std::vector<std::pair<std::string, glm::dvec2>>& joints);

}  // namespace preview
