#include "solver/model/figure.h"

#include <array>

#include "solver/model/input_error.h"

namespace walk {

namespace {
constexpr std::array<FigureTraits, 4> kTraits{{
    {"monster", 1, false, false, false, false, false},
    {"monster2", 2, true, true, false, false, false},
    {"snowman", 3, true, true, true, true, false},
    {"stick", 3, true, true, true, true, true},
}};
}  // namespace

const FigureTraits& traits(FigureKind figure) {
  return kTraits[static_cast<size_t>(figure)];
}

std::string_view figure_name(FigureKind figure) {
  return traits(figure).name;
}

std::vector<std::string> figure_names() {
  std::vector<std::string> names;
  for (const auto& t : kTraits) names.emplace_back(t.name);
  return names;
}

FigureKind parse_figure(std::string_view name) {
  for (size_t i = 0; i < kTraits.size(); ++i) {
    if (name == kTraits[i].name) return static_cast<FigureKind>(i);
  }
  std::string message =
      "unknown figure '" + std::string(name) + "' (allowed: monster, monster2, snowman, stick)";
  const std::string guess = nearest_name(name, figure_names());
  if (!guess.empty()) message += "; did you mean '" + guess + "'?";
  throw InputError(message);
}

}  // namespace walk
