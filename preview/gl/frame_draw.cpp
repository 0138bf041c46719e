#include "preview/gl/frame_draw.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "preview/gl/drawing_gl.h"
#include "preview/gl/ik_overlay.h"
#include "preview/onion.h"
#include "preview/palette.h"
#include "preview/side_marks.h"
#include "solver/base/utf8.h"
#include "solver/model/pose.h"

namespace preview {

namespace {

void clear_to_sky(int width, int height, bool flat) {
  glViewport(0, 0, width, height);
  glClearColor(colours::kSkyTop[0], colours::kSkyTop[1], colours::kSkyTop[2], 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (flat) return;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3fv(colours::kSkyBottom.data());
  glVertex2d(-1, -1);
  glVertex2d(1, -1);
  glColor3fv(colours::kSkyTop.data());
  glVertex2d(1, 1);
  glVertex2d(-1, 1);
  glEnd();
}

void load_matrices(const ViewMatrices& m) {
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(glm::value_ptr(m.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(glm::value_ptr(m.view));
}

void pixel_space(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, height, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

// How pale an onion-skin ghost is (and so how translucent: 1 − this opaque).
constexpr float kGhostPaleness = 0.55f;

}  // namespace

FrameDrawer::FrameDrawer() : text_(make_text_renderer()) {}

void FrameDrawer::draw_scene(const ViewState& state, const SceneView& view) const {
  const walk::Timeline& timeline = state.session.timeline(view.mode);
  const walk::Frame& frame = state.session.frame_at(view.mode, state.player.frame());
  const ViewMatrices m = matrices_of(state, view);
  glViewport(view.viewport.x, view.viewport.y, view.viewport.width, view.viewport.height);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  load_matrices(m);
  glShadeModel(GL_SMOOTH);
  const walk::Shapes shapes = walk::make_shapes(timeline.spec.figure, timeline.spec.params, frame);
  if (!state.flat) {
    set_lights();
    // The drawn ground, as walk-render has it: one foot radius below y = 0, so the foot
    // spheres (centred on the model's y = 0) stand on it instead of sinking in half.
    draw_ground(state.session.scene_box(), shapes.ground.height);
    // Onion skin: the step's other poses, pale, unlit (flat silhouettes in the limbs'
    // colours, and cheaper) and translucent; the depth buffer is cleared after them so
    // the current pose is always drawn whole, in front.
    const std::vector<int> ghosts = onion_frames(timeline, state.player.frame(), state.onion);
    for (const int index : ghosts) {
      const walk::Frame& ghost = timeline.frames[static_cast<size_t>(index)];
      meshes_.draw(timeline.spec.figure,
                   walk::make_shapes(timeline.spec.figure, timeline.spec.params, ghost), false,
                   kGhostPaleness);
    }
    if (!ghosts.empty()) glClear(GL_DEPTH_BUFFER_BIT);
  }
  meshes_.draw(timeline.spec.figure, shapes, !state.flat);
  if (state.flat) return;
  draw_ik_overlay(timeline, frame);
}

void FrameDrawer::draw_screen_text(const ViewState& state, const Layout& layout, int width,
                                   int height) const {
  pixel_space(width, height);
  const double px = layout.px;
  const auto measure = [this](std::string_view utf8, double size) {
    return text_->width(utf8, size);
  };
  // The side view's ground: footprints, contacts and the ruler, under the figure.
  if (state.camera.mode == ViewMode::Side) {
    for (const SceneView& view : layout.views) {
      const walk::Timeline& timeline = state.session.timeline(view.mode);
      const size_t index =
          std::min(static_cast<size_t>(state.player.frame()), timeline.frames.size() - 1);
      const double ground =
          walk::make_shapes(timeline.spec.figure, timeline.spec.params, timeline.frames[index])
              .ground.height;
      draw_drawing(*text_, side_marks(timeline, index, matrices_of(state, view), view.viewport,
                                      height, ground, marks_px(px), measure)
                               .drawing);
    }
  }
  if (layout.plot_rect.height > 0) draw_drawing(*text_, layout.plot.drawing);
  for (const SceneView& view : layout.views) {
    for (const PlacedLabel& label : view_labels(state, view, layout, height, measure)) {
      draw_label(*text_, label, layout.label_px, label.target ? colours::kTarget : colours::kAlpha);
    }
  }
  const walk::Frame& frame = state.frame();
  std::vector<HudLine> lines = hud_lines(state.timeline(), frame);
  lines.push_back({printf_string("%s \u00b7 \u00d7%g \u00b7 loop %s \u00b7 h: keys",
                                 state.player.playing() ? "playing" : "paused",
                                 state.player.speed(), state.player.looping() ? "on" : "off"),
                   LineStyle::Dim});
  // The last render, wrapped to the HUD's columns (a dim line holds about 39 of them).
  for (std::string& line : wrap_words(state.render_status, 39, [](std::string_view t) {
         return double(walk::code_point_count(t));
       })) {
    lines.push_back({std::move(line), LineStyle::Dim});
  }
  // Under a panel over the HUD's column, only the HUD's essentials, in their strip.
  if (!layout.params.over_hud) draw_hud(*text_, lines, layout.hud, layout.px);
  draw_text_panel(*text_, layout.hud_strip);
  draw_text_panel(*text_, layout.notice);
  for (const SceneView& view : layout.views) {
    double y = view.title_y;
    for (const std::string& title : view.title) {
      y += view.title_px * kLineSpacing;
      text_->draw(view.area.x + px, y - 0.3 * view.title_px, title, view.title_px,
                  colours::kTextDim);
    }
  }
  draw_text_panel(*text_, layout.lesson);
  draw_param_panel(*text_, state, layout.params);
  if (state.help) draw_help(*text_, width, height);
  glDisable(GL_BLEND);
}

Layout FrameDrawer::layout(const ViewState& state, int width, int height) const {
  return layout_for(state, width, height,
                    [this](std::string_view utf8, double px) { return text_->width(utf8, px); });
}

void FrameDrawer::clamp_scroll(ViewState& state, int width, int height) const {
  LessonScroll& scroll = state.lesson_scroll;
  scroll.offset = std::min(scroll.offset, lesson_scroll_limit(layout(state, width, height)));
}

void FrameDrawer::draw(const ViewState& state, int width, int height) const {
  clear_to_sky(width, height, state.flat);
  const Layout layout = this->layout(state, width, height);
  for (const SceneView& view : layout.views) draw_scene(state, view);
  if (!state.flat) draw_screen_text(state, layout, width, height);
}

}  // namespace preview
