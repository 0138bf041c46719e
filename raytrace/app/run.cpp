#include "raytrace/app/drivers.h"

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "raytrace/app/image_io.h"
#include "raytrace/app/interrupt.h"
#include "raytrace/app/progress.h"
#include "raytrace/app/scene_json.h"
#include "raytrace/app/video.h"
#include "raytrace/renderer.h"
#include "solver/io/atomic_file.h"
#include "solver/model/input_error.h"

namespace walk::rt {

namespace fs = std::filesystem;

namespace {

// One run of walk-render: the driver's jobs, narrowed by --frames and --shard, less what
// --resume finds done, rendered in turn with a progress bar; then the strip's contact
// sheet and --video.
class Run {
 public:
  Run(const RenderOptions& options, Walk walk) : options_(options), walk_(std::move(walk)) {
    set_size();
  }
  // still --scene: the file's scene at its own image size (--size overrides it).
  Run(const RenderOptions& options, SceneFile file) : options_(options), file_(std::move(file)) {
    set_size();
  }

  int execute();
  // The still's scene at the given size (the benchmark traces it).
  SceneDesc still_scene(int width, int height) {
    ctx_.width = width, ctx_.height = height;
    return make_jobs().front().scene();
  }

 private:
  void set_size() {
    int& width = ctx_.width;
    int& height = ctx_.height;
    if (file_) {
      width = file_->width, height = file_->height;
    } else if (options_.driver == Driver::Still) {
      width = 1280, height = 720;
    } else if (options_.driver == Driver::Strip) {
      width = 1600, height = 600;
    } else {
      width = 640, height = 360;
    }
    if (options_.size_given) width = options_.width, height = options_.height;
  }
  std::vector<ImageJob> make_jobs() const;
  std::vector<ImageJob> select(std::vector<ImageJob> jobs) const;
  RenderSettings settings(int width, int height) const;
  Metadata metadata(int number, const RenderResult& result) const;
  bool render_job(const ImageJob& job, int position, ProgressBar& bar);
  bool render_contact_sheet(const std::string& path, int position, ProgressBar& bar);
  void prepare_folder(const std::string& folder) const;
  bool complete(const ImageJob& job) const;

  const RenderOptions& options_;
  Walk walk_;                      // empty when rendering a scene file
  std::optional<SceneFile> file_;  // still --scene
  JobContext ctx_{options_, walk_, file_, 0, 0};
  EmbreeDevice device_;
  InterruptWatch interrupt_;
};

std::vector<ImageJob> Run::make_jobs() const {
  switch (options_.driver) {
    case Driver::Still:
      return still_jobs(ctx_);
    case Driver::Turntable:
      return turntable_jobs(ctx_);
    case Driver::Sequence:
      return sequence_jobs(ctx_);
    case Driver::Strip:
      return strip_jobs(ctx_);
    case Driver::Bench:
      break;
  }
  return {};
}

void Run::prepare_folder(const std::string& folder) const {
  std::error_code ec;
  fs::create_directories(folder.empty() ? "." : folder, ec);
  if (ec) throw InputError("-o " + folder + ": cannot create the folder (" + ec.message() + ")");
  if (access((folder.empty() ? "." : folder).c_str(), W_OK) != 0) {
    throw InputError("-o " + folder + ": the folder is not writable");
  }
}

RenderSettings Run::settings(int width, int height) const {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = options_.spp;
  s.time_budget = options_.time_budget;
  if (s.time_budget > 0.0 && options_.spp == 64) s.spp = kMaxSpp;  // the budget decides
  s.seed = options_.seed;
  s.threads = options_.threads;
  s.noise_target = options_.noise_target;
  s.min_spp = std::min(options_.min_spp, s.spp);
  s.integrator = options_.integrator;
  s.sequence = options_.sequence;
  return s;
}

std::vector<ImageJob> Run::select(std::vector<ImageJob> jobs) const {
  if (options_.frames) {
    const int last_number = jobs.back().number;
    const FrameRange& r = *options_.frames;
    if (r.last > last_number) {
      throw InputError("--frames " + std::to_string(r.first) + "-" + std::to_string(r.last) +
                       " is outside the job; allowed frames [0, " + std::to_string(last_number) +
                       "]");
    }
    std::erase_if(jobs, [&](const ImageJob& j) { return j.number < r.first || j.number > r.last; });
  }
  std::vector<ImageJob> mine;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (static_cast<int>(i % static_cast<size_t>(options_.shard.count)) == options_.shard.index) {
      mine.push_back(std::move(jobs[i]));
    }
  }
  return mine;
}

Metadata Run::metadata(int number, const RenderResult& result) const {
  if (file_) {
    return {{"walk:driver", driver_name(options_.driver)},
            {"walk:scene", options_.scene},
            {"walk:frame", std::to_string(number)},
            {"walk:seed", std::to_string(options_.seed)},
            {"walk:spp", std::to_string(result.spp)},
            {"walk:render_seconds", format_number(result.seconds)},
            {"walk:partial", result.partial ? "1" : "0"},
            {"walk:command", options_.command_line},
            {"ImageDescription", "walk-render still of the scene " + options_.scene +
                                     (result.partial ? " (partial)" : "")}};
  }
  std::ostringstream params;
  for (const ParamSpec& spec : param_specs()) {
    params << (params.tellp() > 0 ? " " : "") << spec.name << "="
           << format_number(written_value(spec, walk_.timeline.spec.params));
  }
  return {{"walk:driver", driver_name(options_.driver)},
          {"walk:figure", std::string(figure_name(walk_.figure))},
          {"walk:steps", std::to_string(walk_.timeline.spec.steps)},
          {"walk:frame", std::to_string(number)},
          {"walk:params", params.str()},
          {"walk:seed", std::to_string(options_.seed)},
          {"walk:spp", std::to_string(result.spp)},
          {"walk:render_seconds", format_number(result.seconds)},
          {"walk:partial", result.partial ? "1" : "0"},
          {"walk:command", options_.command_line},
          {"ImageDescription", std::string("walk-render ") + driver_name(options_.driver) +
                                   " of the " + std::string(figure_name(walk_.figure)) +
                                   (result.partial ? " (partial)" : "")}};
}

bool Run::complete(const ImageJob& job) const {
  for (const std::string& path : job.paths) {
    const std::optional<Metadata> m = read_metadata(path);
    if (!m || m->count("walk:partial") == 0 || m->at("walk:partial") != "0") return false;
    // The header and metadata come first in the file: a truncated frame still has them.
    if (!reads_whole(path)) return false;
  }
  return true;
}

bool Run::render_job(const ImageJob& job, int position, ProgressBar& bar) {
  const SceneDesc desc = job.scene();
  const std::string label = "frame " + std::to_string(job.number);
  const RenderResult result =
      render_scene(device_, desc, settings(ctx_.width, ctx_.height), interrupt_.flag(),
                   [&](double fraction) { bar.update(position, fraction, label); });
  const Metadata md = metadata(job.number, result);
  for (const std::string& path : job.paths) {
    write_image(path, result.image, ToneSettings{options_.exposure}, md);
  }
  return !result.partial;
}

bool Run::render_contact_sheet(const std::string& path, int position, ProgressBar& bar) {
  constexpr int kColumns = 4, kGutter = 4;
  const int cells = std::min(12, walk_.frame_count());
  const int rows = (cells + kColumns - 1) / kColumns;
  const int cell_w = (ctx_.width - (kColumns + 1) * kGutter) / kColumns;
  const int cell_h = cell_w * 9 / 16;
  const int sheet_w = kColumns * cell_w + (kColumns + 1) * kGutter;
  const int sheet_h = rows * cell_h + (rows + 1) * kGutter;
  std::vector<uint8_t> sheet(size_t(sheet_w) * sheet_h * 3, 245);
  const int saved_w = ctx_.width, saved_h = ctx_.height;
  ctx_.width = cell_w, ctx_.height = cell_h;  // frame the cells at their own aspect
  RenderResult last;
  bool finished = true;
  for (int c = 0; c < cells && finished; ++c) {
    const int frame = cells > 1 ? (walk_.frame_count() - 1) * c / (cells - 1) : 0;
    const SceneDesc desc =
        ctx_.scene_with({to_pose(walk_.shapes[frame])}, ctx_.tracking_box(frame), options_.view);
    RenderSettings s = settings(cell_w, cell_h);
    last = render_scene(device_, desc, s, interrupt_.flag(),
                        [&](double f) { bar.update(position, (c + f) / cells, "contact sheet"); });
    finished = !last.partial;
    const std::vector<uint8_t> rgb = to_srgb8(last.image, ToneSettings{options_.exposure});
    const int x0 = kGutter + (c % kColumns) * (cell_w + kGutter);
    const int y0 = kGutter + (c / kColumns) * (cell_h + kGutter);
    for (int y = 0; y < cell_h; ++y) {
      std::copy_n(&rgb[size_t(y) * cell_w * 3], size_t(cell_w) * 3,
                  &sheet[(size_t(y0 + y) * sheet_w + x0) * 3]);
    }
  }
  ctx_.width = saved_w, ctx_.height = saved_h;
  write_srgb8(path, sheet_w, sheet_h, sheet, metadata(0, last));
  return finished;
}

int Run::execute() {
  std::vector<ImageJob> jobs = select(make_jobs());
  if (!options_.video.empty()) {
    if (options_.format == "exr")
      throw InputError("--video needs png frames; use --format png or both");
    require_ffmpeg();
  }
  for (const ImageJob& job : jobs) {
    for (const std::string& path : job.paths) prepare_folder(fs::path(path).parent_path().string());
  }
  if (!options_.dump_scene.empty() && !jobs.empty()) {
    write_file_atomically(options_.dump_scene,
                          scene_to_json(jobs.front().scene(), ctx_.width, ctx_.height));
  }
  if (options_.resume) std::erase_if(jobs, [&](const ImageJob& j) { return complete(j); });

  const bool sheet = options_.driver == Driver::Strip && options_.shard.index == 0;
  const int count = static_cast<int>(jobs.size()) + (sheet ? 1 : 0);
  ProgressBar bar(count, options_.quiet);
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!render_job(jobs[i], static_cast<int>(i), bar)) {
      bar.finish();
      std::fprintf(stderr, "walk-render: interrupted; wrote %s marked partial\n",
                   jobs[i].paths.front().c_str());
      return 130;
    }
  }
  if (sheet && !jobs.empty()) {
    const fs::path strip(jobs.front().paths.front());
    const std::string path =
        (strip.parent_path() / (strip.stem().string() + "_contact.png")).string();
    if (!render_contact_sheet(path, count - 1, bar)) {
      bar.finish();
      std::fprintf(stderr, "walk-render: interrupted; wrote %s marked partial\n", path.c_str());
      return 130;
    }
  }
  bar.finish();
  if (!options_.video.empty() && !jobs.empty()) {
    const fs::path first(jobs.front().paths.front());
    const std::string pattern = (first.parent_path() / "frame_%04d.png").string();
    const int fps =
        options_.fps > 0 ? options_.fps
        : options_.driver == Driver::Sequence
            ? std::max(1, static_cast<int>(std::lround(1.0 / walk_.timeline.spec.params.dt)))
            : 24;
    make_video(pattern, options_.frames ? options_.frames->first : 0, fps, options_.video);
  }
  return 0;
}

}  // namespace

SceneDesc still_scene(const RenderOptions& options, int width, int height) {
  RenderOptions still = options;
  still.driver = Driver::Still;
  still.output = "";
  Run run(still, solve_for_render(still));
  return run.still_scene(width, height);
}

int run_render(const RenderOptions& options) {
  if (!options.scene.empty()) {
    Run run(options, read_scene_file(options.scene));
    return run.execute();
  }
  Run run(options, solve_for_render(options));
  return run.execute();
}

}  // namespace walk::rt
