// Must not compile, but for another reason than a missing header: the check of the check.
// Run as if it were model_includes_io.cpp, its error must not pass for "solver/io/export.h
// is not found", though the message names that header (tests/CMakeLists.txt). It includes
// nothing, so that it fails in a moment.
static_assert(sizeof(int) == 0, "solver/io/export.h: not this error");
