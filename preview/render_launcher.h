// `r`: the current frame sent to walk-render (the path tracer beside this program) as a
// separate process in the background. The window keeps running and says, until the render
// ends, how long it has been running (status()); poll() says when the still is written and
// where, or why not. The log beside the image holds walk-render's output, then one line of
// ours: the command, its exit status and time.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "solver/io/process.h"
#include "solver/model/timeline.h"

namespace preview {

class RenderLauncher {
 public:
  // walk-render in the folder of this executable ("" when it is not there).
  static std::string find_renderer();

  // Starts it for `frame` of the walk; returns the message for the screen.
  std::string launch(const walk::WalkSpec& spec, int frame, const std::string& output);
  // When the running render has finished: what to tell the class.
  std::optional<std::string> poll();
  // While it runs, "walk-render: frame 31 → out/render-….png, 0:12 so far"; after, where
  // the image went (or why not); "" before the first render.
  std::string status() const;
  bool running() const { return child_ && child_->running(); }

  // The arguments for walk-render still (without the program's name), per DESIGN.md.
  static std::vector<std::string> arguments(const walk::WalkSpec& spec, int frame,
                                            const std::string& output);

 private:
  std::optional<walk::ChildProcess> child_;  // the last render started
  std::string output_, log_, command_, result_;
  int frame_ = 0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace preview
