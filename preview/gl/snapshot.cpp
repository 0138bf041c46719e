#include "preview/gl/snapshot.h"

#include "preview/gl/offscreen.h"
#include "preview/gl/png_writer.h"
#include "preview/hud_text.h"

namespace preview {

void write_snapshot(const FrameDrawer& drawer, const ViewState& state, Size size, int samples,
                    const std::string& path) {
  const OffscreenTarget target(size.width, size.height, samples);
  target.bind();
  drawer.draw(state, size.width, size.height);
  write_png_atomically(path, size.width, size.height, target.read_rgb());
}

std::string snapshot_stem(const ViewState& state) {
  const walk::Frame& frame = state.frame();
  return printf_string("preview-%s-%s-f%04d",
                       std::string(walk::figure_name(state.session.spec().figure)).c_str(),
                       walk::state_name(frame.state), frame.index);
}

void serve_requests(ViewState& state, const FrameDrawer& drawer, RenderLauncher& launcher,
                    Size size, int samples,
                    const std::function<void(const std::string&)>& on_saved) {
  drawer.clamp_scroll(state, size.width, size.height);
  Requests& requests = state.requests;
  if (requests.screenshot) {
    requests.screenshot = false;
    try {
      const std::string path = next_screenshot_path("out", snapshot_stem(state));
      write_snapshot(drawer, state, size, samples, path);
      state.notice = "saved " + path;
      if (on_saved) on_saved(path);
    } catch (const std::exception& error) {
      state.notice = std::string("screenshot failed: ") + error.what();
    }
  }
  if (requests.render) {
    requests.render = false;
    try {
      const std::string path = next_screenshot_path("out", "render-" + snapshot_stem(state));
      state.notice = launcher.launch(state.session.spec(), state.player.frame(), path);
      state.render_status = launcher.status();
    } catch (const std::exception& error) {
      state.notice = std::string("render failed: ") + error.what();
    }
  }
}

}  // namespace preview
