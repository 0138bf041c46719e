#include "preview/snapshot.h"

#include "preview/hud_text.h"
#include "preview/offscreen.h"
#include "preview/png_writer.h"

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

}  // namespace preview
