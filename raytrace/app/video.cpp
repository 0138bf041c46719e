#include "raytrace/app/video.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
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

std::string FrameRate::text() const {
  return std::to_string(num) + "/" + std::to_string(den);
}

namespace {

// The fraction nearest num/den with both terms at most `bound`: the better of the last
// convergent of its continued fraction within the bound and the semiconvergent after it.
FrameRate nearest_fraction(std::int64_t num, std::int64_t den, std::int64_t bound) {
  std::int64_t p0 = 0, q0 = 1, p1 = 1, q1 = 0;  // convergents h/k, the last two
  std::int64_t n = num, d = den;
  while (d != 0) {
    const std::int64_t a = n / d;
    const std::int64_t p2 = a * p1 + p0, q2 = a * q1 + q0;
    if (p2 > bound || q2 > bound) {
      // The largest semiconvergent within the bound, against the last convergent.
      if (q1 == 0) return {bound, 1};  // the whole part alone is past the bound
      const std::int64_t t = std::min((bound - p0) / p1, (bound - q0) / q1);
      const std::int64_t ps = t * p1 + p0, qs = t * q1 + q0;
      const long double x = static_cast<long double>(num) / static_cast<long double>(den);
      auto error = [&](std::int64_t p, std::int64_t q) {
        return std::abs(x - static_cast<long double>(p) / static_cast<long double>(q));
      };
      if (t > 0 && error(ps, qs) < error(p1, q1)) return {ps, qs};
      return {p1, q1};
    }
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    const std::int64_t r = n - a * d;
    n = d, d = r;
  }
  return {p1, q1};
}

}  // namespace

FrameRate frame_rate_of_step(double dt) {
  // Faster than the bound: the nearest fraction within it is the bound itself.
  if (dt < 1.0 / static_cast<double>(kMaxFrameRateTerm)) return {kMaxFrameRateTerm, 1};
  // dt = digits × 10^exponent, from the shortest decimal that reads back as dt ("0.0083",
  // "1.5e-05"): the number the user wrote, not the binary double nearest it.
  char buffer[32];
  const std::string shortest(buffer, std::to_chars(buffer, buffer + sizeof buffer, dt).ptr);
  std::int64_t digits = 0;
  int exponent = 0;
  bool point = false;
  const size_t e = std::min(shortest.find_first_of("eE"), shortest.size());
  for (size_t i = 0; i < e; ++i) {
    const char c = shortest[i];
    if (c == '.') {
      point = true;
    } else if (c >= '0' && c <= '9') {
      digits = digits * 10 + (c - '0');
      if (point) --exponent;
    }
  }
  if (e < shortest.size()) exponent += std::stoi(shortest.substr(e + 1));
  // 10^-exponent must fit 64 bits: digits past 10^-18 s are rounded off (such a rate is
  // beyond the bound anyway, and ends as the nearest fraction within it).
  for (; exponent < -18; ++exponent) digits = (digits + 5) / 10;
  // 1/dt = 10^-exponent / digits, in lowest terms.
  std::int64_t num = 1, den = digits;
  for (int i = 0; i < -exponent; ++i) num *= 10;
  for (int i = 0; i < exponent; ++i) den *= 10;
  const std::int64_t g = std::gcd(num, den);
  num /= g, den /= g;
  if (num <= kMaxFrameRateTerm && den <= kMaxFrameRateTerm) return {num, den};
  return nearest_fraction(num, den, kMaxFrameRateTerm);
}

namespace {

// The frames ffprobe decodes from `video`'s first stream, or -1 when it cannot tell.
long decoded_frames(const std::string& video) {
  if (!program_exists("ffprobe")) return -1;
  const ProcessLog out("walk-render-ffprobe");
  const int status =
      run_process({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                   "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", video},
                  {out.path()});
  const std::string text = out.text();
  char* end = nullptr;
  const long frames = std::strtol(text.c_str(), &end, 10);
  return status == 0 && end != text.c_str() ? frames : -1;
}

}  // namespace

void make_video(const std::string& pattern, int first_number, int frames, FrameRate rate,
                const std::string& video, Naming naming) {
  require_ffmpeg();
  // ffmpeg writes the temporary (it has the video's extension, which picks the container);
  // -y because the temporary exists already, created empty and exclusively.
  AtomicFile file(video, naming);
  std::vector<std::string> args = {
      "ffmpeg",     "-y",        "-loglevel",     "error",
      "-framerate", rate.text(), "-start_number", std::to_string(first_number),
      "-i",         pattern};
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
  if (const long decoded = decoded_frames(file.path()); decoded >= 0 && decoded != frames) {
    throw InputError("--video " + video + ": ffmpeg wrote " + std::to_string(decoded) +
                     " frames of " + std::to_string(frames) + " (a frame of " + pattern +
                     " missing or unreadable); no video written");
  }
  file.commit();
}

}  // namespace walk::rt
