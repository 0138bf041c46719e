#include "solver/model/ik.h"

#include "solver/model/input_error.h"

namespace walk {

const char* ik_mode_name(IkMode mode) {
  return mode == IkMode::Exact ? "exact" : "seed";
}

IkMode parse_ik_mode(const std::string& name) {
  if (name == "exact") return IkMode::Exact;
  if (name == "seed") return IkMode::Seed;
  throw InputError("--ik = '" + name + "' is not an IK mode (allowed: exact, seed)");
}

}  // namespace walk
