#include "preview/param_panel.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <span>

#include <fmt/format.h>

#include "solver/base/input_error.h"

namespace preview {

double nudge_step(const walk::ParamSpec& spec) {
  if (spec.integer) return 5;  // N: the F5/F6 step
  const std::string_view unit = spec.unit;
  if (unit == "deg") return 5;
  if (unit == "deg/s") return 10;
  if (unit == "deg/s^2") return 50;
  if (unit == "s") return 0.005;  // dt: 1/200 s, a tenth of the default 0.04 s
  if (unit == "kg") return 1;
  if (unit == "m/s^2") return 0.5;
  return 0.01;  // metres: lengths of the figure, 1 cm
}

int param_value_column() {
  size_t longest = 0;
  for (const walk::ParamSpec& spec : walk::param_specs()) {
    longest = std::max(longest, std::string_view(spec.name).size());
  }
  return 2 + static_cast<int>(longest) + 1;
}

std::string shown_unit(std::string_view unit) {
  if (unit == "deg") return "\u00b0";
  if (unit == "deg/s") return "\u00b0/s";
  if (unit == "deg/s^2") return "\u00b0/s\u00b2";
  if (unit == "m/s^2") return "m/s\u00b2";
  return std::string(unit);
}

std::string param_row(const ParamEditor& editor, int index, const walk::Params& params) {
  const walk::ParamSpec& spec = walk::param_specs()[static_cast<size_t>(index)];
  const bool here = index == editor.selected;
  const std::string value = here && editor.typing
                                ? *editor.typing + "_"
                                : walk::format_number(walk::written_value(spec, params), 4);
  // Names are ASCII, so their bytes are their columns; the mark is one character and a space.
  const std::string_view name = spec.name;
  const size_t padding = static_cast<size_t>(param_value_column()) - 2 - name.size();
  const std::string unit = shown_unit(spec.unit);
  // A degree sign sits on its number ("40°"), a unit of letters a space after it.
  const bool attached = unit.rfind("\u00b0", 0) == 0 || unit.empty();
  return fmt::format("{}{}{}{}{}{}", here ? "\u2192 " : "  ", name, std::string(padding, ' '),
                     value, attached ? "" : " ", unit);
}

bool gait_uses(std::string_view name, walk::Gait gait) {
  static constexpr std::array<std::string_view, 10> kSeedOnly = {
      "theta1", "s", "N", "c1", "c2", "dtheta4", "clearance", "body_mass", "leg_mass", "fall"};
  static constexpr std::array<std::string_view, 4> kNaturalOnly = {"froude", "speed", "duty",
                                                                   "knee_swing"};
  const auto& others = gait == walk::Gait::Natural
                           ? std::span<const std::string_view>(kSeedOnly)
                           : std::span<const std::string_view>(kNaturalOnly);
  return std::find(others.begin(), others.end(), name) == others.end();
}

std::string unused_note(std::string_view name, walk::Gait gait) {
  if (gait_uses(name, gait)) return "";
  return gait == walk::Gait::Natural
             ? " (a natural walk does not use it: froude, duty and knee_swing set its pace and "
               "stride; g: the seed's gait)"
             : " (the seed's walk does not use it: only a natural walk does, g)";
}

bool is_value_character(std::string_view key) {
  return key.size() == 1 && (std::isdigit(static_cast<unsigned char>(key[0])) ||
                             std::strchr(".-+e", key[0]) != nullptr);
}

}  // namespace preview
