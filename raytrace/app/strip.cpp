#include "raytrace/app/drivers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "raytrace/app/palette.h"

namespace walk::rt {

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
  if (static_cast<int>(frames.size()) < ctx.options.strip_poses) {
    std::fprintf(stderr,
                 "walk-render: strip: the walk is %.2f m long, room for %d poses whose hips "
                 "and heads stand at least %.2f m (the figure's width) apart; drawing %d, "
                 "not --poses %d\n",
                 tracks[0].back() - tracks[0].front(), static_cast<int>(frames.size()), width,
                 static_cast<int>(frames.size()), ctx.options.strip_poses);
  }
  jobs.push_back(
      {0,
       [&ctx, frames] {
         // Earlier poses fainter, the last one solid: time reads left to right.
         const int n = static_cast<int>(frames.size());
         const std::vector<MaterialDesc> palette = figure_palette(ctx.walk.figure);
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
           const PoseDesc p = to_pose(ctx.walk.shapes[frame], offset);
           merged.spheres.insert(merged.spheres.end(), p.spheres.begin(), p.spheres.end());
           merged.capsules.insert(merged.capsules.end(), p.capsules.begin(), p.capsules.end());
         }
         SceneDesc desc = ctx.scene_with({merged}, ctx.walk.box, ctx.options.view);
         desc.materials = materials;
         return desc;
       },
       {path}});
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
