// Where everything of the class view goes in a window of a given size: the head-up panel,
// the notice band over the 3-D views (so a notice never covers the figure), the 3-D views,
// the lesson panel under them and the parameter panel beside them, and the lines of text
// each panel shows, wrapped whole and scrolled. Pure (text is measured by a function), so
// tests check the layout without a display; preview/gl draws exactly this.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "preview/angle_plot.h"
#include "preview/camera.h"
#include "preview/controller.h"
#include "preview/overlay_labels.h"
#include "preview/palette.h"
#include "preview/text_wrap.h"

namespace preview {

struct PixelRect {
  double x = 0, y = 0, width = 0, height = 0;  // origin top-left
  bool contains(double px, double py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
  double bottom() const { return y + height; }
};

// The font size for a window: about 1/29 of its height, 25 px at 720p; of its width where
// that is the shorter side (a portrait window's height gave a 600-px-wide window a 28 px
// font, and the seed | exact titles did not fit their views).
double font_px(int window_width, int window_height);

// The smallest useful size of each part, in pixels; below it the layout gives something
// else up (a classroom projector at 640x480 or 800x600 is where they bind):
// - a 3-D view: two views stand side by side only when each keeps kMinViewWidth (else they
//   are stacked, each keeping kMinViewHeight, else only the walk asked for is shown), and
//   the parameter panel stands beside them only when they keep it (else it opens over the
//   HUD's column, which it hides while open); it takes at most kMaxParamPanelShare of the
//   width, its font shrinking to fit (down to kMinHudPx) in a narrow portrait window;
// - the lesson panel keeps its title and kMinLessonLines lines of text;
// - the plot keeps kMinPlotHeight, its curves kMinCurvesShare of its width (the legend
//   shortens its names, then moves over the curves); shorter than that it gives way.
// - the HUD's body font: the HUD's column is widened to hold kHudColumns of it at
//   kMinHudPx (at 640x480 a third of the width drew it 10 px tall, its dim lines 8 px);
// - the IK overlay's labels shrink with a small view, down to marks_px, so they do not
//   cover the figure they label.
inline constexpr int kHudColumns = 34;  // the HUD's longest lines are ~33 characters
inline constexpr double kMinHudPx = 12;
inline constexpr double kMinViewWidth = 180;
inline constexpr double kMinViewHeight = 100;
inline constexpr int kMinLessonLines = 2;
inline constexpr double kMinPlotHeight = 96;
inline constexpr double kLineSpacing = 1.32;  // baseline to baseline, in font sizes
inline constexpr double kMaxParamPanelShare = 0.5;
inline constexpr double kParamPanelFontShare = 0.8;  // of the window's font

struct PanelLine {
  std::string text;
  double px;
  Rgb colour;
};

// Lines of text on one dark panel, already wrapped and scrolled.
struct TextPanel {
  PixelRect rect;  // height 0: nothing to draw
  double margin = 0;
  std::vector<PanelLine> pinned;  // first, never scrolled (the lesson's title)
  std::vector<PanelLine> lines;   // those of the scrolled part shown
  ScrollWindow scroll;            // over all of them (nothing hidden when !more_*)
  std::string status;             // right of the first pinned line: "lines 1–6 of 17 · PgDn ↓"
};

struct SceneView {
  Viewport viewport;  // OpenGL's, origin bottom-left
  PixelRect area;     // the same, origin top-left
  walk::IkMode mode;
  std::vector<std::string> title;  // seed | exact: what this view is, in the notice band
  double title_px = 0;             // its font size (smaller where the view is narrow)
  double title_y = 0;              // the top of its first line (the band's, or over its view)
  double ground_room = 0;          // the side view's share of the height kept for its ground marks
};

struct ParamPanelLayout {
  PixelRect rect;  // width 0 when the panel is closed
  double px = 0, row_height = 0, margin = 0;
  ScrollWindow rows;       // the parameters shown (indices into walk::param_specs())
  double first_row_y = 0;  // top of the first shown row
  bool over_hud = false;   // opened over the HUD's column (too little room beside the views)
  double minus_x = 0, plus_x = 0, button_width = 0;  // the [−] [+] buttons of each row
};

struct Layout {
  double px = 14;       // the body font size
  double label_px = 0;  // the IK overlay's labels
  PixelRect hud;        // width 0 when there is none (flat pictures)
  TextPanel hud_strip;  // the HUD's essentials under a parameter panel over the HUD's column
  PixelRect scene;      // the part of the window right of the HUD
  TextPanel notice;     // the band at the top of the scene: the notice, then seed | exact titles
  double title_px = 0, title_y = 0;
  TextPanel lesson;  // the lesson's panel under the views (height 0 without one)
  PixelRect lesson_area;
  ParamPanelLayout params;
  PixelRect plot_rect;  // the joint-angle plot under the views (height 0 when off)
  AnglePlot plot;
  std::vector<SceneView> views;
  bool stacked = false;          // seed over exact, where side by side they would be too narrow
  bool compare_dropped = false;  // b is on but the window has room for one view only
};

// The font size of the side view's ground marks and of the angle plot, for a body font px
// (15 px at 720p, as the HUD's smallest lines).
inline double marks_px(double px) {
  return 0.62 * px;
}

// `measure(text, px)`: the drawn width of text at font size px.
using SizedMeasure = std::function<double(std::string_view, double)>;
Layout layout_for(const ViewState& state, int width, int height, const SizedMeasure& measure);

// The box the camera frames at the current frame: the whole walk when it is short, else a
// window of two steps' width that follows the hips (a 10-step walk would otherwise be drawn
// at a fifth of the size, its labels on top of each other).
SceneBox camera_box(const ViewState& state);

// The matrices a view is drawn with (the camera following the walk, the ground's room).
ViewMatrices matrices_of(const ViewState& state, const SceneView& view);

// The pixel position (origin top-left) of every joint of the current frame in the first
// 3-D view, from the same layout and matrices the picture is drawn with.
std::vector<std::pair<std::string, glm::dvec2>> joint_pixels(const ViewState& state,
                                                             const Layout& layout, int height);
// The same for frame `index` of the view's walk (an onion ghost's pose).
std::vector<std::pair<std::string, glm::dvec2>> joint_pixels_at(const ViewState& state,
                                                                const Layout& layout, int height,
                                                                size_t index);

// The IK overlay's labels of a view's current frame, placed at the layout's label size clear
// of the figure as that view draws it (place_labels); none in the front view.
std::vector<PlacedLabel> view_labels(const ViewState& state, const SceneView& view,
                                     const Layout& layout, int height, const SizedMeasure& measure);

// The lesson panel's last scroll offset for this layout: PgDn beyond it does nothing.
int lesson_scroll_limit(const Layout& layout);

// The help card (h): the keys in two columns, each help text wrapped to the columns that
// let the font be largest in this window (unwrapped, the longest text set both columns'
// width, and at 640x480 the card was drawn at 8 px).
struct HelpLayout {
  PixelRect panel;
  double px = 0;
  struct Line {
    double x, y;  // baseline start
    std::string text;
    bool key;  // the key's name (highlighted), or its help
  };
  std::vector<Line> lines;  // the heading first
};
HelpLayout help_layout(int width, int height, const SizedMeasure& measure);

// What a click at (x, y) in the parameter panel does: select a row, and step it by −1 or +1
// (its [−] [+] buttons) or start typing its value (the value).
struct ParamClick {
  int index;
  int direction;  // −1, +1, or 0: the row itself
};
std::optional<ParamClick> param_click(const Layout& layout, double x, double y);

}  // namespace preview
