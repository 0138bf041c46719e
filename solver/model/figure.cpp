#include "solver/model/figure.h"

namespace walk {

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
