#include "raytrace/app/video.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "solver/base/input_error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/process.h"

namespace walk::rt {

namespace fs = std::filesystem;

void require_ffmpeg() {
  if (!program_exists("ffmpeg")) {
    throw InputError("--video needs ffmpeg, which is not on PATH (Debian: apt install ffmpeg)");
  }
}

void make_video(const std::string& pattern, int first_number, int fps, const std::string& video) {
  require_ffmpeg();
  // ffmpeg writes the temporary (it has the video's extension, which picks the container);
  // -y because the temporary exists already, created empty and exclusively.
  AtomicFile file(video);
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
  if (fs::path(video).extension() == ".gif") {
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"});
  } else {
    // yuv420p plays everywhere; H.264 needs even sides.
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-vf",
                             "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  }
  args.push_back(file.path());
  // ffmpeg's complaints go to a log, so that a failure is one line of ours.
  const ProcessLog log("walk-render-ffmpeg");
  const int status = run_process(args, {log.path()});
  if (status != 0) {
    const std::string said = log.text();
    const std::string why = log.last_line();
    if (said.find(std::strerror(ENOSPC)) != std::string::npos) {
      throw InputError("no space left writing " + video);
    }
    throw InputError("--video " + video + ": ffmpeg failed (exit status " + std::to_string(status) +
                     (why.empty() ? "" : ": " + why) + ")");
  }
  file.commit();
}

}  // namespace walk::rt
