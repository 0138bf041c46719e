#include "solver/io/plot_png.h"

#include <dlfcn.h>

#include <array>
#include <filesystem>
#include <memory>

#include "solver/io/atomic_file.h"
#include "solver/io/svg_png_module.h"
#include "solver/model/input_error.h"

namespace walk {

namespace {

struct Close {
  void operator()(void* handle) const { dlclose(handle); }
};
using Module = std::unique_ptr<void, Close>;

// The module beside the running program (the build puts walk_svg_png.so next to it).
// RTLD_NODELETE: glib and its type system cannot be unloaded safely, so dlclose keeps
// the code mapped and only drops the reference.
Module load_module() {
  std::error_code ignored;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ignored);
  const std::string path = (self.parent_path() / kSvgPngModule).string();
  Module module(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE));
  if (!module) {
    const char* reason = dlerror();
    throw InputError("cannot draw a PNG plot: " + std::string(reason ? reason : path) +
                     " (build it with librsvg2-dev and libcairo2-dev, or write an .svg)");
  }
  return module;
}

void append(void* buffer, const unsigned char* data, std::size_t size) {
  static_cast<std::string*>(buffer)->append(reinterpret_cast<const char*>(data), size);
}

}  // namespace

std::string plot_png(const PlotScene& scene) {
  const Module module = load_module();
  const auto render = reinterpret_cast<WalkSvgToPng>(dlsym(module.get(), kSvgPngEntryPoint));
  if (!render) {
    throw InputError(std::string("cannot draw a PNG plot: ") + kSvgPngModule + " has no " +
                     kSvgPngEntryPoint);
  }
  const std::string svg = to_svg(scene);
  std::string png;
  std::array<char, 512> error{};
  if (render(svg.data(), svg.size(), scene.width, scene.height, append, &png, error.data(),
             error.size()) != 0) {
    throw InputError(std::string("cannot draw a PNG plot: ") + error.data());
  }
  return png;
}

void write_plot_png(const PlotScene& scene, const std::string& path) {
  write_file_atomically(path, plot_png(scene));
}

}  // namespace walk
