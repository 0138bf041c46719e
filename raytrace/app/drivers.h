// The drivers of walk-render, one file each (still.cpp, turntable.cpp, sequence.cpp,
// strip.cpp): each turns the solved walk into a list of images to render, each image with
// its scene, camera and output files. One loop (run.cpp) then renders them with --frames,
// --shard and --resume applied, a progress bar, Ctrl-C handling, and --video at the end.
// `assemble` renders nothing: it checks a sequence's frames and makes its video.
#pragma once

#include <span>

#include "raytrace/app/job.h"
#include "raytrace/app/options.h"

namespace walk::rt {

// One driver, described once: the run (run.cpp) and the options read these rows.
struct DriverInfo {
  Driver driver;
  // The images it makes (assemble: the sequence's frames it checks).
  std::vector<ImageJob> (*jobs)(const JobContext& ctx);
  int width, height;  // its size without --size
  // Whether --video assembles its frames, and at what rate without --fps: the walk's own
  // 1/dt, or a fixed one (a turntable's 24).
  bool video;
  bool walk_rate;
  int fps;
  // false: assemble, which renders nothing (it checks the frames, then makes the video).
  bool renders;
};

// Every driver --driver names, in kDriverNames' order.
std::span<const DriverInfo> driver_infos();
const DriverInfo& driver_info(Driver driver);

// still: one image of one frame (--frame or --at), or of a scene file (--scene).
std::vector<ImageJob> still_jobs(const JobContext& ctx);
// turntable: one frame seen from --turntable-frames azimuths around it, at one distance.
std::vector<ImageJob> turntable_jobs(const JobContext& ctx);
// sequence: every frame of the walk, the camera tracking the figure, with motion blur.
std::vector<ImageJob> sequence_jobs(const JobContext& ctx);
// strip: --poses poses of the walk in one image, earlier ones fainter (strip_frames below).
std::vector<ImageJob> strip_jobs(const JobContext& ctx);

// Runs the driver; returns the exit status (0, or 130 when Ctrl-C stopped it).
// Throws InputError on bad input, before anything is written.
int run_render(const RenderOptions& options);

// The scene `still` would render for these options, at this size.
SceneDesc still_scene(const RenderOptions& options, int width, int height);

// The strip's poses: frame indices, first and last frame included, spread evenly along
// the walk. `tracks[j][k]` is the forward position (x) of point j of the body in frame k,
// e.g. the hips and the head: the poses are even in their mean, and every point advances
// at least `min_spacing` from one pose to the next, so neither the legs' top nor the
// leaning upper body of one pose stands on the next. Fewer than `wanted` when the walk is
// too short for that many (at worst one: the last frame). Evenly in frame index instead
// would stack the poses where the body hardly moves (rest, lift).
std::vector<int> strip_frames(const std::vector<std::vector<double>>& tracks, int wanted,
                              double min_spacing);

}  // namespace walk::rt
