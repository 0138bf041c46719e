#include "solver/io/loadable_module.h"

#include <dlfcn.h>

#include <filesystem>

#include "solver/base/input_error.h"

namespace walk {

void LoadableModule::Close::operator()(void* handle) const {
  dlclose(handle);
}

// RTLD_NODELETE: glib's type system and OpenEXR's thread pool cannot be
// unloaded safely, so dlclose keeps the code mapped and only drops the reference (and a
// second load finds it already there).
LoadableModule::LoadableModule(const std::string& file_name, std::string purpose,
                               const std::string& remedy)
    : file_name_(file_name), purpose_(std::move(purpose)) {
  std::error_code ignored;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ignored);
  const std::string path = (self.parent_path() / file_name).string();
  handle_.reset(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE));
  if (!handle_) {
    const char* reason = dlerror();
    throw InputError("cannot " + purpose_ + ": " + std::string(reason ? reason : path) + " (" +
                     remedy + ")");
  }
}

void* LoadableModule::symbol(const char* name) const {
  void* found = dlsym(handle_.get(), name);
  if (!found) throw InputError("cannot " + purpose_ + ": " + file_name_ + " has no " + name);
  return found;
}

}  // namespace walk
