#include "solver/io/trc.h"

#include "solver/base/input_error.h"
#include "solver/base/number_text.h"
#include "solver/io/gait_lab_markers.h"

namespace walk {

std::string to_trc(const Timeline& tl, const WriteProgress& progress) {
  if (tl.spec.gait != Gait::Natural) {
    throw InputError(
        "--format trc: the gait lab's markers need a natural walk's feet (add --gait natural)");
  }
  const Params& p = tl.spec.params;
  const std::string rate = full_number(1.0 / p.dt);
  const std::string frames = std::to_string(tl.frames.size());
  std::string out = "PathFileType\t4\t(X/Y/Z)\twalk.trc\n";
  out +=
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n";
  out += rate + "\t" + rate + "\t" + frames + "\t" + std::to_string(kMarkerCount) + "\tmm\t" +
         rate + "\t1\t" + frames + "\n";
  std::string names = "Frame#\tTime", axes = "\t";
  for (size_t k = 0; k < kMarkerCount; ++k) {
    names += std::string("\t") + kMarkerNames[k] + "\t\t";
    const std::string n = std::to_string(k + 1);
    axes += "\tX" + n + "\tY" + n + "\tZ" + n;
  }
  out += names + "\n" + axes + "\n\n";
  const MarkerPlacement placement = marker_placement(p);
  const bool trunk = has_trunk(tl.spec.figure);
  for (size_t i = 0; i < tl.frames.size(); ++i) {
    const Frame& f = tl.frames[i];
    if (progress) progress(f.index);
    out += std::to_string(i + 1) + "\t" + full_number(f.time);
    for (const Vec3& m : place_markers(f.joints, trunk, placement)) {
      for (int c = 0; c < 3; ++c) out += "\t" + full_number(1000 * m[c]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace walk
