// Must not compile, but for another reason than a missing header: the check of the check.
// Run as if it were model_includes_io.cpp, its error must not pass for "solver/io/export.h
// is not found", though the message names that header (tests/CMakeLists.txt).
#include "solver/model/timeline.h"

static_assert(sizeof(walk::Timeline) == 0, "solver/io/export.h: not this error");
