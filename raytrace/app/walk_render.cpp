// walk-render: the command line of the path tracer (see `walk-render --help`).
#include "raytrace/app/bench.h"
#include "raytrace/app/drivers.h"
#include "solver/cli/walk_options.h"

int main(int argc, char** argv) {
  return walk::guarded_main("walk-render", [&] {
    const std::optional<walk::rt::RenderOptions> options = walk::rt::parse_options(argc, argv);
    if (!options) return 0;
    if (options->driver == walk::rt::Driver::Bench) return walk::rt::run_bench(*options);
    return walk::rt::run_render(*options);
  });
}
