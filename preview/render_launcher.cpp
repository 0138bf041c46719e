#include "preview/render_launcher.h"

#include <filesystem>
#include <fstream>

#include "solver/base/input_error.h"
#include "solver/io/progress.h"
#include "solver/model/params.h"

namespace preview {

std::string RenderLauncher::find_renderer() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "";
  const auto renderer = self.parent_path() / "walk-render";
  return std::filesystem::exists(renderer) ? renderer.string() : "";
}

std::vector<std::string> RenderLauncher::arguments(const walk::WalkSpec& spec, int frame,
                                                   const std::string& output) {
  std::vector<std::string> args = {"still",
                                   "--figure",
                                   std::string(walk::figure_name(spec.figure)),
                                   "--steps",
                                   std::to_string(spec.steps),
                                   "--frame",
                                   std::to_string(frame),
                                   "--ik",
                                   walk::ik_mode_name(spec.ik),
                                   "--fall",
                                   walk::fall_model_name(spec.fall),
                                   "--gait",
                                   walk::gait_name(spec.gait)};
  // Each parameter changed from the figure's defaults, so the still shows this walk.
  const walk::Params defaults = walk::default_params(spec.figure);
  for (const walk::ParamSpec& param : walk::param_specs()) {
    const double value = walk::written_value(param, spec.params);
    if (value == walk::written_value(param, defaults)) continue;
    args.push_back("--set");
    args.push_back(std::string(param.name) + "=" + walk::format_number(value));
  }
  args.insert(args.end(), {"--size", "1280x720", "-o", output});
  return args;
}

std::string RenderLauncher::launch(const walk::WalkSpec& spec, int frame,
                                   const std::string& output) {
  if (running()) return "walk-render is still busy with " + output_;
  const std::string renderer = find_renderer();
  if (renderer.empty()) return "walk-render is not built (looked beside walk-preview)";
  std::vector<std::string> args = arguments(spec, frame, output);
  args.insert(args.begin(), renderer);
  log_ = output + ".log";
  try {
    child_ = walk::ChildProcess::start(args, {log_});
  } catch (const walk::InputError& error) {
    return error.what();
  }
  output_ = output;
  frame_ = frame;
  started_ = std::chrono::steady_clock::now();
  command_.clear();
  for (const std::string& arg : args) command_ += (command_.empty() ? "" : " ") + arg;
  result_.clear();
  return status();
}

std::string RenderLauncher::status() const {
  if (!running()) return result_;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  return "walk-render: frame " + std::to_string(frame_) + " \u2192 " + output_ + ", " +
         walk::minutes_seconds(seconds) + " so far (log " + log_ + ")";
}

std::optional<std::string> RenderLauncher::poll() {
  if (!running()) return std::nullopt;
  const std::optional<int> exit = child_->poll();
  if (!exit) return std::nullopt;
  const std::string took = walk::minutes_seconds(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
  // The renderer's own last line says why it failed (it prints nothing when it succeeds).
  std::string last;
  {
    std::ifstream log(log_);
    std::string line;
    while (std::getline(log, line)) {
      if (!line.empty()) last = line;
    }
  }
  // The log says what made it, once walk-render has closed it.
  std::ofstream(log_, std::ios::app)
      << "walk-preview ran: " << command_ << "\nexit status " << *exit << " after " << took << "\n";
  result_ = *exit == 0
                ? "walk-render wrote " + output_ + " (frame " + std::to_string(frame_) +
                      ", 1280\u00d7720, " + took + ")"
                : "walk-render failed after " + took + ": " + (last.empty() ? "see " + log_ : last);
  return result_;
}

}  // namespace preview
