// The class view of the stick person at its defaults, as `walk-preview --figure stick`
// opens it: the state most controller tests start from.
#pragma once

#include "preview/controller.h"
#include "solver/model/params.h"

namespace preview {

inline ViewState stick_view(void (*edit)(walk::Params&) = nullptr) {
  walk::WalkSpec spec;
  spec.figure = walk::FigureKind::Stick;
  spec.params = walk::default_params(spec.figure);
  if (edit) edit(spec.params);
  return ViewState{Session(spec)};
}

}  // namespace preview
