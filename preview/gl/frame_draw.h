// Draws one whole picture of the class view into the current framebuffer: the 3-D view
// (or two of them, seed | exact), the IK overlay, and the panels. It also says where the
// joints land, with the very matrices it draws with.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "preview/controller.h"
#include "preview/gl/ik_overlay.h"
#include "preview/gl/panels.h"
#include "preview/gl/shapes_draw.h"
#include "preview/gl/text.h"
#include "preview/screen_layout.h"

namespace preview {

class FrameDrawer {
 public:
  FrameDrawer();  // needs a current GL context

  void draw(const ViewState& state, int width, int height) const;
  // The layout draw() uses, measured with this drawer's font.
  Layout layout(const ViewState& state, int width, int height) const;
  // After a key: the lesson's scroll kept within its text, so PgUp after PgDn at the end
  // moves at once.
  void clamp_scroll(ViewState& state, int width, int height) const;
  const TextRenderer& text() const { return *text_; }

 private:
  void draw_scene(const ViewState& state, const SceneView& view) const;
  void draw_screen_text(const ViewState& state, const Layout& layout, int width, int height) const;

  ShapeMeshes meshes_;
  std::unique_ptr<TextRenderer> text_;
};

}  // namespace preview
