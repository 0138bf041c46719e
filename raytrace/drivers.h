// The four drivers of walk-render (still, turntable, sequence, strip): each turns the
// solved walk into a list of images to render, each image with its scene, camera and
// output files; one loop then renders them with --frames, --shard and --resume applied,
// a progress bar, Ctrl-C handling, and --video at the end.
#pragma once

#include "options.h"

namespace walk::rt {

// Runs the driver; returns the exit status (0, or 130 when Ctrl-C stopped it).
// Throws InputError on bad input, before anything is written.
int run_render(const RenderOptions& options);

// The scene `still` would render for these options, at this size.
SceneDesc still_scene(const RenderOptions& options, int width, int height);

}  // namespace walk::rt
