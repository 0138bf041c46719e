#include "solver/model/ik.h"

#include "solver/base/input_error.h"

namespace walk {

const char* ik_mode_name(IkMode mode) {
  return name_of(kIkModeNames, mode);
}

IkMode parse_ik_mode(const std::string& name) {
  return parse_enum(kIkModeNames, name, "IK mode");
}

}  // namespace walk
