#include "raytrace/app/video.h"

#include <filesystem>
#include <vector>

#include "solver/io/atomic_file.h"
#include "solver/io/process.h"
#include "solver/model/input_error.h"

namespace walk::rt {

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
  if (std::filesystem::path(video).extension() == ".gif") {
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"});
  } else {
    // yuv420p plays everywhere; H.264 needs even sides.
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-vf",
                             "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  }
  args.push_back(file.path());
  const int status = run_process(args);
  if (status != 0) {
    throw InputError("--video " + video + ": ffmpeg failed (exit status " + std::to_string(status) +
                     ")");
  }
  file.commit();
}

}  // namespace walk::rt
