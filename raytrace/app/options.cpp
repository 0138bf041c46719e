#include "raytrace/app/options.h"

#include <tbb/info.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "raytrace/app/drivers.h"
#include "raytrace/app/image_io.h"
#include "solver/base/enum_names.h"
#include "solver/base/input_error.h"
#include "solver/cli/option_checks.h"

namespace walk::rt {

namespace {

constexpr const char* kDrivers = R"(Drivers:
  still      one frame (--frame K, or --at STATE:FRACTION such as step:0.5; default the
             middle of the first step), any --size. -o FILE.png|FILE.exr (default out/still.png).
  turntable  the camera orbits the frozen pose of --frame/--at in --turntable-frames M
             frames (default 48). -o FOLDER (default out/turntable), frames frame_0000.png…
  sequence   every frame of the walk (or --frames A-B), the camera tracking the figure,
             motion-blurred over --shutter of a frame. -o FOLDER (default out/sequence).
  strip      a plate after Muybridge's: up to --poses N poses along the path, each its own
             numbered panel (side view, orthographic), captioned with its state and time, on
             a grid read left to right, top to bottom; and a contact sheet of 12 frames even
             in time, captioned the same way: -o FILE.png (default out/strip.png) and
             FILE_contact.png.
  assemble DIR checks that DIR holds every frame `sequence` would render with the same
             walk and options (each file there, not partial, its fingerprint this walk's
             and settings', its pixels whole), names each one that is not, a line each,
             and exits 2 without writing anything; else writes --video (default DIR.mp4) at
             the walk's frame rate, 1/dt exactly (dt = 0.0083: 10000/83 fps).
  still --scene FILE.json renders a scene written by --dump-scene (its camera, lights and
             image size; --size, --spp, --seed, -o ... still apply) instead of a walk.
  --bench    traces the default still (--size, default 320x180, 8 spp) and prints rays/s
             beside raw Embree on the same kind of rays, one at a time (rtcIntersect1) and
             in the tracer's packets (rtcIntersect8/16), the tracer's rate also from a
             40-spp render less the 8-spp one (its per-pixel set-up cancelled, as the
             replays have none); camera samples/s; and the time to reach 1% relative RMSE,
             with and without adaptive sampling (--noise; the rays, time and samples it
             saves at equal error), and with independent samples (--sampler independent:
             what the Sobol' points buy). It records the rays of 1 spp only (~130 MB at
             1280x720) and replays them 32 times.
Adaptive sampling (--noise 0.01, --min-spp 8): at 8, 16, 32... samples, each pixel compares
  the first and second half of its samples; their difference estimates its error, taken
  relative to sqrt(pixel x image mean) luminance (the relative error at the image's mean
  brightness, as sRGB shows it elsewhere) and averaged over the 3x3 pixels around it.
  Below --noise, the pixel stops; so does one below twice the image's mean squared error
  at the --spp cap (projected from the halves: at a low cap the figure's edges keep the
  image's error above --noise, and a pixel far below it gains the image little).
  --noise 0 takes --spp samples everywhere.
Bias, on by default (both remove fireflies, both darken what they touch a little):
  --clamp 20 caps each camera sample's radiance at 20, and --regularize 0.3 makes glossy
  lobes after the first bounce at least GGX alpha 0.3 rough. --unbiased turns both off.
Scale past one machine: --frames A-B and --shard i/n (0 <= i < n; auto/n takes i from
SLURM_ARRAY_TASK_ID) split a job into independent pieces; --resume skips frames already
written complete; assemble checks them all and makes the video. Ctrl-C writes the
image so far, marked partial in its metadata, and keeps every finished frame.)";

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

// i/n, or auto/n: i is the Slurm job array's task index. The count stays explicit: a
// re-submitted task is an array of one (SLURM_ARRAY_TASK_COUNT=1), not one shard of one.
Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard " + text + " is not i/n");
  const std::string index = text.substr(0, slash);
  Shard s{0, parse_int("--shard", text.substr(slash + 1))};
  if (index == "auto") {
    const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
    if (task == nullptr || *task == '\0') {
      throw InputError("--shard " + text +
                       ": SLURM_ARRAY_TASK_ID is not set (auto takes the index from a Slurm "
                       "job array's task; elsewhere give i/n)");
    }
    s.index = parse_int("--shard " + text + ": SLURM_ARRAY_TASK_ID", task);
  } else {
    s.index = parse_int("--shard", index);
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw InputError("--shard " + text +
                     (index == "auto" ? " (" + std::to_string(s.index) + ")" : "") +
                     " is out of range; allowed i/n with 0 <= i < n");
  }
  return s;
}

// assemble's default video: DIR.mp4 beside the folder DIR ("out/seq/" → "out/seq.mp4";
// "." → the current folder's name, one up).
std::string video_beside(const std::string& folder) {
  namespace fs = std::filesystem;
  fs::path dir = (fs::path(folder).lexically_normal() / "").parent_path();
  if (dir.filename().empty() || dir.filename() == "." || dir.filename() == "..") {
    std::error_code ec;
    dir = (fs::absolute(folder, ec).lexically_normal() / "").parent_path();
  }
  return dir.string() + ".mp4";
}

constexpr EnumTable<SampleSequence, 2> kSamplerNames{
    {{SampleSequence::Sobol, "sobol"}, {SampleSequence::Independent, "independent"}}};

}  // namespace

int cores_here() {
  return std::max(1, tbb::info::default_concurrency());
}

const char* driver_name(Driver driver) {
  return driver == Driver::Bench ? "bench" : name_of(kDriverNames, driver);
}

std::optional<RenderOptions> parse_options(int argc, char** argv) {
  RenderOptions o;
  for (int i = 0; i < argc; ++i) o.command_line += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{"walk-render: path-traced stills, turntables, sequences and strips of a walk"};
  app.footer(kDrivers);
  std::string driver, frames, shard;
  std::string sky = sky_name(o.look.sky), sampler = name_of(kSamplerNames, o.sequence);
  bool bench = false;
  check_name(app.add_option("driver", driver, "what to render (see Drivers below)"),
             names(kDriverNames), "driver");
  std::string folder;
  app.add_option("folder", folder, "assemble: the sequence's folder (as -o)");
  add_walk_options(app, o.walk);
  add_frame_options(app, o.frame, o.at);
  const CLI::Option* size =
      add_size_option(app, o.width, o.height, {1, kMaxImageSide}, "image size in pixels");
  check_range(app.add_option("--spp", o.spp, "samples per pixel (a cap with --noise)"), 1, kMaxSpp)
      ->capture_default_str();
  check_range_or_zero(app.add_option("--time", o.time_budget,
                                     "seconds per image instead of a fixed --spp; 0 = off"),
                      0.01, kMaxTimeBudget, "s")
      ->capture_default_str();
  app.add_option("--seed", o.seed, "sampler seed (same seed, same image)")->capture_default_str();
  check_range(app.add_option("--threads", o.threads, "worker threads, 0 = every core"), 0, 1024)
      ->capture_default_str();
  app.add_option("-o,--output", o.output, "output file (still, strip) or folder");
  check_name(
      app.add_option("--format", o.format, "image format in folders (a file's extension decides)"),
      image_format_names(), "format")
      ->capture_default_str();
  app.add_option("--dump-scene", o.dump_scene, "write the frame's scene as JSON (docs/render.md)");
  app.add_option("--scene", o.scene,
                 "still: render this --dump-scene JSON instead of solving a walk");
  app.add_option("--video", o.video, "assemble the frames into FILE.mp4 or FILE.gif (ffmpeg)");
  check_range(
      app.add_option("--fps", o.fps, "video frame rate; 0 = the walk's 1/dt (turntable 24)"), 0,
      240)
      ->capture_default_str();
  app.add_option("--frames", frames, "A-B: only frames A to B (inclusive)");
  app.add_option("--shard", shard,
                 "i/n: only every n-th frame from the i-th (0 <= i < n); auto/n: i from "
                 "SLURM_ARRAY_TASK_ID");
  app.add_flag("--resume", o.resume, "skip frames whose output is already complete");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar");
  check_range(
      app.add_option(
          "--noise", o.noise_target,
          "adaptive sampling: from --min-spp on, at 8, 16, 32... samples stop a pixel once the "
          "3x3 window around it has this relative error (from its two "
          "half-buffers, weighted as sRGB shows it) or is below the image's at the --spp cap, "
          "0 = off"),
      0, 1)
      ->capture_default_str();
  check_range(app.add_option("--min-spp", o.min_spp, "adaptive sampling's minimum samples"), 1,
              kMaxSpp)
      ->capture_default_str();
  check_range(app.add_option("--max-depth", o.integrator.max_depth, "bounce limit"), 1, 64)
      ->capture_default_str();
  check_range(app.add_option("--clamp", o.integrator.clamp,
                             "clamp each sample's radiance to this, 0 = off (against fireflies)"),
              0, 1e6)
      ->capture_default_str();
  check_range(app.add_option("--regularize", o.integrator.regularize_alpha,
                             "glossy lobes after the first bounce at least this rough (GGX "
                             "alpha), 0 = off (against caustic fireflies)"),
              0, 1)
      ->capture_default_str();
  bool unbiased = false;
  app.add_flag("--unbiased", unbiased,
               "an unbiased estimator: --clamp 0 --regularize 0 (both on by default)");
  check_name(app.add_option("--sampler", sampler,
                            "sobol: Owen-scrambled Sobol'; independent: plain Monte Carlo"),
             names(kSamplerNames), "sampler")
      ->capture_default_str();
  check_name(app.add_option("--sky", sky, "daylight is Preetham's clear sky"), names(kSkyNames),
             "sky")
      ->capture_default_str();
  check_range(app.add_option("--turbidity", o.look.turbidity, "daylight haze"), 2, 10)
      ->capture_default_str();
  check_range(app.add_option("--sun-elevation", o.look.sun_elevation_degrees, "sun elevation, deg"),
              1, 90, "deg")
      ->capture_default_str();
  check_range(
      app.add_option("--sun-azimuth", o.look.sun_azimuth_degrees, "deg from the walker's right"),
      -360, 360, "deg")
      ->capture_default_str();
  check_range(app.add_option("--sun-radius", o.look.sun_radius_degrees, "angular radius, deg"),
              0.05, 20, "deg")
      ->capture_default_str();
  check_range(app.add_option("--sun", o.look.sun_irradiance, "sun irradiance, 0 = none"), 0, 100)
      ->capture_default_str();
  check_range(app.add_option("--sky-intensity", o.look.sky_intensity, "sky brightness factor"), 0,
              100)
      ->capture_default_str();
  app.add_flag("--area-light", o.look.area_light, "add a soft fill panel left of the camera");
  const CLI::Option* checker =
      check_range(app.add_option("--checker", o.look.checker_size,
                                 "ground checker size, m; 0 = plain (strip: plain unless given)"),
                  0, 100, "m")
          ->capture_default_str();
  app.add_flag("--footprints", o.look.footprints, "print where planted feet stood");
  const CLI::Option* azimuth =
      check_range(app.add_option("--azimuth", o.view.azimuth_degrees, "camera azimuth, deg"), -360,
                  360, "deg")
          ->capture_default_str();
  const CLI::Option* elevation =
      check_range(app.add_option("--elevation", o.view.elevation_degrees, "camera elevation, deg"),
                  -10, 89, "deg")
          ->capture_default_str();
  check_range(app.add_option("--fov", o.vfov_degrees, "vertical field of view, deg"), 5, 120, "deg")
      ->capture_default_str();
  check_range(app.add_option("--aperture", o.aperture, "lens radius, m; 0 = pinhole"), 0, 10, "m")
      ->capture_default_str();
  check_range(app.add_option("--focus", o.focus, "focus distance, m; 0 = on the figure"), 0, 1e4,
              "m")
      ->capture_default_str();
  check_range(app.add_option("--exposure", o.exposure, "exposure, EV"), -10, 10, "EV")
      ->capture_default_str();
  check_range(app.add_option("--shutter", o.shutter, "sequence: shutter open, fraction of a frame"),
              0, 1)
      ->capture_default_str();
  check_range(app.add_option("--turntable-frames", o.turntable_frames, "turntable frames M"), 1,
              kMaxTurntableFrames)
      ->capture_default_str();
  check_range(app.add_option("--poses", o.strip_poses,
                             "strip: at most this many poses (fewer when the walk is too "
                             "short to keep them a figure's width apart)"),
              2, 64)
      ->capture_default_str();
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
    std::string allowed;
    for (const std::string& name : names(kDriverNames)) allowed += name + ", ";
    throw InputError("no driver given; allowed: " + allowed.substr(0, allowed.size() - 2) +
                     " (or --bench)");
  } else {
    o.driver = parse_enum(kDriverNames, driver, "driver");
  }
  o.size_given = size->count() > 0;
  if (unbiased) {
    for (const char* name : {"--clamp", "--regularize"}) {
      if (app.get_option(name)->count() > 0) {
        throw InputError(std::string("--unbiased cannot be combined with ") + name +
                         " (it sets --clamp 0 --regularize 0)");
      }
    }
    o.integrator.clamp = 0.0f;
    o.integrator.regularize_alpha = 0.0f;
  }
  if (!frames.empty()) o.frames = parse_frames(frames);
  if (!shard.empty()) o.shard = parse_shard(shard);
  o.look.sky = parse_enum(kSkyNames, sky, "sky");
  o.sequence = parse_enum(kSamplerNames, sampler, "sampler");
  o.view_given = azimuth->count() > 0 || elevation->count() > 0;
  o.checker_given = checker->count() > 0;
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
        throw InputError("--scene " + o.scene + ": " + name +
                         " cannot be combined with it (the file fixes the walk, pose, camera "
                         "and lights); allowed with --scene: -o, --format, --size, --spp, --time, "
                         "--seed, --threads, --noise, --min-spp, --max-depth, --clamp, "
                         "--regularize, --unbiased, "
                         "--sampler, "
                         "--exposure, --dump-scene, --resume, -q");
      }
    }
  }
  if (!folder.empty()) {
    if (o.driver != Driver::Assemble) {
      throw InputError("unexpected argument " + quoted_text(folder) + " after the driver " +
                       driver + " (only assemble takes a folder; the others -o)");
    }
    if (!o.output.empty() && o.output != folder) {
      throw InputError("assemble " + quoted_text(folder) + ": -o " + quoted_text(o.output) +
                       " names another folder; give one");
    }
    o.output = folder;
  }
  if (o.driver == Driver::Assemble) {
    if (o.output.empty()) throw InputError("assemble needs the sequence's folder: assemble DIR");
    if (o.shard.count > 1)
      throw InputError("assemble checks every frame; --shard is for rendering");
    if (o.video.empty()) {
      o.video = video_beside(o.output);
      o.video_made_up = true;
    }
  }
  if (!o.video.empty()) {
    if (o.driver == Driver::Bench || !driver_info(o.driver).video) {
      throw InputError("--video " + o.video +
                       ": only turntable, sequence and assemble make videos");
    }
    if (o.shard.count > 1) throw InputError("--video cannot be combined with --shard");
    const std::string ext = o.video.size() > 4 ? o.video.substr(o.video.size() - 4) : "";
    if (ext != ".mp4" && ext != ".gif") {
      throw InputError("--video " + o.video + ": allowed endings .mp4, .gif");
    }
  }
  // More threads than cores would only be TBB's warning (printed through -q) and no faster:
  // clamped here, said in one line unless quiet.
  if (const int cores = cores_here(); o.threads > cores) {
    if (!o.quiet) {
      std::fprintf(stderr, "walk-render: --threads %d is more than the %d core%s here; using %d\n",
                   o.threads, cores, cores == 1 ? "" : "s", cores);
    }
    o.threads = cores;
  }
  return o;
}

}  // namespace walk::rt
