#include "raytrace/app/drivers.h"

#include <algorithm>

namespace walk::rt {

std::vector<ImageJob> turntable_jobs(const JobContext& ctx) {
  std::vector<ImageJob> jobs;
  const int frame = ctx.chosen_frame();
  const std::array<Vec3f, 2> box = box_of(ctx.walk.shapes[frame]);
  // One distance for the whole orbit: the farthest any of its frames needs (the shadow
  // makes the frames towards the sun need more).
  float distance = 0.0f;
  for (int i = 0; i < ctx.options.turntable_frames; ++i) {
    ViewAngles v = ctx.options.view;
    v.azimuth_degrees +=
        360.0f * static_cast<float>(i) / static_cast<float>(ctx.options.turntable_frames);
    const CameraDesc c = ctx.frame(box, v);
    distance = std::max(distance, glm::length(c.eye - c.target));
  }
  const std::string folder =
      ctx.options.output.empty() ? default_folder(Driver::Turntable) : ctx.options.output;
  for (int i = 0; i < ctx.options.turntable_frames; ++i) {
    jobs.push_back({i,
                    [&ctx, frame, box, distance, i] {
                      ViewAngles v = ctx.options.view;
                      v.azimuth_degrees += 360.0f * static_cast<float>(i) /
                                           static_cast<float>(ctx.options.turntable_frames);
                      return ctx.scene_with({to_pose(ctx.walk.shapes[frame])}, box, v, distance);
                    },
                    ctx.outputs(folder, i),
                    {},
                    {}});
  }
  return jobs;
}

}  // namespace walk::rt
