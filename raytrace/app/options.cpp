#include "raytrace/app/options.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "solver/model/input_error.h"

namespace walk::rt {

namespace {

constexpr const char* kDrivers = R"(Drivers:
  still      one frame (--frame K, or --at STATE:FRACTION such as step:0.5; default the
             middle of the first step), any --size. -o FILE.png|FILE.exr (default out/still.png).
  turntable  the camera orbits the frozen pose of --frame/--at in --turntable-frames M
             frames (default 48). -o FOLDER (default out/turntable), frames frame_0000.png…
  sequence   every frame of the walk (or --frames A-B), the camera tracking the figure,
             motion-blurred over --shutter of a frame. -o FOLDER (default out/sequence).
  strip      the whole walk in one stroboscopic image, up to --poses N poses along the path
             (Muybridge's plates), and a contact sheet of frames beside it:
             -o FILE.png (default out/strip.png) and FILE_contact.png.
  still --scene FILE.json renders a scene written by --dump-scene (its camera, lights and
             image size; --size, --spp, --seed, -o ... still apply) instead of a walk.
  --bench    traces the default still and prints rays/s beside raw Embree on the same
             rays, camera samples/s, and the time to reach 1% relative RMSE.
Scale past one machine: --frames A-B and --shard i/n (0 <= i < n) split a job into
independent pieces; --resume skips frames already written complete. Ctrl-C writes the
image so far, marked partial in its metadata, and keeps every finished frame.)";

template <typename T>
void require_range(const char* option, T value, T lo, T hi, const std::string& unit = "") {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << option << " " << value << " is out of range; allowed [" << lo << ", " << hi << "]" << unit;
    throw InputError(s.str());
  }
}

void parse_size(const std::string& text, RenderOptions& o) {
  const size_t x = text.find('x');
  int w = 0, h = 0;
  size_t used_w = 0, used_h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    w = std::stoi(text.substr(0, x), &used_w);
    h = std::stoi(text.substr(x + 1), &used_h);
  } catch (const std::exception&) {
    throw InputError("--size " + text + " is not WIDTHxHEIGHT (e.g. 1280x720)");
  }
  if (used_w != x || used_h != text.size() - x - 1) {
    throw InputError("--size " + text + " is not WIDTHxHEIGHT (e.g. 1280x720)");
  }
  if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide) {
    throw InputError("--size " + text + " is out of range; each side allowed [1, " +
                     std::to_string(kMaxImageSide) + "]");
  }
  o.width = w;
  o.height = h;
}

int parse_int(const std::string& option, const std::string& text) {
  size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw InputError(option + " " + text + " is not an integer");
  }
  return value;
}

FrameRange parse_frames(const std::string& text) {
  const size_t dash = text.find('-', 1);
  FrameRange r;
  if (dash == std::string::npos) {
    r.first = r.last = parse_int("--frames", text);
  } else {
    r.first = parse_int("--frames", text.substr(0, dash));
    r.last = parse_int("--frames", text.substr(dash + 1));
  }
  if (r.first < 0 || r.last < r.first) {
    throw InputError("--frames " + text + " must be A-B with 0 <= A <= B");
  }
  return r;
}

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard " + text + " is not i/n");
  Shard s{parse_int("--shard", text.substr(0, slash)),
          parse_int("--shard", text.substr(slash + 1))};
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw InputError("--shard " + text + " is out of range; allowed i/n with 0 <= i < n");
  }
  return s;
}

Driver parse_driver(const std::string& name) {
  for (Driver d : {Driver::Still, Driver::Turntable, Driver::Sequence, Driver::Strip}) {
    if (name == driver_name(d)) return d;
  }
  std::string message = "unknown driver '" + name + "'; allowed: still, turntable, sequence, strip";
  const std::string near = nearest_name(name, {"still", "turntable", "sequence", "strip"});
  if (!near.empty()) message += " (did you mean " + near + "?)";
  throw InputError(message);
}

SkyKind parse_sky(const std::string& name) {
  for (SkyKind k : {SkyKind::Uniform, SkyKind::Gradient, SkyKind::Daylight}) {
    if (name == sky_name(k)) return k;
  }
  throw InputError("--sky " + name + " is unknown; allowed: uniform, gradient, daylight");
}

}  // namespace

const char* driver_name(Driver driver) {
  switch (driver) {
    case Driver::Still:
      return "still";
    case Driver::Turntable:
      return "turntable";
    case Driver::Sequence:
      return "sequence";
    case Driver::Strip:
      return "strip";
    case Driver::Bench:
      return "bench";
  }
  return "?";
}

std::optional<RenderOptions> parse_options(int argc, char** argv) {
  RenderOptions o;
  for (int i = 0; i < argc; ++i) o.command_line += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{"walk-render: path-traced stills, turntables, sequences and strips of a walk"};
  app.footer(kDrivers);
  std::string driver, size, frames, shard, sky, sampler;
  bool bench = false;
  std::optional<int> frame;
  app.add_option("driver", driver, "still | turntable | sequence | strip");
  add_walk_options(app, o.walk);
  app.add_option("--frame", frame, "frame number K (from 0)");
  app.add_option("--at", o.at, "STATE:FRACTION[:STEP], e.g. step:0.5 (mid-stride)");
  app.add_option("--size", size, "WIDTHxHEIGHT, each side 1 to 16384 (default 1280x720)");
  app.add_option("--spp", o.spp,
                 "samples per pixel, 1 to 1048576 (default 64; a cap with --noise)");
  app.add_option("--time", o.time_budget, "seconds per image instead of a fixed --spp");
  app.add_option("--seed", o.seed, "sampler seed (same seed, same image)");
  app.add_option("--threads", o.threads, "worker threads, 0 = every core (default)");
  app.add_option("-o,--output", o.output, "output file (still, strip) or folder");
  app.add_option("--format", o.format, "png | exr | both (folders; a file's extension decides)");
  app.add_option("--dump-scene", o.dump_scene, "write the frame's scene as JSON (docs/render.md)");
  app.add_option("--scene", o.scene,
                 "still: render this --dump-scene JSON instead of solving a walk");
  app.add_option("--video", o.video, "assemble the frames into FILE.mp4 or FILE.gif (ffmpeg)");
  app.add_option("--fps", o.fps, "video frame rate (default: the walk's 1/dt; turntable 24)");
  app.add_option("--frames", frames, "A-B: only frames A to B (inclusive)");
  app.add_option("--shard", shard, "i/n: only every n-th frame from the i-th (0 <= i < n)");
  app.add_flag("--resume", o.resume, "skip frames whose output is already complete");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar");
  app.add_option("--noise", o.noise_target,
                 "adaptive sampling: stop a pixel at this relative error, 0 = off (default 0.01)");
  app.add_option("--min-spp", o.min_spp, "adaptive sampling's minimum samples (default 16)");
  app.add_option("--max-depth", o.integrator.max_depth, "bounce limit, 1 to 64 (default 8)");
  app.add_option("--clamp", o.integrator.clamp,
                 "clamp each sample's radiance to this, 0 = off (default 20; against fireflies)");
  app.add_option("--regularize", o.integrator.regularize_alpha,
                 "glossy lobes after the first bounce at least this rough (GGX alpha), 0 to 1; "
                 "0 = off (default 0.3; against caustic fireflies)");
  app.add_option("--sampler", sampler,
                 "sobol (default: Owen-scrambled Sobol') | independent (plain Monte Carlo)");
  app.add_option("--sky", sky, "uniform | gradient | daylight (default, Preetham)");
  app.add_option("--turbidity", o.look.turbidity, "daylight haze, 2 to 10 (default 3)");
  app.add_option("--sun-elevation", o.look.sun_elevation_degrees, "deg, 1 to 90 (default 42)");
  app.add_option("--sun-azimuth", o.look.sun_azimuth_degrees,
                 "deg from the walker's right (default -35)");
  app.add_option("--sun-radius", o.look.sun_radius_degrees,
                 "angular radius, deg, 0.05 to 20 (default 1.2)");
  app.add_option("--sun", o.look.sun_irradiance, "sun irradiance, 0 (none) to 100 (default 3)");
  app.add_option("--sky-intensity", o.look.sky_intensity, "sky brightness factor (default 1)");
  app.add_flag("--area-light", o.look.area_light, "add a soft fill panel left of the camera");
  app.add_option("--checker", o.look.checker_size,
                 "ground checker size, m; 0 = plain (default 0.25)");
  app.add_flag("--footprints", o.look.footprints, "print where planted feet stood");
  auto* azimuth =
      app.add_option("--azimuth", o.view.azimuth_degrees, "camera azimuth, deg (default 20)");
  auto* elevation =
      app.add_option("--elevation", o.view.elevation_degrees, "camera elevation, deg (default 12)");
  app.add_option("--fov", o.vfov_degrees, "vertical field of view, deg, 5 to 120 (default 30)");
  app.add_option("--aperture", o.aperture, "lens radius, m (0: pinhole, default)");
  app.add_option("--focus", o.focus, "focus distance, m (default: on the figure)");
  app.add_option("--exposure", o.exposure, "EV, -10 to 10 (default 0)");
  app.add_option("--shutter", o.shutter,
                 "sequence: shutter open, fraction of a frame, 0 to 1 (default 0.5)");
  app.add_option("--turntable-frames", o.turntable_frames, "turntable frames M (default 48)");
  app.add_option("--poses", o.strip_poses,
                 "strip: at most this many poses, 2 to 64 (default 7; fewer when the walk "
                 "is too short to keep them a figure's width apart)");
  app.add_flag("--bench", bench, "print the benchmark and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (const size_t nl = what.find('\n'); nl != std::string::npos) what.resize(nl);
    throw InputError(what);
  }

  if (bench) {
    o.driver = Driver::Bench;
  } else if (driver.empty()) {
    throw InputError("no driver given; allowed: still, turntable, sequence, strip (or --bench)");
  } else {
    o.driver = parse_driver(driver);
  }
  o.frame = frame;
  if (frame && o.at) throw InputError("--frame and --at both given; use one");
  if (frame) require_range("--frame", *frame, 0, 1 << 30);
  if (o.at) parse_state_at(*o.at);  // checked now, applied once the walk is solved
  if (!size.empty()) {
    parse_size(size, o);
    o.size_given = true;
  }
  require_range("--spp", o.spp, 1, kMaxSpp);
  if (o.time_budget != 0.0) require_range("--time", o.time_budget, 0.01, kMaxTimeBudget, " s");
  require_range("--threads", o.threads, 0, 1024);
  if (o.format != "png" && o.format != "exr" && o.format != "both") {
    throw InputError("--format " + o.format + " is unknown; allowed: png, exr, both");
  }
  if (!frames.empty()) o.frames = parse_frames(frames);
  if (!shard.empty()) o.shard = parse_shard(shard);
  require_range("--noise", o.noise_target, 0.0f, 1.0f);
  require_range("--min-spp", o.min_spp, 1, kMaxSpp);
  require_range("--max-depth", o.integrator.max_depth, 1, 64);
  require_range("--clamp", o.integrator.clamp, 0.0f, 1e6f);
  if (!sky.empty()) o.look.sky = parse_sky(sky);
  require_range("--regularize", o.integrator.regularize_alpha, 0.0f, 1.0f);
  if (sampler == "independent") {
    o.sequence = SampleSequence::Independent;
  } else if (!sampler.empty() && sampler != "sobol") {
    throw InputError("--sampler " + sampler + " is unknown; allowed: sobol, independent");
  }
  require_range("--turbidity", o.look.turbidity, 2.0f, 10.0f);
  require_range("--sun-elevation", o.look.sun_elevation_degrees, 1.0f, 90.0f, " deg");
  require_range("--sun-azimuth", o.look.sun_azimuth_degrees, -360.0f, 360.0f, " deg");
  require_range("--sun-radius", o.look.sun_radius_degrees, 0.05f, 20.0f, " deg");
  require_range("--sun", o.look.sun_irradiance, 0.0f, 100.0f);
  require_range("--sky-intensity", o.look.sky_intensity, 0.0f, 100.0f);
  require_range("--checker", o.look.checker_size, 0.0f, 100.0f, " m");
  require_range("--azimuth", o.view.azimuth_degrees, -360.0f, 360.0f, " deg");
  require_range("--elevation", o.view.elevation_degrees, -10.0f, 89.0f, " deg");
  o.view_given = azimuth->count() > 0 || elevation->count() > 0;
  require_range("--fov", o.vfov_degrees, 5.0f, 120.0f, " deg");
  require_range("--aperture", o.aperture, 0.0f, 10.0f, " m");
  require_range("--focus", o.focus, 0.0f, 1e4f, " m");
  require_range("--exposure", o.exposure, -10.0f, 10.0f, " EV");
  require_range("--shutter", o.shutter, 0.0f, 1.0f);
  require_range("--turntable-frames", o.turntable_frames, 1, kMaxTurntableFrames);
  require_range("--poses", o.strip_poses, 2, 64);
  require_range("--fps", o.fps, 0, 240);
  if (!o.scene.empty()) {
    if (o.driver != Driver::Still) {
      throw InputError("--scene " + o.scene + ": only the still driver renders a scene file");
    }
    // The file fixes the figure, its pose, the camera and the lights: an option that would
    // change them is refused rather than silently ignored.
    // clang-format off
    const char* const fixed_by_file[] = {
        "--figure", "--lesson", "--steps", "--ik", "--fall", "--set", "--frame", "--at",
        "--sky", "--turbidity", "--sun-elevation", "--sun-azimuth", "--sun-radius", "--sun",
        "--sky-intensity", "--area-light", "--checker", "--footprints", "--azimuth",
        "--elevation", "--fov", "--aperture", "--focus", "--shutter", "--poses",
        "--turntable-frames"};
    // clang-format on
    for (const char* name : fixed_by_file) {
      if (app.get_option(name)->count() > 0) {
        throw InputError(
            "--scene " + o.scene + ": " + name +
            " cannot be combined with it (the file fixes the walk, pose, camera "
            "and lights); allowed with --scene: -o, --format, --size, --spp, --time, "
            "--seed, --threads, --noise, --min-spp, --max-depth, --clamp, --regularize, --sampler, "
            "--exposure, --dump-scene, --resume, -q");
      }
    }
  }
  if (!o.video.empty()) {
    if (o.driver != Driver::Turntable && o.driver != Driver::Sequence) {
      throw InputError("--video " + o.video + ": only turntable and sequence make videos");
    }
    if (o.shard.count > 1) throw InputError("--video cannot be combined with --shard");
    const std::string ext = o.video.size() > 4 ? o.video.substr(o.video.size() - 4) : "";
    if (ext != ".mp4" && ext != ".gif") {
      throw InputError("--video " + o.video + ": allowed endings .mp4, .gif");
    }
  }
  return o;
}

}  // namespace walk::rt
