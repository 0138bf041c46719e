#include "raytrace/app/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "solver/model/input_error.h"

extern char** environ;

namespace walk::rt {

namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

int run(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void require_ffmpeg() {
  if (!on_path("ffmpeg")) {
    throw InputError("--video needs ffmpeg, which is not on PATH (Debian: apt install ffmpeg)");
  }
}

void make_video(const std::string& pattern, int first_number, int fps, const std::string& video) {
  require_ffmpeg();
  namespace fs = std::filesystem;
  const fs::path target(video);
  const fs::path temp =
      target.parent_path() / ("." + target.stem().string() + ".tmp" + std::to_string(getpid()) +
                              target.extension().string());
  std::vector<std::string> args = {"ffmpeg",
                                   "-y",
                                   "-loglevel",
                                   "error",
                                   "-framerate",
                                   std::to_string(fps),
                                   "-start_number",
                                   std::to_string(first_number),
                                   "-i",
                                   pattern};
  if (target.extension() == ".gif") {
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"});
  } else {
    // yuv420p plays everywhere; H.264 needs even sides.
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-vf",
                             "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  }
  args.push_back(temp.string());
  const int status = run(args);
  std::error_code ec;
  if (status != 0) {
    fs::remove(temp, ec);
    throw InputError("--video " + video + ": ffmpeg failed (exit status " + std::to_string(status) +
                     ")");
  }
  fs::rename(temp, target, ec);
  if (ec) throw InputError("--video " + video + ": " + ec.message());
}

}  // namespace walk::rt
