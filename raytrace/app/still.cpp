#include "raytrace/app/drivers.h"

#include "raytrace/app/image_io.h"

namespace walk::rt {

std::vector<ImageJob> still_jobs(const JobContext& ctx) {
  std::vector<ImageJob> jobs;
  const std::string path = ctx.single_output("out/still.png");
  const std::vector<std::string> paths = image_paths(path, ctx.options.format);
  if (ctx.file) {
    jobs.push_back({0, [&ctx] { return ctx.file->scene; }, paths, {}, {}});
    return jobs;
  }
  const int frame = ctx.chosen_frame();
  jobs.push_back({frame,
                  [&ctx, frame] {
                    return ctx.scene_with({to_pose(ctx.walk.shapes[frame])},
                                          box_of(ctx.walk.shapes[frame]), ctx.options.view);
                  },
                  paths,
                  {},
                  {}});
  return jobs;
}

}  // namespace walk::rt
