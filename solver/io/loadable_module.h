// A shared module beside the running program, opened with dlopen only when it is needed.
// Some outputs need libraries that cost more start-up than the rest of a program (librsvg
// for PNG plots, ~40 libraries; it was OpenImageIO's ~260 for walk-render's EXRs, now
// OpenEXR's handful), and most
// runs never write them, so those outputs live in modules with a C interface, loaded here.
#pragma once

#include <memory>
#include <string>

namespace walk {

class LoadableModule {
 public:
  // Opens `file_name` from the running program's folder. Throws InputError
  // "cannot <purpose>: <dlerror> (<remedy>)" when it cannot.
  LoadableModule(const std::string& file_name, std::string purpose, const std::string& remedy);

  // The module's C function `name` as a pointer of type F; throws InputError without it.
  template <typename F>
  F entry(const char* name) const {
    return reinterpret_cast<F>(symbol(name));
  }

 private:
  void* symbol(const char* name) const;

  struct Close {
    void operator()(void* handle) const;
  };
  std::unique_ptr<void, Close> handle_;
  std::string file_name_, purpose_;
};

}  // namespace walk
