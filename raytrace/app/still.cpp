#include "raytrace/app/drivers.h"

#include <filesystem>

#include "raytrace/app/image_io.h"

namespace walk::rt {

namespace fs = std::filesystem;

std::vector<ImageJob> still_jobs(const JobContext& ctx) {
  std::vector<ImageJob> jobs;
  const std::string path = ctx.single_output("out/still.png");
  std::vector<std::string> paths{path};
  if (ctx.options.format == "both") {
    const fs::path other =
        fs::path(path).replace_extension(format_of(path) == ImageFormat::Png ? ".exr" : ".png");
    paths.push_back(other.string());
  }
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
