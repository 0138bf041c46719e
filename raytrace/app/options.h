// walk-render's command line: the walk (shared with walk-solve and walk-preview), the
// driver, what to render (frames, size, samples), the look, and where output goes.
// Every value is checked here, before anything is rendered or written: a bad one is a
// one-line InputError naming the option, the value and the allowed range.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "raytrace/app/walk_scene.h"
#include "raytrace/camera.h"
#include "raytrace/integrator.h"
#include "raytrace/sampler.h"
#include "solver/base/enum_names.h"
#include "solver/cli/walk_options.h"

namespace walk::rt {

enum class Driver { Still, Turntable, Sequence, Strip, Assemble, Bench };
// The drivers the positional argument names; Bench is --bench's. What each does is its
// row of driver_infos() (drivers.h).
inline constexpr EnumTable<Driver, 5> kDriverNames{{
    {Driver::Still, "still"},
    {Driver::Turntable, "turntable"},
    {Driver::Sequence, "sequence"},
    {Driver::Strip, "strip"},
    {Driver::Assemble, "assemble"},
}};
const char* driver_name(Driver driver);  // the names above, and "bench"

inline constexpr int kMaxImageSide = 16384;  // pixels, either side
inline constexpr int kMaxSpp = 1 << 20;
inline constexpr double kMaxTimeBudget = 7 * 24 * 3600.0;  // s: a week
inline constexpr int kMaxTurntableFrames = 10000;

struct FrameRange {
  int first = 0, last = -1;  // inclusive; last < 0: to the end
};

struct Shard {
  int index = 0, count = 1;  // this job renders frames whose position % count == index
};

// The CLI's default: a clamp on each sample keeps rare caustic paths (sun → metal joint →
// ground) from leaving white specks; the clamp is above what tone mapping shows anyway.
inline IntegratorSettings beauty_integrator() {
  IntegratorSettings s;
  s.clamp = 20.0f;
  return s;
}

struct RenderOptions {
  Driver driver = Driver::Still;
  WalkOptions walk;
  std::optional<int> frame;       // --frame K
  std::optional<std::string> at;  // --at STATE:FRACTION
  int width = 1280, height = 720;
  bool size_given = false;
  int spp = 64;
  double time_budget = 0.0;
  uint32_t seed = 1;
  int threads = 0;
  std::string output;  // file (still, strip) or folder (turntable, sequence, assemble)
  std::string dump_scene;
  std::string scene;  // --scene FILE.json: render this dumped scene instead of a walk
  std::string video;
  bool video_made_up = false;        // assemble's default DIR.mp4: a name the program chose
  std::string format = "png";        // an ImageCodec's name, or kEveryFormat (image_io.h)
  std::optional<FrameRange> frames;  // --frames A-B
  Shard shard;
  bool resume = false;
  bool quiet = false;
  float noise_target = 0.01f;
  int min_spp = 8;
  IntegratorSettings integrator = beauty_integrator();
  SampleSequence sequence = SampleSequence::Sobol;  // --sampler
  LookSettings look;
  bool checker_given = false;  // the strip's plate has plain ground unless --checker is given
  ViewAngles view;
  bool view_given = false;  // the strip's plate is a side view unless --azimuth/--elevation
  float vfov_degrees = 30.0f;
  float aperture = 0.0f;  // lens radius, m
  float focus = 0.0f;     // m; 0: on the figure
  float exposure = 0.0f;  // EV
  float shutter = 0.5f;   // sequence: open for this fraction of a frame (0: no blur)
  int turntable_frames = 48;
  int strip_poses = 7;
  int fps = 0;  // 0: the driver's own (DriverInfo: the walk's 1/dt, or 24)
  std::string command_line;
};

// The cores this process may run on (its affinity mask, as TBB counts them): TBB runs no
// more workers than that, and says so on stderr when asked for more.
int cores_here();

// Parses argv. Returns nothing when --help was printed. Throws InputError on bad input.
std::optional<RenderOptions> parse_options(int argc, char** argv);

}  // namespace walk::rt
