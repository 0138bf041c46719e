#include "solver/model/ik.h"

#include "solver/base/input_error.h"
#include "solver/model/params.h"

namespace walk {

const char* ik_mode_name(IkMode mode) {
  return name_of(kIkModeNames, mode);
}

IkSettings IkSettings::from(const Params& p) {
  IkSettings s;
  s.L = p.L;
  s.zeta_max = p.zeta_max;
  s.sv_threshold = p.sv_threshold;
  s.damping = p.damping;
  return s;
}

IkMode parse_ik_mode(const std::string& name) {
  return parse_enum(kIkModeNames, name, "IK mode");
}

}  // namespace walk
