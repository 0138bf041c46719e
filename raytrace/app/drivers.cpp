#include "raytrace/app/drivers.h"

#include <array>

namespace walk::rt {

namespace {

// clang-format off
constexpr std::array<DriverInfo, 5> kDriverRows{{
    // driver            jobs            size        video  1/dt   fps  renders
    {Driver::Still,     still_jobs,     1280, 720,  false, false, 0,   true},
    {Driver::Turntable, turntable_jobs, 640,  360,  true,  false, 24,  true},
    {Driver::Sequence,  sequence_jobs,  640,  360,  true,  true,  0,   true},
    {Driver::Strip,     strip_jobs,     1600, 600,  false, false, 0,   true},
    // The sequence's frames, at the sequence's size, checked and made into its video.
    {Driver::Assemble,  sequence_jobs,  640,  360,  true,  true,  0,   false},
}};
// clang-format on

}  // namespace

std::span<const DriverInfo> driver_infos() {
  return kDriverRows;
}

const DriverInfo& driver_info(Driver driver) {
  for (const DriverInfo& info : kDriverRows) {
    if (info.driver == driver) return info;
  }
  return kDriverRows.front();  // Bench has no row: it runs no jobs
}

}  // namespace walk::rt
