#include "solver/model/figure.h"

#include <array>

namespace walk {

namespace {
constexpr std::array<FigureTraits, 4> kTraits{{
    {name_of(kFigureNames, FigureKind::Monster), 1, false, false, false, false, false},
    {name_of(kFigureNames, FigureKind::Monster2), 2, true, true, false, false, false},
    {name_of(kFigureNames, FigureKind::Snowman), 3, true, true, true, true, false},
    {name_of(kFigureNames, FigureKind::Stick), 3, true, true, true, true, true},
}};
}  // namespace

const FigureTraits& traits(FigureKind figure) {
  return kTraits[static_cast<size_t>(figure)];
}

std::string_view figure_name(FigureKind figure) {
  return name_of(kFigureNames, figure);
}

std::vector<std::string> figure_names() {
  return names(kFigureNames);
}

FigureKind parse_figure(std::string_view name) {
  return parse_enum(kFigureNames, name, "figure");
}

}  // namespace walk
