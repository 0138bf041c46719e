// Must not compile: solver/model may not see solver/io (tests/CMakeLists.txt expects failure).
#include "solver/io/export.h"
