#include "raytrace/app/drivers.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include "raytrace/app/frame_check.h"
#include "raytrace/app/image_io.h"
#include "raytrace/app/plate.h"
#include "raytrace/app/scene_json.h"
#include "raytrace/app/text_raster.h"
#include "raytrace/app/video.h"
#include "raytrace/renderer.h"
#include "solver/base/input_error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/interrupt.h"
#include "solver/io/progress.h"

namespace walk::rt {

namespace fs = std::filesystem;

namespace {

// One run of walk-render: the driver's jobs, narrowed by --frames and --shard, less what
// --resume finds done, rendered in turn with a progress bar (a plate panel by panel);
// then --video.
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
    } else {
      width = info_.width, height = info_.height;
    }
    if (options_.size_given) width = options_.width, height = options_.height;
  }
  std::vector<ImageJob> make_jobs() const;
  std::vector<ImageJob> select(std::vector<ImageJob> jobs) const;
  RenderSettings settings(int width, int height) const;
  Metadata metadata(int number, const RenderResult& result,
                    const std::string& fingerprint = "") const;
  Metadata metadata_of_run(int number, const RenderResult& result) const;
  std::string fingerprint(const ImageJob& job) const;
  std::string fingerprint(const SceneDesc& desc, const std::string& more = "") const;
  bool render_job(const ImageJob& job, int position, ProgressBar& bar, const std::string& dump);
  bool render_plate(const ImageJob& job, int position, ProgressBar& bar, const std::string& dump);
  Naming naming_of(const std::string& path) const;
  void refuse_planted(const std::vector<ImageJob>& jobs) const;
  void prepare_folder(const std::string& folder) const;
  void remove_stale_temporaries(const std::string& folder) const;
  void check_memory(const std::vector<ImageJob>& jobs) const;
  bool complete(const ImageJob& job) const;
  std::function<std::string()> fingerprint_once(const ImageJob& job) const;
  FrameRate video_rate() const;
  void make_video_of(const std::vector<ImageJob>& frames) const;
  int assemble(const std::vector<ImageJob>& frames) const;

  const RenderOptions& options_;
  const DriverInfo& info_ = driver_info(options_.driver);
  Walk walk_;                      // empty when rendering a scene file
  std::optional<SceneFile> file_;  // still --scene
  JobContext ctx_{options_, walk_, file_, 0, 0};
  EmbreeDevice device_;
  InterruptWatch interrupt_;
};

std::vector<ImageJob> Run::make_jobs() const {
  if (options_.driver == Driver::Bench) return {};
  return info_.jobs(ctx_);
}

// Only -o FILE (and --dump-scene, --video) is a name the user gave; a frame in an -o
// folder, the second file of --format both, a contact sheet or NAME.partial.EXT is one the
// program made up, which anyone who may write into the folder can plant (atomic_file.h).
Naming Run::naming_of(const std::string& path) const {
  return path == options_.output ? Naming::User : Naming::Program;
}

// Before any work: a symlink, FIFO, device or folder at a name the program made up is
// refused in one line naming it (the writer refuses one planted later, too).
void Run::refuse_planted(const std::vector<ImageJob>& jobs) const {
  for (const ImageJob& job : jobs) {
    for (const std::string& path : job.paths) {
      if (naming_of(path) == Naming::Program) require_own_name(path);
    }
  }
}

void Run::prepare_folder(const std::string& folder) const {
  std::error_code ec;
  fs::create_directories(folder.empty() ? "." : folder, ec);
  if (ec) throw InputError("-o " + folder + ": cannot create the folder (" + ec.message() + ")");
  if (access((folder.empty() ? "." : folder).c_str(), W_OK) != 0) {
    throw InputError("-o " + folder + ": the folder is not writable");
  }
}

namespace {

// Probes `path` as the writer will open it (its folder exists, is a folder, may be written
// into; the path is not a folder), so a bad output is refused before any work. "" is none.
void check_writable(const char* option, const std::string& path, Naming naming = Naming::User) {
  if (path.empty()) return;
  try {
    const AtomicFile probe(path, naming);  // destroyed uncommitted: its temporary is removed
  } catch (const InputError& e) {
    throw InputError(std::string(option) + " " + e.what());
  }
}

// The frame number of a frame's temporary, as AtomicFile names it: ".frame_0042.tmp-" +
// 12 letters or digits + an image codec's extension; nothing for any other name.
std::optional<int> frame_of_temporary(const std::string& name) {
  static const std::regex pattern(R"(\.frame_([0-9]{4,9})\.tmp-[A-Za-z0-9]{12}(\.[a-z0-9]+))");
  std::smatch m;
  if (!std::regex_match(name, m, pattern)) return std::nullopt;
  const auto codecs = image_codecs();
  if (std::none_of(codecs.begin(), codecs.end(),
                   [&](const ImageCodec& codec) { return codec.extension == m[2].str(); })) {
    return std::nullopt;
  }
  return std::stoi(m[1].str());
}

// The memory a job holds at its peak, by what it holds per pixel and per primitive,
// measured with /usr/bin/time's peak RSS of a 2000x2000 still less a 32x18 one's: at
// --noise 0 to PNG 137 B a pixel (the renderer's sums, 88 B, and the Image's layers, 44 B,
// at once); adaptively 57 B more (the half-buffers and their scratch); to EXR some 12 B a
// pixel less than to PNG (the encoding now streams to the file), and each codec's library
// what its row says (ImageCodec::library_bytes). A scene file of 100 000 spheres took 170 MB
// more than one of 20.
constexpr double kFilmBytesPerPixel = 140;     // --noise 0, either format
constexpr double kAdaptiveBytesPerPixel = 60;  // --noise > 0 (the default)
constexpr double kBytesPerPrimitive = 2000;    // the JSON document, its positions, the BVH

// What this machine can give: MemAvailable, or WALK_RENDER_MEMORY_MB when that is lower
// (a documented cap, for batch systems and tests). 0 when neither is known.
double available_bytes() {
  double bytes = 0.0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") bytes = kib * 1024.0;
    meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  if (const char* cap = std::getenv("WALK_RENDER_MEMORY_MB")) {
    char* end = nullptr;
    const double mb = std::strtod(cap, &end);
    if (end != cap && mb > 0.0 && (bytes == 0.0 || mb * 1e6 < bytes)) bytes = mb * 1e6;
  }
  return bytes;
}

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, bytes < 1e9 ? "%.2g GB" : "%.3g GB", bytes / 1e9);
  return text;
}

}  // namespace

// Refuses, before anything is built, a job the machine cannot hold: --size 16384x16384
// needs ~40 GB and ended in "internal error: std::bad_alloc" after the scene was built.
void Run::check_memory(const std::vector<ImageJob>& jobs) const {
  if (jobs.empty()) return;
  const double available = available_bytes();
  if (available <= 0.0) return;
  double libraries = 0.0;
  for (const std::string& path : jobs.front().paths) libraries += codec_of(path).library_bytes;
  const double pixels = double(ctx_.width) * ctx_.height;
  size_t primitives = 0;
  if (file_) {
    primitives =
        file_->scene.poses.front().spheres.size() + file_->scene.poses.front().capsules.size();
  }
  const bool adaptive = options_.noise_target > 0.0f;
  const double needed = pixels * (kFilmBytesPerPixel + (adaptive ? kAdaptiveBytesPerPixel : 0.0)) +
                        libraries + double(primitives) * kBytesPerPrimitive;
  if (needed <= available) return;
  throw InputError(
      "--size " + std::to_string(ctx_.width) + "x" + std::to_string(ctx_.height) +
      (primitives > 1000 ? " with " + std::to_string(primitives) + " primitives" : "") +
      " needs about " + gigabytes(needed) + " of memory, more than the " + gigabytes(available) +
      " available (MemAvailable, or WALK_RENDER_MEMORY_MB); allowed a smaller --size");
}

// SIGKILL while a frame is written leaves its temporary; the next run into the folder
// removes those whose writer is gone (AtomicFile's lock), whatever their age, and never
// one another run is writing now: a shard beside it, or a second run of the same frame.
void Run::remove_stale_temporaries(const std::string& folder) const {
  std::error_code ec;
  int removed = 0;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(folder.empty() ? "." : folder, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    if (!frame_of_temporary(entry.path().filename().string())) continue;
    if (remove_abandoned_temporary(entry.path().string())) ++removed;
  }
  if (removed > 0 && !options_.quiet) {
    std::fprintf(stderr, "walk-render: removed %d stale temporar%s in %s\n", removed,
                 removed == 1 ? "y" : "ies",
                 escaped_text(folder.empty() ? "." : folder, kMaxPathShown).c_str());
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

Metadata Run::metadata(int number, const RenderResult& result,
                       const std::string& fingerprint) const {
  Metadata m = metadata_of_run(number, result);
  if (!fingerprint.empty()) m["walk:fingerprint"] = fingerprint;
  return m;
}

// What decides a frame's pixels: its scene (as --dump-scene writes it), its size, and every
// setting of the renderer and the tone map, and the renderer's revision, hashed (FNV-1a, 64
// bits). --resume keeps a frame only when its file records the same: the command line alone
// would not do (-o, --frames, --shard and --resume change without changing a frame, and the
// walk's defaults can change under the same command).
std::string Run::fingerprint(const SceneDesc& desc, const std::string& more) const {
  const RenderSettings s = settings(ctx_.width, ctx_.height);
  std::ostringstream text;
  text << scene_to_json(desc, ctx_.width, ctx_.height) << more << "\nspp " << s.spp << " time "
       << s.time_budget << " seed " << s.seed << " noise " << s.noise_target << " min_spp "
       << s.min_spp << " depth " << s.integrator.max_depth << " roulette "
       << s.integrator.roulette_depth << " strategy " << static_cast<int>(s.integrator.strategy)
       << " clamp " << s.integrator.clamp << " regularize " << s.integrator.regularize_alpha
       << " sampler " << static_cast<int>(s.sequence) << " exposure " << options_.exposure
       << " revision " << kRendererRevision;
  uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : text.str()) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

// A plate's: every panel's scene at its size, and its caption.
std::string Run::fingerprint(const ImageJob& job) const {
  if (job.panels.empty()) return fingerprint(job.scene());
  std::ostringstream more;
  more << "\nplate " << job.plate.width << "x" << job.plate.height;
  for (const Panel& panel : job.panels) {
    more << "\n"
         << panel.caption.title << "\n"
         << panel.caption.detail << "\n"
         << scene_to_json(panel.scene(), job.plate.panel_width, job.plate.panel_height);
  }
  return fingerprint(job.panels.front().scene(), more.str());
}

Metadata Run::metadata_of_run(int number, const RenderResult& result) const {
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

// Every file of the job is the frame this run would render (frame_check.h).
bool Run::complete(const ImageJob& job) const {
  const std::function<std::string()> expected = fingerprint_once(job);
  return std::all_of(job.paths.begin(), job.paths.end(), [&](const std::string& path) {
    return frame_state(path, expected) == FrameState::Complete;
  });
}

// The job's fingerprint, built on the first call only: frame_state asks for it once a
// file with our metadata is there, and building it builds the frame's scene.
std::function<std::string()> Run::fingerprint_once(const ImageJob& job) const {
  return [this, &job, expected = std::string()]() mutable {
    if (expected.empty()) expected = fingerprint(job);
    return expected;
  };
}

// The driver's own rate (a sequence's the walk's 1/dt, exactly), unless --fps gives one.
FrameRate Run::video_rate() const {
  if (options_.fps > 0) return {options_.fps, 1};
  if (info_.walk_rate) return frame_rate_of_step(walk_.timeline.spec.params.dt);
  return {info_.fps, 1};
}

// The video of `frames`, numbered from the first, in the folder of the first's PNG.
void Run::make_video_of(const std::vector<ImageJob>& frames) const {
  if (frames.empty()) return;
  // ffmpeg opens the frames by name: one swapped for a FIFO since would hold it.
  for (const ImageJob& job : frames) {
    for (const std::string& path : job.paths) {
      if (const std::string_view kind = planted_kind(path); !kind.empty()) {
        throw InputError("--video: " + quoted_text(path, kMaxPathShown) + " is " +
                         std::string(kind) + ", not a frame walk-render wrote; no video made");
      }
    }
  }
  const fs::path first(frames.front().paths.front());
  const std::string pattern = (first.parent_path() / "frame_%04d.png").string();
  make_video(pattern, frames.front().number, static_cast<int>(frames.size()), video_rate(),
             options_.video, options_.video_made_up ? Naming::Program : Naming::User);
}

// assemble: every frame's files against the frames `sequence` would render with these
// options, each one that is not a line naming it and why; any such, and nothing is
// written (exit 2); else the video. The frames' pixels are read (a cut file shows only
// there): about what writing the video costs again.
int Run::assemble(const std::vector<ImageJob>& frames) const {
  std::vector<int> counts(frame_state_infos().size());
  bool refused = false;
  for (const ImageJob& job : frames) {
    const std::function<std::string()> expected = fingerprint_once(job);
    for (const std::string& path : job.paths) {
      const FrameStateInfo& state = frame_state_info(frame_state(path, expected));
      ++counts[static_cast<size_t>(state.state)];
      if (state.state == FrameState::Complete) continue;
      refused = true;
      std::fprintf(stderr, "walk-render: %s: %s\n", escaped_text(path).c_str(),
                   std::string(state.why).c_str());
    }
  }
  if (refused) {
    std::string tally;
    int files = 0, bad = 0;
    for (const FrameStateInfo& state : frame_state_infos()) {
      const int n = counts[static_cast<size_t>(state.state)];
      files += n;
      if (state.state == FrameState::Complete || n == 0) continue;
      bad += n;
      tally += (tally.empty() ? "" : ", ") + std::to_string(n) + " " + std::string(state.name);
    }
    throw InputError("assemble " + escaped_text(options_.output) + ": " + std::to_string(bad) +
                     " of " + std::to_string(files) + " frame files are not ready (" + tally +
                     "); no video written (render them with sequence --resume and the "
                     "same options)");
  }
  make_video_of(frames);
  if (!options_.quiet) {
    std::fprintf(stderr, "walk-render: %zu frames checked; wrote %s at %s fps\n", frames.size(),
                 escaped_text(options_.video, kMaxPathShown).c_str(), video_rate().text().c_str());
  }
  return 0;
}

// Where an interrupted render's image goes: its own path, unless a file is there already,
// which a partial image must not replace: then NAME.partial.EXT beside it. A device or
// FIFO (/dev/null) is written into as always: nothing beside it is ours to create.
std::string partial_path(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return path;
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + ".partial" + p.extension().string())).string();
}

// The job's images and, for the first job, the --dump-scene file (`dump`, or "") go in
// place together: all of them or none.
bool Run::render_job(const ImageJob& job, int position, ProgressBar& bar, const std::string& dump) {
  if (!job.panels.empty()) return render_plate(job, position, bar, dump);
  const SceneDesc desc = job.scene();
  const std::string label = "frame " + std::to_string(job.number);
  const RenderResult result =
      render_scene(device_, desc, settings(ctx_.width, ctx_.height), interrupt_.flag(),
                   [&](double fraction) { bar.update(position, fraction, label); });
  const Metadata md = metadata(job.number, result, fingerprint(desc));
  OutputBatch outputs;
  std::vector<std::string> written;
  for (const std::string& path : job.paths) {
    written.push_back(result.partial ? partial_path(path) : path);
    outputs.add_image(written.back(), result.image, ToneSettings{options_.exposure}, md,
                      naming_of(written.back()));
  }
  if (!dump.empty()) outputs.add_text(dump, scene_to_json(desc, ctx_.width, ctx_.height));
  outputs.commit();
  if (result.partial) {
    bar.finish();
    const std::string& wrote = written.front();
    const std::string& kept = job.paths.front();
    if (wrote == kept) {
      std::fprintf(stderr, "walk-render: interrupted; wrote %s marked partial\n",
                   escaped_text(wrote, kMaxPathShown).c_str());
    } else {
      std::fprintf(stderr, "walk-render: interrupted; kept %s, wrote the partial image to %s\n",
                   escaped_text(kept, kMaxPathShown).c_str(),
                   escaped_text(wrote, kMaxPathShown).c_str());
    }
  }
  return !result.partial;
}

// A plate's panels rendered one by one at the panel's size, placed on its grid and, in
// the PNG, captioned. Ctrl-C stops at the panel it is in: the plate so far, marked partial.
bool Run::render_plate(const ImageJob& job, int position, ProgressBar& bar,
                       const std::string& dump) {
  const PlateLayout& layout = job.plate;
  const int n = static_cast<int>(job.panels.size());
  Image linear(layout.width, layout.height);
  Srgb8Image paper{layout.width, layout.height, {}};
  paper.rgb.resize(size_t(layout.width) * size_t(layout.height) * 3);
  for (size_t i = 0; i < paper.rgb.size(); ++i) paper.rgb[i] = kPlatePaper[i % 3];
  const std::unique_ptr<TextRaster> text = TextRaster::load();
  if (!text && !options_.quiet) {
    std::fprintf(stderr,
                 "walk-render: no font at %s (install fonts-dejavu-core); the panels "
                 "have no captions\n",
                 kCaptionFont);
  }
  RenderResult total;
  Metadata panels;  // each panel's caption, place and scale, in the files' text
  const std::string label = job.number == 0 ? "plate" : "contact sheet";
  for (int i = 0; i < n && !total.partial; ++i) {
    const SceneDesc desc = job.panels[size_t(i)].scene();
    RenderResult r = render_scene(device_, desc, settings(layout.panel_width, layout.panel_height),
                                  interrupt_.flag(),
                                  [&](double f) { bar.update(position, (i + f) / n, label); });
    const std::optional<PanelScale> scale = side_scale(desc.camera, layout.panel_height);
    add_panel_text(panels, layout, i, job.panels[size_t(i)].caption, scale);
    place_panel(linear, r.image, layout, i);
    place_panel(paper, to_srgb8(r.image, ToneSettings{options_.exposure}), layout, i);
    if (text) {
      // A side view's ruler, then the caption under it (draw_caption keeps the band's top).
      if (scale) draw_ruler(paper, *text, layout, i, *scale);
      draw_caption(paper, *text, layout, i, job.panels[size_t(i)].caption);
    }
    total.spp = std::max(total.spp, r.spp);
    total.seconds += r.seconds;
    total.partial = r.partial;
  }
  Metadata md = metadata(job.number, total, fingerprint(job));
  md.insert(panels.begin(), panels.end());
  OutputBatch outputs;
  std::vector<std::string> written;
  for (const std::string& path : job.paths) {
    written.push_back(total.partial ? partial_path(path) : path);
    if (codec_of(path).linear) {
      outputs.add_image(written.back(), linear, ToneSettings{options_.exposure}, md,
                        naming_of(written.back()));
    } else {
      outputs.add_srgb8(written.back(), layout.width, layout.height, paper.rgb, md,
                        naming_of(written.back()));
    }
  }
  if (!dump.empty()) {
    outputs.add_text(
        dump, scene_to_json(job.panels.front().scene(), layout.panel_width, layout.panel_height));
  }
  outputs.commit();
  if (total.partial) {
    bar.finish();
    std::fprintf(stderr, "walk-render: interrupted; wrote %s marked partial\n",
                 escaped_text(written.front(), kMaxPathShown).c_str());
  }
  return !total.partial;
}

int Run::execute() {
  std::vector<ImageJob> jobs = select(make_jobs());
  if (!options_.video.empty()) {
    // ffmpeg is handed the PNG frames.
    const std::vector<const ImageCodec*> codecs = codecs_of_format(options_.format);
    if (std::find(codecs.begin(), codecs.end(), codec_named("png")) == codecs.end())
      throw InputError("--video needs png frames; use --format png or both");
    require_ffmpeg();
  }
  if (!info_.renders) {
    // assemble reads the frames and writes the video only: no folder made, nothing removed.
    std::error_code ec;
    if (!fs::is_directory(options_.output, ec)) {
      throw InputError("assemble " + escaped_text(options_.output) + ": no such folder");
    }
    check_writable("--video", options_.video,
                   options_.video_made_up ? Naming::Program : Naming::User);
    return assemble(jobs);
  }
  check_memory(jobs);
  // Every output is checked before the work starts (a missing folder for --video was found
  // only after the last frame).
  std::set<std::string> folders;
  for (const ImageJob& job : jobs) {
    for (const std::string& path : job.paths) {
      const std::string folder = fs::path(path).parent_path().string();
      if (folders.insert(folder).second) prepare_folder(folder);
    }
  }
  for (const std::string& folder : folders) remove_stale_temporaries(folder);
  refuse_planted(jobs);
  if (!jobs.empty()) {
    for (const std::string& path : jobs.front().paths) check_writable("-o", path);
  }
  check_writable("--dump-scene", options_.dump_scene);
  check_writable("--video", options_.video);
  // --dump-scene is the first job's scene, written with that job's images.
  std::string dump = jobs.empty() ? "" : options_.dump_scene;
  // The video is of every frame selected, also those --resume finds complete: after a
  // farm run every one is, and the video was not made (issue 28).
  const std::vector<ImageJob> frames = options_.video.empty() ? std::vector<ImageJob>{} : jobs;
  if (options_.resume) {
    if (!dump.empty() && complete(jobs.front())) {
      write_file_atomically(dump, scene_to_json(jobs.front().scene(), ctx_.width, ctx_.height));
      dump.clear();
    }
    std::erase_if(jobs, [&](const ImageJob& j) { return complete(j); });
  }

  const int count = static_cast<int>(jobs.size());
  ProgressBar bar("walk-render", count, options_.quiet);
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!render_job(jobs[i], static_cast<int>(i), bar, i == 0 ? dump : "")) return 130;
  }
  bar.finish();
  make_video_of(frames);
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
