// walk-render: the command line of the path tracer (see `walk-render --help`).
#include <iostream>

#include "../solver/input_error.h"
#include "bench.h"
#include "drivers.h"

int main(int argc, char** argv) {
  try {
    const std::optional<walk::rt::RenderOptions> options = walk::rt::parse_options(argc, argv);
    if (!options) return 0;
    if (options->driver == walk::rt::Driver::Bench) return walk::rt::run_bench(*options);
    return walk::rt::run_render(*options);
  } catch (const walk::InputError& e) {
    std::cerr << "walk-render: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "walk-render: " << e.what() << "\n";
    return 1;
  }
}
