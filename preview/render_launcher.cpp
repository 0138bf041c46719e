#include "preview/render_launcher.h"

#include <filesystem>
#include <fstream>

#include "solver/model/input_error.h"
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
                                   walk::fall_model_name(spec.fall)};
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
  return "walk-render is rendering frame " + std::to_string(frame) + " to " + output + " ...";
}

std::optional<std::string> RenderLauncher::poll() {
  if (!running()) return std::nullopt;
  const std::optional<int> status = child_->poll();
  if (!status) return std::nullopt;
  if (*status == 0) return "walk-render wrote " + output_;
  // The renderer's own last line says why.
  std::ifstream log(log_);
  std::string line, last;
  while (std::getline(log, line)) {
    if (!line.empty()) last = line;
  }
  return "walk-render failed: " + (last.empty() ? "see " + log_ : last);
}

}  // namespace preview
