// walk-render --bench: how fast the path tracer is against Embree alone on the same rays,
// how many camera samples it takes a second, and how long the default still takes to
// reach 1% relative RMSE against a long reference.
#pragma once

#include "raytrace/app/options.h"

namespace walk::rt {

int run_bench(const RenderOptions& options);

}  // namespace walk::rt
