#include "raytrace/app/bench.h"

#include <sys/resource.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <string>

#include "raytrace/app/drivers.h"
#include "raytrace/app/image_io.h"
#include "raytrace/renderer.h"
#include "raytrace/tonemap.h"

namespace walk::rt {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The process's CPU time (every thread, user and system).
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The recorded rays are replayed this many times each round: the recording keeps one
// sample per pixel (an eighth of the 8-spp render's rays), not all of them. As many
// replays as the tracer's marginal samples (kMarginalSpp), so both are timed over as many
// rays: 0.3 s at the default size, where 8 (0.07 s) left the ratio ±7 % from run to run.
constexpr int kReplays = 32;
// The tracer's rays alone: a render of this many spp more than the 8-spp one, less it.
constexpr int kMarginalSpp = 32;

// Re-traces recorded rays with bare rtcIntersect1 / rtcOccluded1: no shading, no sampling.
double raw_single_seconds(const Scene& scene, const RayLog& hits, const RayLog& shadows,
                          tbb::task_arena& arena) {
  const RTCScene handle = scene.handle();
  auto to_rtc = [](const Ray& r) {
    RTCRay q;
    q.org_x = r.origin.x, q.org_y = r.origin.y, q.org_z = r.origin.z, q.tnear = 0.0f;
    q.dir_x = r.direction.x, q.dir_y = r.direction.y, q.dir_z = r.direction.z;
    q.time = r.time, q.tfar = r.t_max, q.mask = 0xffffffffu, q.id = 0, q.flags = 0;
    return q;
  };
  const auto start = Clock::now();
  arena.execute([&] {
    for (int replay = 0; replay < kReplays; ++replay) {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, hits.rays.size(), 4096),
                        [&](const tbb::blocked_range<size_t>& range) {
                          RTCIntersectContext context;
                          rtcInitIntersectContext(&context);
                          for (size_t i = range.begin(); i != range.end(); ++i) {
                            RTCRayHit rh;
                            rh.ray = to_rtc(hits.rays[i]);
                            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                            rtcIntersect1(handle, &context, &rh);
                          }
                        });
      tbb::parallel_for(tbb::blocked_range<size_t>(0, shadows.rays.size(), 4096),
                        [&](const tbb::blocked_range<size_t>& range) {
                          RTCIntersectContext context;
                          rtcInitIntersectContext(&context);
                          for (size_t i = range.begin(); i != range.end(); ++i) {
                            RTCRay r = to_rtc(shadows.rays[i]);
                            rtcOccluded1(handle, &context, &r);
                          }
                        });
    }
  });
  return seconds_since(start);
}

// Re-traces the recorded rays in the tracer's own groups and packets (Scene::intersect and
// occluded with nothing to fill: rtcIntersect8/16, rtcOccluded8/16, coherent flag), so the
// only difference left from the tracer is what it does between the packets.
double raw_packet_seconds(const Scene& scene, const RayLog& hits, const RayLog& shadows,
                          tbb::task_arena& arena) {
  auto replay = [&](const RayLog& log, bool shadow) {
    std::vector<size_t> starts(log.groups.size() + 1, 0);
    for (size_t g = 0; g < log.groups.size(); ++g) starts[g + 1] = starts[g] + log.groups[g];
    tbb::parallel_for(tbb::blocked_range<size_t>(0, log.groups.size(), 16),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t g = range.begin(); g != range.end(); ++g) {
                          const std::span<const Ray> group(&log.rays[starts[g]], log.groups[g]);
                          if (shadow) {
                            scene.occluded(group, {});
                          } else {
                            scene.intersect(group, {});
                          }
                        }
                      });
  };
  const auto start = Clock::now();
  arena.execute([&] {
    for (int r = 0; r < kReplays; ++r) {
      replay(hits, false);
      replay(shadows, true);
    }
  });
  return seconds_since(start);
}

double relative_rmse(const Image& image, const Image& reference) {
  double error = 0.0, mean = 0.0;
  for (size_t i = 0; i < image.color.size(); ++i) {
    const double d = luminance(image.color[i]) - luminance(reference.color[i]);
    error += d * d;
    mean += luminance(reference.color[i]);
  }
  const double n = static_cast<double>(image.color.size());
  return std::sqrt(error / n) / (mean / n);
}

// The share of the squared error that sits in the worst `fraction` of pixels: near
// `fraction` for even grain, near 1 when a few fireflies dominate.
double worst_share(const Image& image, const Image& reference, double fraction) {
  std::vector<double> errors(image.color.size());
  for (size_t i = 0; i < errors.size(); ++i) {
    const double d = luminance(image.color[i]) - luminance(reference.color[i]);
    errors[i] = d * d;
  }
  std::sort(errors.begin(), errors.end(), std::greater<>());
  const size_t worst =
      std::max<size_t>(1, static_cast<size_t>(fraction * static_cast<double>(errors.size())));
  const double total = std::accumulate(errors.begin(), errors.end(), 0.0);
  return total > 0.0 ? std::accumulate(errors.begin(), errors.begin() + worst, 0.0) / total : 0.0;
}

// A render's error against the reference, and what it cost.
// CPU seconds beside wall seconds: on a shared machine the wall clock also counts the
// time other programs held the cores, the CPU clock much less of it.
// And the rays traced: the work done, which no other load changes and which, unlike the
// camera samples, counts a sample of the figure (bounces, shadow rays) above one of sky.
struct Point {
  int spp;
  double seconds, cpu_seconds, samples, rays, linear, display;
};

// The cost at which the error (`metric`) reaches `error`, interpolated in log-log between
// two measured points (error ~ cost^-slope between them; beyond them, extrapolated).
double cost_at_error(double error, const Point& lo, const Point& hi, double Point::*cost,
                     double Point::*metric = &Point::linear) {
  const double f = std::log(lo.*metric / error) / std::log(lo.*metric / hi.*metric);
  return std::exp(std::log(lo.*cost) + f * (std::log(hi.*cost) - std::log(lo.*cost)));
}

// printf onto the end of a string.
[[gnu::format(printf, 2, 3)]] void appendf(std::string& out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  char buffer[1024];
  const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  if (n > 0) out.append(buffer, std::min(static_cast<size_t>(n), sizeof buffer - 1));
}

// |luminance error| × 10 as grey: where the noise is (-o FILE.png).
void write_error_map(const std::string& path, const Image& image, const Image& reference) {
  Image map = image;
  for (size_t i = 0; i < map.color.size(); ++i) {
    map.color[i] =
        Color(10.0f * std::abs(luminance(image.color[i]) - luminance(reference.color[i])));
  }
  write_image(path, map, ToneSettings{},
              {{"walk:content", "10 x |luminance error| against the reference"}});
}

// What a viewer sees: exposure, the tone curve and sRGB encoding, as the PNG has it
// (before dithering and quantisation).
Image displayed(const Image& image, float exposure_ev) {
  Image out = image;
  const float scale = std::exp2(exposure_ev);
  for (Color& c : out.color) {
    const Color t = tone_map(c * scale);
    c = {srgb_encode(t.r), srgb_encode(t.g), srgb_encode(t.b)};
  }
  return out;
}

}  // namespace

int run_bench(const RenderOptions& given) {
  // The default scene is the main job's still (scripts/main.sh): the stick person at
  // mid-stride. --figure, --at and the look options choose another.
  RenderOptions options = given;
  if (!options.walk.figure_given && options.walk.lesson.empty()) options.walk.figure = "stick";
  const int width = options.size_given ? options.width : 320;
  const int height = options.size_given ? options.height : 180;
  const SceneDesc desc = still_scene(options, width, height);
  const EmbreeDevice device;
  const Scene scene(device, desc);
  const Lights lights = make_lights(desc);
  const Camera camera(desc.camera, width, height);
  const int threads =
      options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);

  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = 8;
  s.seed = options.seed;
  s.threads = threads;
  s.integrator = options.integrator;
  s.sequence = options.sequence;
  const std::string where = options.at      ? *options.at
                            : options.frame ? "frame " + std::to_string(*options.frame)
                                            : "mid-stride";
  std::printf("walk-render --bench: %s at %s, %dx%d, %d threads, Embree packets of %d\n",
              options.walk.figure.c_str(), where.c_str(), width, height, threads,
              scene.packet_width());

  // The same kind of rays three ways: timed as the path tracer runs them, and recorded and
  // re-traced bare, one at a time and in the tracer's packets. Each is timed kRounds times,
  // in turn, and the fastest kept: other load on the machine only ever slows a round down.
  // The recording keeps one sample per pixel (the timed render's first eighth: ~130 MB of
  // rays at 1280x720, not ~1 GB), replayed kReplays times.
  constexpr int kRounds = 5;
  RenderSettings recording = s;
  recording.record_rays = true;
  recording.spp = 1;
  const RenderResult recorded = render(scene, lights, camera, recording);
  // The tracer timed twice, at 8 and 40 spp: a render also pays for what the replays do
  // not (its per-pixel sums allocated and zeroed, the image resolved: about a tenth of an
  // 8-spp render), and the difference of the two cancels that, leaving the cost of the
  // 32 spp more, rays alone.
  RenderSettings longer = s;
  longer.spp = s.spp + kMarginalSpp;
  RenderResult timed, timed_longer;
  double raw_single = std::numeric_limits<double>::infinity();
  double raw_packets = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kRounds; ++round) {
    RenderResult r = render(scene, lights, camera, s);
    if (round == 0 || r.seconds < timed.seconds) timed = std::move(r);
    RenderResult d = render(scene, lights, camera, longer);
    if (round == 0 || d.seconds < timed_longer.seconds) timed_longer = std::move(d);
    raw_single = std::min(raw_single, raw_single_seconds(scene, recorded.intersect_rays,
                                                         recorded.occluded_rays, arena));
    raw_packets = std::min(raw_packets, raw_packet_seconds(scene, recorded.intersect_rays,
                                                           recorded.occluded_rays, arena));
  }
  const double rays = static_cast<double>(timed.rays.total());
  const double whole_rate = rays / timed.seconds;
  const double extra_rays = static_cast<double>(timed_longer.rays.total()) - rays;
  const double extra_seconds = timed_longer.seconds - timed.seconds;
  // The marginal rate, unless noise made the difference meaningless (then the whole one).
  const double tracer_rate =
      extra_seconds > 0.25 * timed.seconds ? extra_rays / extra_seconds : whole_rate;
  const double replayed =
      static_cast<double>(kReplays) *
      static_cast<double>(recorded.intersect_rays.rays.size() + recorded.occluded_rays.rays.size());
  const double single_rate = replayed / raw_single;
  const double packet_rate = replayed / raw_packets;
  std::printf(
      "  path tracer     %8.2f Mrays/s  (the whole %d-spp render: %llu camera, %llu bounce, %llu "
      "shadow rays in %.2f s)\n",
      whole_rate * 1e-6, s.spp, static_cast<unsigned long long>(timed.rays.camera),
      static_cast<unsigned long long>(timed.rays.bounce),
      static_cast<unsigned long long>(timed.rays.shadow), timed.seconds);
  std::printf(
      "  rays alone      %8.2f Mrays/s  (%d spp less %d: %.3g rays in %.2f s, the "
      "render's set-up cancelled)\n",
      tracer_rate * 1e-6, longer.spp, s.spp, extra_rays, extra_seconds);
  std::printf(
      "  raw Embree 1    %8.2f Mrays/s  (rtcIntersect1 + rtcOccluded1, same rays, %.2f s)\n",
      single_rate * 1e-6, raw_single);
  std::printf(
      "  raw Embree %-2d   %8.2f Mrays/s  (rtcIntersect%d + rtcOccluded%d, the tracer's packets, "
      "%.2f s)\n",
      scene.packet_width(), packet_rate * 1e-6, scene.packet_width(), scene.packet_width(),
      raw_packets);
  std::printf("  ratio to single %8.2f          (rays alone; the whole render %.2f; goal >= 0.8)\n",
              tracer_rate / single_rate, whole_rate / single_rate);
  std::printf("  ratio to packets%8.2f          (rays alone; the whole render %.2f; goal >= 0.7)\n",
              tracer_rate / packet_rate, whole_rate / packet_rate);
  std::printf("  camera samples  %8.2f M/s\n",
              static_cast<double>(timed.camera_samples) / timed.seconds * 1e-6);

  // Time to 1% relative RMSE: raise the samples by √2 until the error against a long
  // reference drops below 1%, measured two ways: on linear radiance (where a sub-pixel
  // highlight of radiance 20 weighs as much as a hundred pixels of ground), and on the
  // tone-mapped sRGB values a viewer sees. The reference is the mean of two independent
  // halves; its own noise, a quarter of their squared difference, is taken out of each
  // error.
  RenderSettings half = s;
  half.spp = std::max(options.spp > 64 ? options.spp : 1024, 64) / 2;
  half.seed = options.seed + 1000;
  const RenderResult a = render(scene, lights, camera, half);
  half.seed = options.seed + 2000;
  const RenderResult b = render(scene, lights, camera, half);
  Image reference = a.image;
  for (size_t i = 0; i < reference.color.size(); ++i) {
    reference.color[i] = 0.5f * (a.image.color[i] + b.image.color[i]);
  }
  const float ev = options.exposure;
  const Image reference_display = displayed(reference, ev);
  const double linear_noise = 0.5 * relative_rmse(a.image, b.image);
  const double display_noise = 0.5 * relative_rmse(displayed(a.image, ev), displayed(b.image, ev));
  std::printf(
      "  reference       %d spp in %.1f s (its own relative noise %.4f linear, %.4f display)\n",
      2 * half.spp, a.seconds + b.seconds, linear_noise, display_noise);
  auto without_noise = [](double measured, double noise) {
    return std::sqrt(std::max(0.0, measured * measured - noise * noise));
  };
  const double pixels_scale = (1280.0 * 720.0) / (width * height);
  const double pixel_count = static_cast<double>(width) * height;
  const int max_spp = half.spp / 2;

  // A render's error against the reference, and what it cost (Point).
  auto measure = [&](const RenderSettings& settings) {
    const double cpu_start = cpu_seconds();
    const RenderResult r = render(scene, lights, camera, settings);
    return std::make_pair(
        Point{
            settings.spp, r.seconds, cpu_seconds() - cpu_start,
            static_cast<double>(r.camera_samples) / pixel_count,
            static_cast<double>(r.rays.total()),
            without_noise(relative_rmse(r.image, reference), linear_noise),
            without_noise(relative_rmse(displayed(r.image, ev), reference_display), display_noise)},
        r.image);
  };

  // The --noise 0 ladder: every pixel takes every sample.
  // The tables are printed once every number is in: the adaptive rows below climb the
  // ladder further when they reach a lower error than it has, and a rung printed then
  // would land among them.
  std::string ladder_rows =
      "    spp     time   rel. RMSE linear (worst 1% of pixels' share)   display  CPU ns/ray\n";
  std::string ladder_summary, adaptive_rows;
  std::vector<Point> ladder;
  auto ladder_spp = [](int k) { return (k % 2 == 0) ? 1 << (k / 2) : 3 << (k / 2 - 1); };
  int next_k = 4;  // 4, 6, 8, 12, 16, 24, … : powers of two and the midpoints between them
  auto extend_ladder = [&] {
    if (ladder_spp(next_k) > max_spp) return false;
    RenderSettings trial = s;
    trial.spp = ladder_spp(next_k++);
    auto [point, image] = measure(trial);
    ladder.push_back(point);
    appendf(ladder_rows,
            "  %5d  %7.2f s   %.4f (%2.0f%%)                              %.4f   %5.0f\n",
            point.spp, point.seconds, point.linear, 100.0 * worst_share(image, reference, 0.01),
            point.display, 1e9 * point.cpu_seconds / point.rays);
    if (!options.output.empty() && point.linear < 0.01 &&
        (ladder.size() == 1 || ladder[ladder.size() - 2].linear >= 0.01)) {
      write_error_map(options.output, image, reference);
    }
    return true;
  };
  std::optional<Point> linear_time, display_time;  // the first rungs below 1%
  while ((!linear_time || !display_time) && extend_ladder()) {
    if (!display_time && ladder.back().display < 0.01) display_time = ladder.back();
    if (!linear_time && ladder.back().linear < 0.01) linear_time = ladder.back();
  }
  // The wall clock counts the time other programs held the cores; CPU time over the
  // threads is what the same work takes on idle cores (the tracer scales to within a few
  // per cent on 2).
  auto report = [&](const char* what, const std::optional<Point>& p) {
    if (p) {
      appendf(ladder_summary,
              "  time to 1%% RMSE, %-7s %6.2f s at %dx%d (%d spp; CPU %.2f s = %.2f s on %d idle "
              "cores) = %.1f s scaled to 1280x720 (goal < 60 s)\n",
              what, p->seconds, width, height, p->spp, p->cpu_seconds, p->cpu_seconds / threads,
              threads, p->seconds * pixels_scale);
    } else {
      appendf(ladder_summary, "  time to 1%% RMSE, %-7s not reached below %d spp\n", what, max_spp);
    }
  };
  report("linear", linear_time);
  report("display", display_time);

  // What --noise 0 costs to reach a linear error: interpolated in log-log between the
  // ladder's points around it (error ~ cost^-slope between them), the ladder climbed
  // further if it has not got that low yet. Empty beyond the ladder's last rung.
  auto at_error = [&](double error, double Point::*cost,
                      double Point::*metric = &Point::linear) -> std::optional<double> {
    // Between powers of two only: Sobol' points are worse at the midpoints than between
    // (not whole nets), and --noise 0 should be given its best case.
    auto rungs = [&] {
      std::vector<Point> r;
      for (const Point& p : ladder) {
        if ((p.spp & (p.spp - 1)) == 0) r.push_back(p);
      }
      return r;
    };
    while (rungs().back().*metric > error && extend_ladder()) {
    }
    const std::vector<Point> r = rungs();
    for (size_t i = 0; i < r.size(); ++i) {
      if (r[i].*metric > error) continue;
      return i == 0 ? r[0].*cost : cost_at_error(error, r[i - 1], r[i], cost, metric);
    }
    return std::nullopt;
  };

  // Adaptive sampling (adaptive.h) at the given --noise and --min-spp, capped at the
  // common sample counts, against --noise 0 at the same error from the ladder, linear and
  // displayed: what it saves in rays traced, in CPU time and in wall time (the last two
  // as the machine's load allows), and in camera samples (which flatter it: a sample of
  // sky costs less than one of the figure).
  RenderSettings adaptive = s;
  adaptive.noise_target = options.noise_target > 0.0f ? options.noise_target : 0.01f;
  appendf(adaptive_rows,
          "  adaptive --noise %g --min-spp %d against --noise 0 at equal error (saved = 1 - "
          "adaptive/--noise 0):\n"
          "    cap  mean spp  linear  display | at equal linear error saved: rays    CPU   wall "
          "samples | at equal display error: rays    CPU\n",
          adaptive.noise_target, options.min_spp);
  auto saved = [](double adaptive_cost, const std::optional<double>& plain_cost) {
    return plain_cost ? 100.0 * (1.0 - adaptive_cost / *plain_cost) : std::nan("");
  };
  for (const int cap : {16, 32, 64, 128, 256}) {
    if (cap > max_spp) break;
    adaptive.spp = cap;
    adaptive.min_spp = std::min(options.min_spp, cap);
    const Point p = measure(adaptive).first;
    appendf(adaptive_rows,
            "  %5d  %7.1f   %.4f  %.4f  |                           %4.0f%%  %4.0f%%  %4.0f%%   "
            "%4.0f%%  "
            "|                        %4.0f%%  %4.0f%%\n",
            cap, p.samples, p.linear, p.display, saved(p.rays, at_error(p.linear, &Point::rays)),
            saved(p.cpu_seconds, at_error(p.linear, &Point::cpu_seconds)),
            saved(p.seconds, at_error(p.linear, &Point::seconds)),
            saved(p.samples, at_error(p.linear, &Point::samples)),
            saved(p.rays, at_error(p.display, &Point::rays, &Point::display)),
            saved(p.cpu_seconds, at_error(p.display, &Point::cpu_seconds, &Point::display)));
  }

  // Time to 1% linear with adaptive sampling: the cap at the ladder's top, the target
  // tightened by √2 from 0.04 until the error is below 1%, the cost at exactly 1%
  // interpolated in log-log between the last two targets, as --noise 0's is between its
  // powers of two. The ratio is to --noise 0 in this run (the old sampler: its variance
  // test stopped no pixel at these counts).
  adaptive.spp = max_spp;
  adaptive.min_spp = std::min(options.min_spp, max_spp);
  std::optional<Point> above;
  std::optional<double> adaptive_cpu_at_1;
  for (double target = 0.04; target > 0.002; target /= std::sqrt(2.0)) {
    adaptive.noise_target = static_cast<float>(target);
    const Point p = measure(adaptive).first;
    if (p.linear >= 0.01) {
      above = p;
      continue;
    }
    auto at_1 = [&](double Point::*cost) {
      return above ? cost_at_error(0.01, *above, p, cost) : p.*cost;
    };
    const double wall = at_1(&Point::seconds), cpu = at_1(&Point::cpu_seconds),
                 ray_count = at_1(&Point::rays);
    adaptive_cpu_at_1 = cpu;
    appendf(
        adaptive_rows,
        "  time to 1%% RMSE, linear, adaptive (--noise %.4f, cap %d: %.1f mean spp, %.4f): %.2f s "
        "(CPU %.2f s = %.2f s on %d idle cores) = %.1f s scaled to 1280x720 (goal < 8 s)\n",
        target, max_spp, p.samples, p.linear, wall, cpu, cpu / threads, threads,
        wall * pixels_scale);
    const std::optional<double> plain_wall = at_error(0.01, &Point::seconds);
    const std::optional<double> plain_cpu = at_error(0.01, &Point::cpu_seconds);
    const std::optional<double> plain_rays = at_error(0.01, &Point::rays);
    if (plain_wall && plain_cpu && plain_rays) {
      appendf(adaptive_rows,
              "    against --noise 0 at 1%%: x%.2f sooner by the wall clock (%.2f s), x%.2f by CPU "
              "time (%.2f s against %.2f s), x%.2f fewer rays (%.3g against %.3g); CPU per ray "
              "%.0f ns against %.0f ns (x%.2f)\n",
              *plain_wall / wall, *plain_wall, *plain_cpu / cpu, cpu, *plain_cpu,
              *plain_rays / ray_count, ray_count, *plain_rays, 1e9 * cpu / ray_count,
              1e9 * *plain_cpu / *plain_rays, (cpu / ray_count) / (*plain_cpu / *plain_rays));
    }
    break;
  }

  // And with independent uniforms in place of the Owen-scrambled Sobol' points (plain
  // Monte Carlo, --sampler independent): what the sampler buys, in the same run. Powers of
  // two until 1%, interpolated in log-log between the last two (extrapolated past the
  // ladder's top, where the error of plain Monte Carlo falls as 1/√n).
  if (s.sequence == SampleSequence::Sobol) {
    RenderSettings plain = s;
    plain.sequence = SampleSequence::Independent;
    std::vector<Point> rungs;
    for (plain.spp = 8; plain.spp <= max_spp; plain.spp *= 2) {
      rungs.push_back(measure(plain).first);
      if (rungs.back().linear < 0.01) break;
    }
    const std::optional<double> sobol_cpu = at_error(0.01, &Point::cpu_seconds);
    if (rungs.size() >= 2 && sobol_cpu) {
      const Point& lo = rungs[rungs.size() - 2];
      const Point& hi = rungs.back();
      auto at_1 = [&](double Point::*cost) { return cost_at_error(0.01, lo, hi, cost); };
      appendf(
          adaptive_rows,
          "  time to 1%% RMSE, linear, independent samples (--sampler independent --noise 0%s): "
          "CPU %.2f s, %.3g rays; Owen-scrambled Sobol' gets there x%.2f sooner by CPU at "
          "--noise 0 (%.2f s)",
          hi.linear < 0.01 ? "" : ", extrapolated", at_1(&Point::cpu_seconds), at_1(&Point::rays),
          at_1(&Point::cpu_seconds) / *sobol_cpu, *sobol_cpu);
      if (adaptive_cpu_at_1) {
        appendf(adaptive_rows, ", x%.2f adaptively (%.2f s)",
                at_1(&Point::cpu_seconds) / *adaptive_cpu_at_1, *adaptive_cpu_at_1);
      }
      appendf(adaptive_rows, "\n");
    }
  }

  std::fputs(ladder_rows.c_str(), stdout);
  std::fputs(ladder_summary.c_str(), stdout);
  std::fputs(adaptive_rows.c_str(), stdout);

  // Where the variance comes from: each strategy alone, by the squared difference of two
  // renders of independent seeds (half of it is one render's variance, no reference
  // needed), at 16 spp, as a share of the full render's variance, with its rays and CPU
  // time and the share the worst 1% of pixels hold. Efficiency = 1 / (variance × CPU).
  std::printf(
      "  variance by strategy at 16 spp (two seeds; relative = variance / mean luminance^2 of "
      "the full render):\n"
      "    strategy            relative var   share  worst 1%%     rays     CPU s  "
      "efficiency vs MIS\n");
  struct Variant {
    const char* name;
    bool sun, sky;
    LightStrategy strategy;
    bool roulette;
  };
  const Variant variants[] = {
      {"MIS, sun + sky", true, true, LightStrategy::Mis, true},
      {"MIS, sun only", true, false, LightStrategy::Mis, true},
      {"MIS, sky only", false, true, LightStrategy::Mis, true},
      {"NEE only", true, true, LightStrategy::NeeOnly, true},
      {"BSDF only", true, true, LightStrategy::BsdfOnly, true},
      {"MIS, no roulette", true, true, LightStrategy::Mis, false},
  };
  double full_variance = 0.0, full_mean = 0.0, full_efficiency = 0.0;
  for (const Variant& v : variants) {
    SceneDesc variant_desc = desc;
    if (!v.sun) variant_desc.sun.reset();
    if (!v.sky) {
      variant_desc.sky.kind = SkyKind::Uniform;
      variant_desc.sky.uniform = Color(0.0f);
    }
    const Scene variant_scene(device, variant_desc);
    const Lights variant_lights = make_lights(variant_desc);
    RenderSettings pair = s;
    pair.spp = 16;
    pair.integrator.strategy = v.strategy;
    if (!v.roulette) pair.integrator.roulette_depth = pair.integrator.max_depth + 1;
    const double cpu_start = cpu_seconds();
    pair.seed = options.seed + 3000;
    const RenderResult first = render(variant_scene, variant_lights, camera, pair);
    pair.seed = options.seed + 4000;
    const RenderResult second = render(variant_scene, variant_lights, camera, pair);
    const double cpu = 0.5 * (cpu_seconds() - cpu_start);
    std::vector<double> squared(first.image.color.size());
    double mean = 0.0;
    for (size_t i = 0; i < squared.size(); ++i) {
      const double d = luminance(first.image.color[i]) - luminance(second.image.color[i]);
      squared[i] = 0.5 * d * d;
      mean += 0.5 * (luminance(first.image.color[i]) + luminance(second.image.color[i]));
    }
    const double variance =
        std::accumulate(squared.begin(), squared.end(), 0.0) / static_cast<double>(squared.size());
    mean /= static_cast<double>(squared.size());
    if (full_variance == 0.0) {
      full_variance = variance, full_mean = mean;
      full_efficiency = 1.0 / (variance * cpu);
    }
    std::sort(squared.begin(), squared.end(), std::greater<>());
    const size_t worst = std::max<size_t>(1, squared.size() / 100);
    const double worst_sum = std::accumulate(squared.begin(), squared.begin() + worst, 0.0);
    std::printf("    %-18s  %11.3g  %5.0f%%  %7.0f%%  %8.3g  %7.2f  %8.2f  (mean %.4g)\n", v.name,
                variance / (full_mean * full_mean), 100.0 * variance / full_variance,
                100.0 * worst_sum / (variance * static_cast<double>(squared.size())),
                0.5 * static_cast<double>(first.rays.total() + second.rays.total()), cpu,
                1.0 / (variance * cpu) / full_efficiency, mean);
  }
  return 0;
}

}  // namespace walk::rt
