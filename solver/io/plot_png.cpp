#include "solver/io/plot_png.h"

#include <array>

#include "solver/base/input_error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/loadable_module.h"
#include "solver/io/svg_png_module.h"

namespace walk {

namespace {

void append(void* buffer, const unsigned char* data, std::size_t size) {
  static_cast<std::string*>(buffer)->append(reinterpret_cast<const char*>(data), size);
}

}  // namespace

std::string plot_png(const Drawing& scene) {
  const LoadableModule module(kSvgPngModule, "draw a PNG plot",
                              "build it with librsvg2-dev and libcairo2-dev, or write an .svg");
  const auto render = module.entry<WalkSvgToPng>(kSvgPngEntryPoint);
  const std::string svg = to_svg(scene);
  std::string png;
  std::array<char, 512> error{};
  if (render(svg.data(), svg.size(), static_cast<int>(scene.width), static_cast<int>(scene.height),
             append, &png, error.data(), error.size()) != 0) {
    throw InputError(std::string("cannot draw a PNG plot: ") + error.data());
  }
  return png;
}

void write_plot_png(const Drawing& scene, const std::string& path) {
  write_file_atomically(path, plot_png(scene));
}

}  // namespace walk
