#include "raytrace/app/drivers.h"

namespace walk::rt {

std::vector<ImageJob> sequence_jobs(const JobContext& ctx) {
  std::vector<ImageJob> jobs;
  const std::string folder =
      ctx.options.output.empty() ? default_folder(Driver::Sequence) : ctx.options.output;
  const CameraDesc c = ctx.frame(ctx.tracking_box(0), ctx.options.view);
  const float distance = glm::length(c.eye - c.target);
  for (int f = 0; f < ctx.walk.frame_count(); ++f) {
    jobs.push_back({f,
                    [&ctx, f, distance] {
                      SceneDesc desc = ctx.scene_with(ctx.shutter_poses(f), ctx.tracking_box(f),
                                                      ctx.options.view, distance);
                      desc.camera.travel = ctx.shutter_travel(f);
                      return desc;
                    },
                    ctx.outputs(folder, f),
                    {},
                    {}});
  }
  return jobs;
}

}  // namespace walk::rt
