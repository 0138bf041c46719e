#include "raytrace/app/drivers.h"

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "raytrace/app/image_io.h"
#include "raytrace/app/interrupt.h"
#include "raytrace/app/palette.h"
#include "raytrace/app/progress.h"
#include "raytrace/app/scene_json.h"
#include "raytrace/app/video.h"
#include "raytrace/motion.h"
#include "raytrace/renderer.h"
#include "solver/io/atomic_file.h"
#include "solver/model/input_error.h"
#include "solver/model/state_machine.h"

namespace walk::rt {

namespace fs = std::filesystem;

namespace {

// The solved walk and every frame's shapes, shared by all the images of a run.
struct Walk {
  Timeline timeline;
  FigureKind figure;
  std::vector<Shapes> shapes;
  std::array<Vec3f, 2> box;  // around every frame
  float widest = 0.0f;       // the widest any one frame is along x
  int frame_count() const { return static_cast<int>(shapes.size()); }
};

Walk solve(const RenderOptions& options) {
  Walk walk;
  walk.timeline = solve_walk(make_walk_spec(options.walk));
  walk.figure = walk.timeline.spec.figure;
  for (const Frame& f : walk.timeline.frames) {
    walk.shapes.push_back(make_shapes(walk.figure, walk.timeline.spec.params, f));
  }
  walk.box = box_of(walk.shapes.front());
  for (const Shapes& s : walk.shapes) {
    const std::array<Vec3f, 2> b = box_of(s);
    walk.box = box_union(walk.box, b);
    walk.widest = std::max(walk.widest, b[1].x - b[0].x);
  }
  return walk;
}

int chosen_frame(const Walk& walk, const RenderOptions& options) {
  if (options.frame) {
    if (*options.frame >= walk.frame_count()) {
      throw InputError("--frame " + std::to_string(*options.frame) +
                       " is outside the walk; allowed [0, " +
                       std::to_string(walk.frame_count() - 1) + "]");
    }
    return *options.frame;
  }
  const StateAt at = options.at ? parse_state_at(*options.at) : StateAt{StateKind::Step, 0.5, 0};
  return walk.timeline.at_state(at.state, at.fraction, at.step).index;
}

struct ImageJob {
  int number;                        // the frame number in names and metadata
  std::function<SceneDesc()> scene;  // built only when rendered
  std::vector<std::string> paths;    // one per format
};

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
    width_ = width, height_ = height;
    return make_jobs().front().scene();
  }

 private:
  void set_size() {
    if (file_) {
      width_ = file_->width, height_ = file_->height;
    } else if (options_.driver == Driver::Still) {
      width_ = 1280, height_ = 720;
    } else if (options_.driver == Driver::Strip) {
      width_ = 1600, height_ = 600;
    } else {
      width_ = 640, height_ = 360;
    }
    if (options_.size_given) width_ = options_.width, height_ = options_.height;
  }
  std::vector<ImageJob> make_jobs();
  std::vector<ImageJob> select(std::vector<ImageJob> jobs) const;
  SceneDesc scene_with(std::vector<PoseDesc> poses, const std::array<Vec3f, 2>& box,
                       const ViewAngles& view, float distance = 0.0f) const;
  std::vector<PoseDesc> shutter_poses(int frame) const;
  std::array<Vec3f, 2> tracking_box(int frame) const;
  std::vector<std::string> outputs(const std::string& folder, int number) const;
  std::string single_output(const std::string& fallback) const;
  RenderSettings settings(int width, int height) const;
  Metadata metadata(int number, const RenderResult& result) const;
  bool render_job(const ImageJob& job, int position, ProgressBar& bar);
  bool render_contact_sheet(const std::string& path, int position, ProgressBar& bar);
  void prepare_folder(const std::string& folder) const;
  bool complete(const ImageJob& job) const;

  const RenderOptions& options_;
  Walk walk_;                      // empty when rendering a scene file
  std::optional<SceneFile> file_;  // still --scene
  int width_, height_;
  EmbreeDevice device_;
  InterruptWatch interrupt_;
};

std::string default_folder(Driver d) {
  return std::string("out/") + driver_name(d);
}

std::vector<std::string> Run::outputs(const std::string& folder, int number) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d", number);
  std::vector<std::string> paths;
  if (options_.format != "exr") paths.push_back((fs::path(folder) / name).string() + ".png");
  if (options_.format != "png") paths.push_back((fs::path(folder) / name).string() + ".exr");
  return paths;
}

std::string Run::single_output(const std::string& fallback) const {
  std::string path = options_.output.empty() ? fallback : options_.output;
  if (fs::is_directory(path)) path = (fs::path(path) / fs::path(fallback).filename()).string();
  format_of(path);  // throws for an unknown extension
  return path;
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

SceneDesc Run::scene_with(std::vector<PoseDesc> poses, const std::array<Vec3f, 2>& box,
                          const ViewAngles& view, float distance) const {
  const Vec3f centre = 0.5f * (box[0] + box[1]);
  const float ground = static_cast<float>(walk_.shapes.front().ground.height);
  SceneDesc desc = base_scene(walk_.figure, options_.look, ground, centre);
  if (options_.look.footprints) {
    const float radius = poses.front().spheres.empty() ? 0.08f : 0.09f;
    desc.ground.footprints = footprints_of(walk_.timeline, radius);
  }
  desc.poses = std::move(poses);
  const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  desc.camera = frame_box(box, view, aspect, options_.vfov_degrees);
  if (distance > 0.0f) {
    // A fixed distance (turntables, sequences): the zoom stays put while the view moves.
    const Vec3f back = glm::normalize(desc.camera.eye - desc.camera.target);
    desc.camera.eye = desc.camera.target + distance * back;
  }
  desc.camera.aperture_radius = options_.aperture;
  desc.camera.focus_distance = options_.focus;
  return desc;
}

std::vector<PoseDesc> Run::shutter_poses(int frame) const {
  auto pose = [&](int i) {
    return to_pose(walk_.shapes[std::clamp(i, 0, walk_.frame_count() - 1)]);
  };
  const float s = options_.shutter;
  if (s <= 0.0f) return {pose(frame)};
  // The shutter spans frame ± s/2: its ends lie between this frame and its neighbours.
  const PoseDesc middle = pose(frame);
  return {pose_at({pose(frame - 1), middle}, 1.0f - 0.5f * s), middle,
          pose_at({middle, pose(frame + 1)}, 0.5f * s)};
}

std::array<Vec3f, 2> Run::tracking_box(int frame) const {
  // The whole walk's box, slid along x to follow this frame's figure.
  const std::array<Vec3f, 2> here = box_of(walk_.shapes[frame]);
  const float centre_x = 0.5f * (here[0].x + here[1].x);
  const float half_x = 0.5f * walk_.widest;
  return {Vec3f(centre_x - half_x, walk_.box[0].y, walk_.box[0].z),
          Vec3f(centre_x + half_x, walk_.box[1].y, walk_.box[1].z)};
}

std::vector<ImageJob> Run::make_jobs() {
  std::vector<ImageJob> jobs;
  const Driver d = options_.driver;
  if (d == Driver::Still) {
    const std::string path = single_output("out/still.png");
    std::vector<std::string> paths{path};
    if (options_.format == "both") {
      const fs::path other =
          fs::path(path).replace_extension(format_of(path) == ImageFormat::Png ? ".exr" : ".png");
      paths.push_back(other.string());
    }
    if (file_) {
      jobs.push_back({0, [this] { return file_->scene; }, paths});
      return jobs;
    }
    const int frame = chosen_frame(walk_, options_);
    jobs.push_back({frame,
                    [this, frame] {
                      return scene_with({to_pose(walk_.shapes[frame])}, box_of(walk_.shapes[frame]),
                                        options_.view);
                    },
                    paths});
  } else if (d == Driver::Turntable) {
    const int frame = chosen_frame(walk_, options_);
    const std::array<Vec3f, 2> box = box_of(walk_.shapes[frame]);
    // One distance for the whole orbit: the farthest any view needs.
    const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
    float distance = 0.0f;
    for (int a = 0; a < 360; a += 10) {
      ViewAngles v = options_.view;
      v.azimuth_degrees += static_cast<float>(a);
      const CameraDesc c = frame_box(box, v, aspect, options_.vfov_degrees);
      distance = std::max(distance, glm::length(c.eye - c.target));
    }
    const std::string folder = options_.output.empty() ? default_folder(d) : options_.output;
    for (int i = 0; i < options_.turntable_frames; ++i) {
      jobs.push_back({i,
                      [this, frame, box, distance, i] {
                        ViewAngles v = options_.view;
                        v.azimuth_degrees += 360.0f * static_cast<float>(i) /
                                             static_cast<float>(options_.turntable_frames);
                        return scene_with({to_pose(walk_.shapes[frame])}, box, v, distance);
                      },
                      outputs(folder, i)});
    }
  } else if (d == Driver::Sequence) {
    const std::string folder = options_.output.empty() ? default_folder(d) : options_.output;
    const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
    const CameraDesc c = frame_box(tracking_box(0), options_.view, aspect, options_.vfov_degrees);
    const float distance = glm::length(c.eye - c.target);
    for (int f = 0; f < walk_.frame_count(); ++f) {
      jobs.push_back({f,
                      [this, f, distance] {
                        return scene_with(shutter_poses(f), tracking_box(f), options_.view,
                                          distance);
                      },
                      outputs(folder, f)});
    }
  } else if (d == Driver::Strip) {
    const std::string path = single_output("out/strip.png");
    // Poses evenly along the path, the hips and the head of each at least the standing
    // figure's width (seen from the side) ahead of the last pose's: the head leads the hips
    // while the body falls forward and waits for them in the pull-up, so spacing the hips
    // alone would put a leaning head on the next upright one.
    std::vector<std::vector<double>> tracks(2);
    for (const Frame& f : walk_.timeline.frames) {
      tracks[0].push_back(at(f.joints, Joint::Hip).x());
      tracks[1].push_back(at(f.joints, Joint::Head).x());
    }
    const std::array<Vec3f, 2> rest = box_of(walk_.shapes.front());
    const double width = rest[1].x - rest[0].x;
    const std::vector<int> frames = strip_frames(tracks, options_.strip_poses, width);
    if (static_cast<int>(frames.size()) < options_.strip_poses) {
      std::fprintf(stderr,
                   "walk-render: strip: the walk is %.2f m long, room for %d poses whose hips "
                   "and heads stand at least %.2f m (the figure's width) apart; drawing %d, "
                   "not --poses %d\n",
                   tracks[0].back() - tracks[0].front(), static_cast<int>(frames.size()), width,
                   static_cast<int>(frames.size()), options_.strip_poses);
    }
    jobs.push_back(
        {0,
         [this, frames] {
           // Earlier poses fainter, the last one solid: time reads left to right.
           const int n = static_cast<int>(frames.size());
           const std::vector<MaterialDesc> palette = figure_palette(walk_.figure);
           PoseDesc merged;
           std::vector<MaterialDesc> materials = palette;
           for (int i = 0; i < n; ++i) {
             const int frame = frames[static_cast<size_t>(i)];
             const float fade =
                 n > 1 ? 0.45f * static_cast<float>(n - 1 - i) / static_cast<float>(n - 1) : 0.0f;
             const int offset = static_cast<int>(materials.size());
             const std::vector<MaterialDesc> faded_palette =
                 faded(palette, Color(0.85f, 0.85f, 0.82f), fade);
             materials.insert(materials.end(), faded_palette.begin(), faded_palette.end());
             const PoseDesc p = to_pose(walk_.shapes[frame], offset);
             merged.spheres.insert(merged.spheres.end(), p.spheres.begin(), p.spheres.end());
             merged.capsules.insert(merged.capsules.end(), p.capsules.begin(), p.capsules.end());
           }
           SceneDesc desc = scene_with({merged}, walk_.box, options_.view);
           desc.materials = materials;
           return desc;
         },
         {path}});
  }
  return jobs;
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
  }
  return true;
}

bool Run::render_job(const ImageJob& job, int position, ProgressBar& bar) {
  const SceneDesc desc = job.scene();
  const std::string label = "frame " + std::to_string(job.number);
  const RenderResult result =
      render_scene(device_, desc, settings(width_, height_), interrupt_.flag(),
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
  const int cell_w = (width_ - (kColumns + 1) * kGutter) / kColumns;
  const int cell_h = cell_w * 9 / 16;
  const int sheet_w = kColumns * cell_w + (kColumns + 1) * kGutter;
  const int sheet_h = rows * cell_h + (rows + 1) * kGutter;
  std::vector<uint8_t> sheet(size_t(sheet_w) * sheet_h * 3, 245);
  const int saved_w = width_, saved_h = height_;
  width_ = cell_w, height_ = cell_h;  // frame the cells at their own aspect
  RenderResult last;
  bool finished = true;
  for (int c = 0; c < cells && finished; ++c) {
    const int frame = cells > 1 ? (walk_.frame_count() - 1) * c / (cells - 1) : 0;
    const SceneDesc desc =
        scene_with({to_pose(walk_.shapes[frame])}, tracking_box(frame), options_.view);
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
  width_ = saved_w, height_ = saved_h;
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
                          scene_to_json(jobs.front().scene(), width_, height_));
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

std::vector<int> strip_frames(const std::vector<std::vector<double>>& tracks, int wanted,
                              double min_spacing) {
  if (tracks.empty() || tracks.front().empty()) return {};
  const int frames = static_cast<int>(tracks.front().size());
  std::vector<double> mean(static_cast<size_t>(frames), 0.0);
  double shortest = std::numeric_limits<double>::infinity();  // the least any point travels
  for (const std::vector<double>& t : tracks) {
    for (int k = 0; k < frames; ++k) mean[k] += t[k] / static_cast<double>(tracks.size());
    shortest = std::min(shortest, t.back() - t.front());
  }
  // Every point of pose k + 1 at least min_spacing ahead of the same point of pose k.
  auto clear_of = [&](int k, int previous) {
    return std::all_of(tracks.begin(), tracks.end(), [&](const std::vector<double>& t) {
      return t[k] - t[previous] >= min_spacing;
    });
  };
  int n = std::min(wanted, frames);
  if (min_spacing > 0.0) {
    n = std::min(n, static_cast<int>(std::floor(std::max(shortest, 0.0) / min_spacing)) + 1);
  }
  // Each pose: the frame nearest its even share of the path among those clear of the
  // previous pose. Frames land a little off their targets, so a tight fit may leave no
  // room for the last frame: then one pose fewer.
  const double start = mean.front(), span = mean.back() - mean.front();
  for (; n > 1; --n) {
    std::vector<int> picks{0};
    for (int i = 1; i < n - 1; ++i) {
      const double target = start + span * i / (n - 1);
      std::vector<int> nearest;  // every frame as near as the nearest (a standing plateau)
      double distance = std::numeric_limits<double>::infinity();
      for (int k = picks.back() + 1; k < frames - 1; ++k) {
        if (!clear_of(k, picks.back())) continue;
        const double d = std::abs(mean[k] - target);
        if (d < distance) nearest.clear(), distance = d;
        if (d == distance) nearest.push_back(k);
      }
      if (nearest.empty()) break;
      // Where the body stands still (the hips and head wait while a leg lifts) many frames
      // tie: take the middle one, the leg lifted, rather than the first, the figure
      // standing. Otherwise a strip with one pose a step showed only standing figures.
      picks.push_back(nearest[(nearest.size() - 1) / 2]);
    }
    if (static_cast<int>(picks.size()) == n - 1 && clear_of(frames - 1, picks.back())) {
      picks.push_back(frames - 1);
      return picks;
    }
  }
  return {frames - 1};
}

SceneDesc still_scene(const RenderOptions& options, int width, int height) {
  RenderOptions still = options;
  still.driver = Driver::Still;
  still.output = "";
  Run run(still, solve(still));
  return run.still_scene(width, height);
}

int run_render(const RenderOptions& options) {
  if (!options.scene.empty()) {
    Run run(options, read_scene_file(options.scene));
    return run.execute();
  }
  Run run(options, solve(options));
  return run.execute();
}

}  // namespace walk::rt
