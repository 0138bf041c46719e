#include "raytrace/app/drivers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "raytrace/app/image_io.h"
#include "raytrace/app/palette.h"

namespace walk::rt {

namespace fs = std::filesystem;

namespace {

// Muybridge's cameras stood in a row beside the track, square to it: a side view, and
// orthographic, so a limb's length and a stride read true in every panel. Slightly from
// above (unless --azimuth/--elevation say otherwise), so the feet stand on ground that
// shows their shadows rather than on a line.
constexpr ViewAngles kSideView{0.0f, 4.0f};

// An orthographic camera on the centre of `box`, from `view`, its film tall enough that
// the box's eight corners fit with `margin` to spare.
CameraDesc side_camera(const std::array<Vec3f, 2>& box, const ViewAngles& view, float aspect,
                       float margin = 1.12f) {
  // frame_box gives the view's basis and a distance that keeps the eye outside the box.
  CameraDesc camera = frame_box(box, view, aspect, 30.0f);
  const Vec3f forward = glm::normalize(camera.target - camera.eye);
  const Vec3f right = glm::normalize(glm::cross(forward, camera.up));
  const Vec3f up = glm::cross(right, forward);
  float half_v = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3f p{box[corner & 1].x, box[(corner >> 1) & 1].y, box[(corner >> 2) & 1].z};
    const Vec3f q = p - camera.target;
    half_v = std::max({half_v, std::abs(glm::dot(q, up)), std::abs(glm::dot(q, right)) / aspect});
  }
  camera.ortho_height = 2.0f * margin * half_v;
  // Parallel rays start on the film, around the eye: back far enough that the film's
  // lower edge is above the ground (the box's floor), or its rays would start under it.
  // Moving back along the view changes nothing else in an orthographic image.
  const float below = margin * half_v * std::abs(up.y) - (camera.target.y - box[0].y);
  const float needed = below / std::max(-forward.y, 1e-3f) + 1.0f;
  const float distance = glm::length(camera.eye - camera.target);
  if (needed > distance) camera.eye = camera.target - needed * forward;
  return camera;
}

// "3  lift (State 2)" over "t = 0.46 s   frame 23   step 1".
Caption caption_of(int number, const Frame& f) {
  const std::string state = state_name(f.state);
  const std::string label = state_label(f.state);
  Caption c;
  c.title = std::to_string(number) + "   " +
            (label.rfind("State", 0) == 0 ? state + " (" + label + ")" : label);
  char detail[96];
  std::snprintf(detail, sizeof detail, "t = %.2f s   frame %d   step %d", f.time, f.index, f.step);
  c.detail = detail;
  return c;
}

// The panels of `frames` for a plate of width × height (0: derived), numbered from 1.
std::vector<Panel> plate_panels(const JobContext& ctx, const std::vector<int>& frames,
                                const PlateLayout& layout) {
  const float aspect =
      static_cast<float>(layout.panel_width) / static_cast<float>(layout.panel_height);
  const ViewAngles view = ctx.options.view_given ? ctx.options.view : kSideView;
  std::vector<Panel> panels;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int frame = frames[i];
    panels.push_back(
        {[&ctx, frame, view, aspect] {
           const std::array<Vec3f, 2> box = ctx.tracking_box(frame);
           SceneDesc desc = ctx.scene_with({to_pose(ctx.walk.shapes[frame])}, box, view);
           desc.camera = side_camera(box, view, aspect);
           // Seen this low, a checker is a stack of stripes: plain ground
           // (its shadows) unless --checker asks for one.
           if (!ctx.options.checker_given) desc.ground.checker_size = 0.0f;
           return desc;
         },
         caption_of(static_cast<int>(i) + 1, ctx.walk.timeline.frames[size_t(frame)])});
  }
  return panels;
}

}  // namespace

std::vector<ImageJob> strip_jobs(const JobContext& ctx) {
  std::vector<ImageJob> jobs;
  const std::string path = ctx.single_output("out/strip.png");
  // Poses evenly along the path, the hips and the head of each at least the standing
  // figure's width (seen from the side) ahead of the last pose's: the head leads the hips
  // while the body falls forward and waits for them in the pull-up, so spacing the hips
  // alone would put a leaning head on the next upright one.
  std::vector<std::vector<double>> tracks(2);
  for (const Frame& f : ctx.walk.timeline.frames) {
    tracks[0].push_back(at(f.joints, Joint::Hip).x());
    tracks[1].push_back(at(f.joints, Joint::Head).x());
  }
  const std::array<Vec3f, 2> rest = box_of(ctx.walk.shapes.front());
  const double width = rest[1].x - rest[0].x;
  const std::vector<int> frames = strip_frames(tracks, ctx.options.strip_poses, width);
  // --size sets the plate's size; without it the plate is as tall as its panels need.
  const PlateLayout layout = plate_layout(static_cast<int>(frames.size()), ctx.width,
                                          ctx.options.size_given ? ctx.height : 0);
  std::vector<Panel> panels = plate_panels(ctx, frames, layout);
  const std::function<SceneDesc()> first = panels.front().scene;
  std::vector<std::string> paths = image_paths(path, ctx.options.format);
  jobs.push_back({0, first, paths, std::move(panels), layout});
  // The contact sheet: 12 frames evenly in time (where the strip is even in distance),
  // labelled the same way; PNG only, the strip's size (--size, or as wide as the strip and
  // as tall as its panels need).
  const fs::path strip(path);
  const std::string sheet =
      (strip.parent_path() / (strip.stem().string() + "_contact.png")).string();
  const int cells = std::min(12, ctx.walk.frame_count());
  std::vector<int> sheet_frames;
  for (int c = 0; c < cells; ++c) {
    sheet_frames.push_back(cells > 1 ? (ctx.walk.frame_count() - 1) * c / (cells - 1) : 0);
  }
  // Its 12 panels need more room than the strip's few: a refusal says which plate.
  const PlateLayout sheet_layout = [&] {
    try {
      return plate_layout(cells, ctx.width, ctx.options.size_given ? ctx.height : 0);
    } catch (const InputError& e) {
      throw InputError(std::string("strip: the contact sheet: ") + e.what());
    }
  }();
  std::vector<Panel> sheet_panels = plate_panels(ctx, sheet_frames, sheet_layout);
  const std::function<SceneDesc()> sheet_first = sheet_panels.front().scene;
  jobs.push_back({1, sheet_first, {sheet}, std::move(sheet_panels), sheet_layout});
  // Said once both plates are known to fit --size: a refusal stays one line.
  if (const int drawn = static_cast<int>(frames.size()); drawn < ctx.options.strip_poses) {
    std::fprintf(stderr,
                 "walk-render: strip: the walk is %.2f m long, room for %d pose%s whose hips "
                 "and heads stand at least %.2f m (the figure's width) apart; drawing %d, "
                 "not --poses %d\n",
                 tracks[0].back() - tracks[0].front(), drawn, drawn == 1 ? "" : "s", width, drawn,
                 ctx.options.strip_poses);
  }
  return jobs;
}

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

}  // namespace walk::rt
