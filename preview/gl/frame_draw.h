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

namespace preview {

struct SceneView {
  Viewport viewport;  // OpenGL's, origin bottom-left
  PixelRect area;     // the same, origin top-left
  walk::IkMode mode;
};

struct Layout {
  PixelRect hud;        // width 0 when there is none (flat pictures)
  PixelRect scene;      // the part of the window the 3-D views share
  PixelRect narrative;  // the lesson's panel, under the views (height 0 without one)
  std::vector<SceneView> views;
};

Layout layout_for(const ViewState& state, int width, int height);

// The pixel position (origin top-left) of every joint of the current frame in the first
// 3-D view, from the same layout and matrices the picture is drawn with.
std::vector<std::pair<std::string, glm::dvec2>> joint_pixels(const ViewState& state, int width,
                                                             int height);

class FrameDrawer {
 public:
  FrameDrawer();  // needs a current GL context

  void draw(const ViewState& state, int width, int height) const;
  const TextRenderer& text() const { return *text_; }

 private:
  void draw_scene(const ViewState& state, const SceneView& view, int height,
                  std::vector<std::pair<SceneLabel, glm::dvec2>>& labels) const;
  void draw_screen_text(const ViewState& state, const Layout& layout, int width, int height,
                        const std::vector<std::pair<SceneLabel, glm::dvec2>>& labels) const;

  ShapeMeshes meshes_;
  std::unique_ptr<TextRenderer> text_;
};

}  // namespace preview
