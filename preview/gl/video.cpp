#include "preview/gl/video.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>

#include "preview/gl/offscreen.h"
#include "preview/player.h"
#include "preview/screen_layout.h"
#include "solver/base/input_error.h"
#include "solver/io/interrupt.h"
#include "solver/io/process.h"
#include "solver/io/progress.h"

namespace preview {

namespace fs = std::filesystem;

std::string video_frame_rate(double dt) {
  const long micros = std::max(1L, std::lround(dt * 1e6));
  return "1000000/" + std::to_string(micros);
}

namespace {

// ffmpeg reading the raw frames of `size` at `frame_rate` from stdin.
std::vector<std::string> ffmpeg_reading_frames(Size size, const std::string& frame_rate) {
  // -y: the output's temporary exists already (AtomicFile made it, empty and exclusively).
  return {"ffmpeg",
          "-hide_banner",
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pix_fmt",
          "rgb24",
          "-video_size",
          std::to_string(size.width) + "x" + std::to_string(size.height),
          "-framerate",
          frame_rate,
          "-i",
          "pipe:0"};
}

}  // namespace

std::vector<std::string> ffmpeg_palette_args(Size size, const std::string& frame_rate,
                                             const std::string& palette) {
  std::vector<std::string> args = ffmpeg_reading_frames(size, frame_rate);
  // stats_mode=full: the palette of every pixel of the film, not of the frames' changes.
  args.insert(args.end(),
              {"-vf", "palettegen=stats_mode=full", "-frames:v", "1", "-update", "1", palette});
  return args;
}

std::vector<std::string> ffmpeg_video_args(Size size, const std::string& frame_rate,
                                           const std::string& path, const std::string& palette) {
  std::vector<std::string> args = ffmpeg_reading_frames(size, frame_rate);
  if (!palette.empty()) {
    // The film's palette, made by the first pass, maps each frame as it comes.
    args.insert(args.end(), {"-i", palette, "-lavfi", "[0:v][1:v]paletteuse"});
  } else {
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt",
                             "yuv420p", "-movflags", "+faststart"});
  }
  args.push_back(path);
  return args;
}

namespace {

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// A write into a pipe whose reader died must fail with EPIPE, not kill us before the
// temporary is removed.
class IgnoredSigpipe {
 public:
  IgnoredSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, &previous_);
  }
  ~IgnoredSigpipe() { sigaction(SIGPIPE, &previous_, nullptr); }
  IgnoredSigpipe(const IgnoredSigpipe&) = delete;
  IgnoredSigpipe& operator=(const IgnoredSigpipe&) = delete;

 private:
  struct sigaction previous_ {};
};

// Writes all of `bytes`; false when the reader is gone or Ctrl-C came (EINTR).
bool write_all(int fd, const std::vector<std::uint8_t>& bytes,
               const walk::InterruptWatch& interrupt) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR && !interrupt.interrupted()) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

// ffmpeg is looked for first: without it, not even the temporary is made.
const std::string& with_ffmpeg(const std::string& path) {
  if (!walk::program_exists("ffmpeg")) {
    throw walk::InputError(
        "--video needs ffmpeg, which is not on PATH (Debian package: ffmpeg; "
        "scripts/install-deps.sh installs it)");
  }
  return path;
}

// The lesson panel's offset for frame i of n of the current state: i/n of the way down.
void scroll_with_state(const FrameDrawer& drawer, ViewState& state, Size size) {
  const walk::Frame& frame = state.frame();
  const int limit = lesson_scroll_limit(drawer.layout(state, size.width, size.height));
  const double through =
      frame.frames_in_state > 0 ? double(frame.frame_in_state) / frame.frames_in_state : 0.0;
  state.lesson_scroll = {span_of(state.timeline(), state.player.frame()),
                         static_cast<int>(std::lround(std::clamp(through, 0.0, 1.0) * limit))};
}

}  // namespace

VideoOutput::VideoOutput(const std::string& path)
    : file_(with_ffmpeg(path)), gif_(ends_with(path, ".gif")) {}

int VideoOutput::write(const FrameDrawer& drawer, ViewState& state, Size size, int samples) {
  const walk::Timeline& timeline = state.timeline();
  const int frames = static_cast<int>(timeline.frames.size());
  const std::string rate = video_frame_rate(timeline.spec.params.dt);
  const OffscreenTarget target(size.width, size.height, samples);
  const IgnoredSigpipe sigpipe;
  // A GIF is drawn twice: once for its palette, once through it. One pass with the
  // palette made on the way held every frame in ffmpeg until the last had come (about
  // 2 GB for 305 frames at 1280x720); two hold one frame at a time.
  const int passes = gif_ ? 2 : 1;
  walk::ProgressBar bar("walk-preview", passes * frames, false);
  // A film plays: its HUD says so, and since nobody can scroll it, a lesson's text scrolls
  // through each state as the state plays (from its top at the state's first frame to its
  // end at the last).
  if (!state.player.playing()) state.player.toggle_play(timeline);
  std::vector<std::uint8_t> pixels;  // each frame's, read into one buffer
  // Every frame of the walk into a new ffmpeg running `args`, which writes `written`; false
  // after Ctrl-C. Throws InputError when ffmpeg fails or stops reading (a full disk named
  // as the file it was writing: the palette's is TMPDIR's).
  auto pass = [&](const std::vector<std::string>& args, int pass_index,
                  const std::string& written) {
    const walk::ProcessLog log("walk-preview-ffmpeg");
    walk::ChildProcess ffmpeg =
        walk::ChildProcess::start(args, {log.path()}, walk::ProcessInput::Pipe);
    bool piped = true;
    const std::string label = passes > 1 && pass_index == 0 ? "palette, frame " : "frame ";
    for (int i = 0; i < frames && piped && !interrupt_.interrupted(); ++i) {
      state.player.seek(i);
      scroll_with_state(drawer, state, size);
      target.bind();
      drawer.draw(state, size.width, size.height);
      target.read_rgb(pixels);
      piped = write_all(ffmpeg.input(), pixels, interrupt_);
      bar.update(pass_index * frames + i, 1.0, label + std::to_string(i));
    }
    const int status = ffmpeg.wait();
    if (interrupt_.interrupted()) return false;
    if (status != 0 || !piped) {
      const std::string why = log.last_line();
      if (why.find(std::strerror(ENOSPC)) != std::string::npos) {
        throw walk::InputError("no space left writing " + walk::quoted_text(written));
      }
      throw walk::InputError("--video " + walk::quoted_text(file_.target()) +
                             ": ffmpeg failed (exit status " + std::to_string(status) +
                             (why.empty() ? "" : ": " + why) + ")");
    }
    return true;
  };
  // The palette is a temporary of its own in TMPDIR, removed whatever happens.
  std::optional<walk::AtomicFile> palette;
  bool done = true;
  if (gif_) {
    palette.emplace((fs::temp_directory_path() / "walk-preview-palette.png").string());
    done = pass(ffmpeg_palette_args(size, rate, palette->path()), 0, palette->path());
  }
  done = done && pass(ffmpeg_video_args(size, rate, file_.path(), palette ? palette->path() : ""),
                      passes - 1, file_.target());
  bar.finish();
  if (!done) {
    std::cerr << "walk-preview: interrupted; no video written\n";
    return 130;  // the temporaries go with file_ and palette
  }
  file_.commit();
  return 0;
}

}  // namespace preview
