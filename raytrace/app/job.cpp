#include "raytrace/app/job.h"

#include <cstdio>
#include <filesystem>

#include "raytrace/app/image_io.h"
#include "raytrace/motion.h"
#include "solver/base/input_error.h"
#include "solver/model/state_machine.h"

namespace walk::rt {

namespace fs = std::filesystem;

Walk solve_for_render(const RenderOptions& options) {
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

int JobContext::chosen_frame() const {
  if (options.frame) {
    if (*options.frame >= walk.frame_count()) {
      throw InputError("--frame " + std::to_string(*options.frame) +
                       " is outside the walk; allowed [0, " +
                       std::to_string(walk.frame_count() - 1) + "]");
    }
    return *options.frame;
  }
  const StateAt at = options.at ? parse_state_at(*options.at) : mid_stride(walk.timeline.spec.gait);
  return walk.timeline.at_state(at.state, at.fraction, at.step).index;
}

CameraDesc JobContext::frame(const std::array<Vec3f, 2>& box, const ViewAngles& view) const {
  const float ground = static_cast<float>(walk.shapes.front().ground.height);
  const std::vector<Vec3f> points = figure_and_shadow(box, options.look, ground);
  Vec3f low = points.front(), high = points.front();
  for (const Vec3f& p : points) low = glm::min(low, p), high = glm::max(high, p);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  return frame_points(points, 0.5f * (low + high), view, aspect, options.vfov_degrees);
}

SceneDesc JobContext::scene_with(std::vector<PoseDesc> poses, const std::array<Vec3f, 2>& box,
                                 const ViewAngles& view, float distance) const {
  const Vec3f centre = 0.5f * (box[0] + box[1]);
  const float ground = static_cast<float>(walk.shapes.front().ground.height);
  SceneDesc desc = base_scene(walk.figure, options.look, ground, centre);
  if (options.look.footprints) {
    const float radius = poses.front().spheres.empty() ? 0.08f : 0.09f;
    desc.ground.footprints = footprints_of(walk.timeline, radius);
  }
  desc.poses = std::move(poses);
  desc.camera = frame(box, view);
  if (distance > 0.0f) {
    // A fixed distance (turntables, sequences): the zoom stays put while the view moves.
    const Vec3f back = glm::normalize(desc.camera.eye - desc.camera.target);
    desc.camera.eye = desc.camera.target + distance * back;
  }
  desc.camera.aperture_radius = options.aperture;
  desc.camera.focus_distance = options.focus;
  return desc;
}

std::vector<PoseDesc> JobContext::shutter_poses(int frame) const {
  auto pose = [&](int i) { return to_pose(walk.shapes[std::clamp(i, 0, walk.frame_count() - 1)]); };
  const float s = options.shutter;
  if (s <= 0.0f) return {pose(frame)};
  // The shutter spans frame ± s/2: its ends lie between this frame and its neighbours.
  const PoseDesc middle = pose(frame);
  return {pose_at({pose(frame - 1), middle}, 1.0f - 0.5f * s), middle,
          pose_at({middle, pose(frame + 1)}, 0.5f * s)};
}

std::vector<Vec3f> JobContext::shutter_travel(int frame) const {
  const float s = options.shutter;
  if (s <= 0.0f) return {};
  auto centre_x = [&](int i) {
    const std::array<Vec3f, 2> box = tracking_box(std::clamp(i, 0, walk.frame_count() - 1));
    return 0.5f * (box[0].x + box[1].x);
  };
  const float middle = centre_x(frame);
  const float open = glm::mix(centre_x(frame - 1), middle, 1.0f - 0.5f * s);
  const float close = glm::mix(middle, centre_x(frame + 1), 0.5f * s);
  return {Vec3f(open - middle, 0.0f, 0.0f), Vec3f(0.0f), Vec3f(close - middle, 0.0f, 0.0f)};
}

std::array<Vec3f, 2> JobContext::tracking_box(int frame) const {
  const std::array<Vec3f, 2> here = box_of(walk.shapes[frame]);
  const float centre_x = 0.5f * (here[0].x + here[1].x);
  const float half_x = 0.5f * walk.widest;
  return {Vec3f(centre_x - half_x, walk.box[0].y, walk.box[0].z),
          Vec3f(centre_x + half_x, walk.box[1].y, walk.box[1].z)};
}

std::vector<std::string> JobContext::outputs(const std::string& folder, int number) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d", number);
  std::vector<std::string> paths;
  for (const ImageCodec* codec : codecs_of_format(options.format)) {
    paths.push_back((fs::path(folder) / name).string() + std::string(codec->extension));
  }
  return paths;
}

std::string default_folder(Driver d) {
  return std::string("out/") + driver_name(d);
}

std::string JobContext::single_output(const std::string& fallback) const {
  std::string path = options.output.empty() ? fallback : options.output;
  // A name the file system refuses (longer than NAME_MAX) is no folder; writing it then
  // says why in one line, rather than a filesystem_error escaping as an internal error.
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    path = (fs::path(path) / fs::path(fallback).filename()).string();
  }
  codec_of(path);  // throws for an unknown extension
  return path;
}

}  // namespace walk::rt
