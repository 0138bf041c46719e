#include "preview/render_launcher.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "solver/model/input_error.h"
#include "solver/model/params.h"

extern char** environ;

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
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  log_ = output + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, renderer.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) return "cannot start walk-render: " + std::string(strerror(error));
  pid_ = pid;
  output_ = output;
  return "walk-render is rendering frame " + std::to_string(frame) + " to " + output + " ...";
}

std::optional<std::string> RenderLauncher::poll() {
  if (!running()) return std::nullopt;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
  pid_ = 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "walk-render wrote " + output_;
  // The renderer's own last line says why.
  std::ifstream log(log_);
  std::string line, last;
  while (std::getline(log, line)) {
    if (!line.empty()) last = line;
  }
  return "walk-render failed: " + (last.empty() ? "see " + log_ : last);
}

}  // namespace preview
