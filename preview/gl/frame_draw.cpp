#include "preview/gl/frame_draw.h"

#include <GL/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include "preview/gl/ik_overlay.h"
#include "preview/palette.h"
#include "solver/model/pose.h"

namespace preview {

namespace {

constexpr double kHudShare = 0.34;        // of the window's width
constexpr double kNarrativeShare = 0.30;  // of the window's height, when a lesson is loaded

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

double aspect_of(const Viewport& v) {
  return double(v.width) / v.height;
}

const char* compare_title(walk::IkMode mode) {
  return mode == walk::IkMode::Seed ? "seed: one J\u207a step a frame"
                                    : "exact: solved every frame";
}

}  // namespace

Layout layout_for(const ViewState& state, int width, int height) {
  Layout layout;
  const double hud_width = state.flat ? 0.0 : std::round(kHudShare * width);
  layout.hud = {0, 0, hud_width, double(height)};
  layout.scene = {hud_width, 0, width - hud_width, double(height)};
  // A lesson's narrative gets the bottom of the scene, so it never hides the feet.
  const int narrative_height =
      state.lesson && !state.flat ? static_cast<int>(kNarrativeShare * height) : 0;
  layout.narrative = {hud_width, double(height - narrative_height), layout.scene.width,
                      double(narrative_height)};
  const int view_height = height - narrative_height;
  const int count = state.compare ? 2 : 1;
  for (int i = 0; i < count; ++i) {
    const int x0 = static_cast<int>(hud_width + layout.scene.width * i / count);
    const int x1 = static_cast<int>(hud_width + layout.scene.width * (i + 1) / count);
    const walk::IkMode mode = !state.compare ? state.session.spec().ik
                              : i == 0       ? walk::IkMode::Seed
                                             : walk::IkMode::Exact;
    layout.views.push_back({{x0, narrative_height, x1 - x0, view_height},
                            {double(x0), 0, double(x1 - x0), double(view_height)},
                            mode});
  }
  return layout;
}

FrameDrawer::FrameDrawer() : text_(make_text_renderer()) {}

void FrameDrawer::draw_scene(const ViewState& state, const SceneView& view, int height,
                             std::vector<std::pair<SceneLabel, glm::dvec2>>& labels) const {
  const walk::Timeline& timeline = state.session.timeline(view.mode);
  const walk::Frame& frame = timeline.frames[state.player.frame()];
  const ViewMatrices m =
      view_matrices(state.camera, state.session.scene_box(), aspect_of(view.viewport));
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
  }
  meshes_.draw(timeline.spec.figure, shapes, !state.flat);
  if (state.flat) return;
  for (SceneLabel& label : draw_ik_overlay(timeline, frame)) {
    const glm::dvec2 at = project_to_pixel(m, view.viewport, height, label.at);
    labels.emplace_back(std::move(label), at);
  }
}

void FrameDrawer::draw_screen_text(
    const ViewState& state, const Layout& layout, int width, int height,
    const std::vector<std::pair<SceneLabel, glm::dvec2>>& labels) const {
  pixel_space(width, height);
  const double px = font_px(height);
  for (const auto& [label, at] : labels) {
    // The target's label sits above its point, so the point itself stays visible.
    const bool target = label.text == "target";
    draw_label(*text_, label.text, at.x, target ? at.y - 1.2 * px : at.y, 0.8 * px,
               target ? colours::kTarget : colours::kAlpha);
  }
  const walk::Frame& frame = state.frame();
  std::vector<HudLine> lines = hud_lines(state.timeline(), frame);
  lines.push_back({printf_string("%s \u00b7 \u00d7%g \u00b7 loop %s \u00b7 h: keys",
                                 state.player.playing() ? "playing" : "paused",
                                 state.player.speed(), state.player.looping() ? "on" : "off"),
                   LineStyle::Dim});
  draw_hud(*text_, lines, layout.hud);
  if (state.compare) {
    for (const SceneView& view : layout.views) {
      const walk::Frame& f = state.session.timeline(view.mode).frames[frame.index];
      const std::string title = std::string(compare_title(view.mode)) +
                                printf_string("   residual %.1e m", f.ik.residual);
      draw_notice(*text_, title, view.area, 0.75 * px);
    }
  }
  const PixelRect& scene = layout.scene;
  if (!state.notice.empty()) {
    const double top = state.compare ? 2.4 * px : 0.0;
    draw_notice(*text_, state.notice, {scene.x, scene.y + top, scene.width, scene.height},
                0.9 * px);
  }
  if (state.lesson) {
    draw_narrative(*text_, state.lesson->title(), state.lesson->narrative(frame.state),
                   state.lesson->equation(frame.state), layout.narrative, 0.85 * px);
  }
  if (state.help) draw_help(*text_, width, height);
  glDisable(GL_BLEND);
}

void FrameDrawer::draw(const ViewState& state, int width, int height) const {
  clear_to_sky(width, height, state.flat);
  const Layout layout = layout_for(state, width, height);
  std::vector<std::pair<SceneLabel, glm::dvec2>> labels;
  for (const SceneView& view : layout.views) draw_scene(state, view, height, labels);
  if (!state.flat) draw_screen_text(state, layout, width, height, labels);
}

std::vector<std::pair<std::string, glm::dvec2>> joint_pixels(const ViewState& state, int width,
                                                             int height) {
  const Layout layout = layout_for(state, width, height);
  const SceneView& view = layout.views.front();
  const ViewMatrices m =
      view_matrices(state.camera, state.session.scene_box(), aspect_of(view.viewport));
  const walk::Frame& frame = state.session.timeline(view.mode).frames[state.player.frame()];
  std::vector<std::pair<std::string, glm::dvec2>> joints;
  for (int j = 0; j < walk::kJointCount; ++j) {
    const auto joint = static_cast<walk::Joint>(j);
    joints.emplace_back(std::string(walk::joint_name(joint)),
                        project_to_pixel(m, view.viewport, height, walk::at(frame.joints, joint)));
  }
  return joints;
}

}  // namespace preview
