#include "preview/screen_layout.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "preview/player.h"
#include "solver/model/pose.h"

namespace preview {

namespace {

constexpr double kHudShare = 0.34;        // of the window's width
constexpr double kNarrativeShare = 0.36;  // of the window's height, when a lesson is loaded
constexpr int kParamColumns = 27;         // "→ body_mass    1000 deg/s^2" and its buttons
constexpr double kPlotShare = 0.34;       // of the window's height, when the plot is shown
// With a lesson and the plot both under them, the views still keep this share of the height
// (both at their own shares left the figure 80 px tall at 720p, under its own labels): the
// plot gives way first, down to kMinPlotShare, then the lesson.
constexpr double kMinViewShare = 0.36;
constexpr double kMinPlotShare = 0.24;
// The side view's ground marks under the ground line, in marks_px font sizes: two lanes of
// footprints, the ruler's ticks and its numbers (side_marks.cpp), and a little air.
constexpr double kGroundMarks = 4.6;

// The side-by-side views' titles: seed | exact IK of the seed's walk, or (a natural walk)
// the seed's walk | the natural one (session.h).
const char* compare_title(walk::IkMode mode, walk::Gait gait) {
  if (gait == walk::Gait::Natural) {
    return mode == walk::IkMode::Seed ? "the seed's walk" : "natural: a person's walk";
  }
  return mode == walk::IkMode::Seed ? "seed: one J\u207a step a frame"
                                    : "exact: solved every frame";
}

void add_lines(std::vector<PanelLine>& lines, const std::vector<std::string>& texts, double px,
               const Rgb& colour) {
  for (const std::string& text : texts) lines.push_back({text, px, colour});
}

// What the scroll bar's words say: where the shown lines are, and the key for the rest.
std::string scroll_status(const ScrollWindow& scroll) {
  if (!scroll.more_above() && !scroll.more_below()) return "";
  std::string status = fmt::format("lines {}\u2013{} of {}", scroll.first + 1,
                                   scroll.first + scroll.shown, scroll.total);
  if (scroll.more_above()) status += " \u00b7 PgUp \u2191";
  if (scroll.more_below()) status += " \u00b7 PgDn \u2193";
  return status;
}

// The lesson's lines for the current state: its title pinned at the top (with the scroll
// status beside it), then the equation and the narrative, wrapped whole; the window of
// them the panel has room for.
TextPanel lesson_panel(const ViewState& state, const PixelRect& area, double px,
                       const SizedMeasure& measure) {
  TextPanel panel;
  const LessonPanel& lesson = *state.lesson;
  const walk::StateKind kind = state.frame().state;
  const std::string& narrative = lesson.narrative(kind);
  const std::string& equation = lesson.equation(kind);
  if (narrative.empty() && equation.empty()) return panel;
  panel.margin = 0.6 * px;
  const double outer = panel.margin;  // the panel stands off the area's edges by this
  const double scrollbar = 0.6 * px;
  const double text_width = area.width - 2 * outer - 2 * panel.margin - scrollbar;
  const auto wrap = [&](const std::string& text, double size, double width) {
    return wrap_words(text, width, [&](std::string_view t) { return measure(t, size); });
  };
  const double title_px = 0.8 * px;
  // The title wrapped whole; the scroll status goes right of its last line, or on a line of
  // its own when that line has no room for it.
  add_lines(panel.pinned, wrap(lesson.title(), title_px, text_width), title_px, colours::kTextDim);
  std::vector<PanelLine> all;
  add_lines(all, wrap(equation, px, text_width), px, colours::kHeading);
  add_lines(all, wrap(narrative, px, text_width), px, colours::kText);
  const double line = px * kLineSpacing;
  const double pinned_height = double(panel.pinned.size()) * title_px * kLineSpacing;
  const double room = area.height - 2 * outer - 2 * panel.margin - pinned_height;
  const int fits = std::max(1, static_cast<int>(std::floor(room / line)));
  const bool here = state.lesson_scroll.span == span_of(state.timeline(), state.player.frame());
  panel.scroll =
      scroll_window(static_cast<int>(all.size()), fits, here ? state.lesson_scroll.offset : 0);
  panel.lines.assign(all.begin() + panel.scroll.first,
                     all.begin() + panel.scroll.first + panel.scroll.shown);
  panel.status = scroll_status(panel.scroll);
  if (!panel.status.empty()) {
    const double beside =
        panel.pinned.empty() ? text_width : measure(panel.pinned.back().text, title_px);
    if (beside + px + measure(panel.status, title_px) > text_width) {
      // One more pinned line: fewer scrolled lines fit.
      panel.pinned.push_back({"", title_px, colours::kTextDim});
      const int fewer =
          std::max(1, static_cast<int>(std::floor((room - title_px * kLineSpacing) / line)));
      panel.scroll =
          scroll_window(static_cast<int>(all.size()), fewer, here ? state.lesson_scroll.offset : 0);
      panel.lines.assign(all.begin() + panel.scroll.first,
                         all.begin() + panel.scroll.first + panel.scroll.shown);
      panel.status = scroll_status(panel.scroll);
    }
  }
  const double pinned_now = double(panel.pinned.size()) * title_px * kLineSpacing;
  const double height = pinned_now + panel.scroll.shown * line + 2 * panel.margin;
  panel.rect = {area.x + outer, area.bottom() - outer - height, area.width - 2 * outer, height};
  return panel;
}

ParamPanelLayout param_panel(const ViewState& state, double right, double top, double bottom,
                             double px, const SizedMeasure& measure) {
  ParamPanelLayout panel;
  if (!state.params.open) return panel;
  panel.px = 0.8 * px;
  panel.margin = 0.5 * px;
  panel.row_height = panel.px * kLineSpacing;
  const double column = measure("M", panel.px);
  panel.button_width = 2 * column;
  const double width = kParamColumns * column + 2 * panel.button_width + 3 * panel.margin;
  panel.rect = {right - width, top, width, std::max(0.0, bottom - top)};
  // A heading row, then as many parameter rows as fit, around the selected one.
  const int fits =
      std::max(1, static_cast<int>((panel.rect.height - 2 * panel.margin) / panel.row_height) - 1);
  const int count = state.params.count();
  panel.rows = scroll_window(count, fits, state.params.selected - fits / 2);
  panel.first_row_y = top + panel.margin + panel.row_height;
  panel.plus_x = panel.rect.x + width - panel.margin - panel.button_width;
  panel.minus_x = panel.plus_x - panel.margin / 2 - panel.button_width;
  return panel;
}

}  // namespace

double font_px(int window_height) {
  return std::max(14.0, window_height / 29.0);
}

Layout layout_for(const ViewState& state, int width, int height, const SizedMeasure& measure) {
  Layout layout;
  const double px = font_px(height);
  layout.px = px;
  const double hud_width = state.flat ? 0.0 : std::round(kHudShare * width);
  layout.hud = {0, 0, hud_width, double(height)};
  layout.scene = {hud_width, 0, width - hud_width, double(height)};
  const PixelRect& scene = layout.scene;
  const int count = state.compare ? 2 : 1;

  // The notice band: every line of the notice (at least one line is always kept free, so
  // a short notice moves nothing), then the seed | exact titles. The views start under it.
  double band = 0;
  double kept_band = 0;  // the band with its one line always kept
  if (!state.flat) {
    TextPanel& notice = layout.notice;
    const double notice_px = 0.9 * px;
    notice.margin = 0.5 * px;
    const double text_width = scene.width - 4 * notice.margin;
    std::vector<std::string> lines = wrap_words(
        state.notice, text_width, [&](std::string_view t) { return measure(t, notice_px); });
    add_lines(notice.lines, lines, notice_px, colours::kNotice);
    notice.scroll =
        scroll_window(static_cast<int>(lines.size()), static_cast<int>(lines.size()), 0);
    const int rows = std::max<int>(1, static_cast<int>(lines.size()));
    const double notice_height = rows * notice_px * kLineSpacing + 2 * notice.margin;
    notice.rect = {scene.x + notice.margin, notice.margin, scene.width - 2 * notice.margin,
                   lines.empty() ? 0.0 : notice_height};
    band = notice.margin + notice_height;
    kept_band = notice.margin + notice_px * kLineSpacing + 2 * notice.margin;
    layout.title_px = 0.75 * px;
    layout.title_y = band;
  }

  // Under the views: the lesson's panel at the bottom of the scene, so it never hides the
  // feet, and the angle plot above it; together they leave the views kMinViewShare.
  double lesson_share = state.lesson && !state.flat ? kNarrativeShare : 0.0;
  double plot_share = state.plot && !state.flat ? kPlotShare : 0.0;
  const double under_room = std::max(0.0, 1 - kMinViewShare - kept_band / height);
  if (lesson_share + plot_share > under_room) {
    if (plot_share > 0) plot_share = std::max(kMinPlotShare, under_room - lesson_share);
    lesson_share = std::max(0.0, std::min(lesson_share, under_room - plot_share));
  }
  const int narrative_height = static_cast<int>(lesson_share * height);
  layout.lesson_area = {scene.x, double(height - narrative_height), scene.width,
                        double(narrative_height)};
  if (narrative_height > 0) layout.lesson = lesson_panel(state, layout.lesson_area, px, measure);

  // The angle plot sits under the views, above the lesson: it never covers the figure,
  // the views shrink instead (and the camera frames the walk in what is left).
  const int plot_height = static_cast<int>(plot_share * height);
  const int under = narrative_height + plot_height;

  // The parameter panel stands right of the views, from the band down to the lesson.
  layout.params = param_panel(state, scene.x + scene.width, band, height - under, px, measure);
  const double views_width = scene.width - layout.params.rect.width;
  if (plot_height > 0) {
    // The scene's whole width: the parameter panel ends above the plot (squeezed beside it,
    // the plot was 140 px wide at 640x480 and its legend ran into the HUD).
    const double margin = 0.3 * px;
    layout.plot_rect = {scene.x + margin, double(height - under) + margin, scene.width - 2 * margin,
                        double(plot_height) - 2 * margin};
    const PixelRect& r = layout.plot_rect;
    layout.plot = angle_plot(state.timeline(), state.player.frame(), r.x, r.y, r.width, r.height,
                             marks_px(px), measure);
  }

  // The seed | exact titles: one line where it fits, else the name over the residual, in a
  // smaller font where even those do not fit (wrapped to a narrow view, they broke inside
  // words into a column of syllables that pushed the figure out of the view).
  std::vector<std::vector<std::string>> titles(static_cast<size_t>(count));
  std::vector<double> title_sizes(static_cast<size_t>(count), layout.title_px);
  double title_height = 0;
  if (state.compare && !state.flat) {
    for (int i = 0; i < count; ++i) {
      const walk::IkMode mode = i == 0 ? walk::IkMode::Seed : walk::IkMode::Exact;
      const walk::Frame& f = state.session.frame_at(mode, state.player.frame());
      const std::string name = compare_title(mode, state.session.spec().gait);
      const std::string residual = fmt::format("residual {:.1e} m", f.ik.residual);
      const double room = std::max(1.0, views_width / count - 2 * px);
      std::vector<std::string>& lines = titles[static_cast<size_t>(i)];
      double& size = title_sizes[static_cast<size_t>(i)];
      lines = {name + "   " + residual};
      if (measure(lines.front(), size) > room) lines = {name, residual};
      double widest = 0;
      for (const std::string& line : lines) widest = std::max(widest, measure(line, size));
      if (widest > room) size *= room / widest;
      title_height = std::max(title_height, double(lines.size()) * size * kLineSpacing + 0.5 * px);
    }
    band += title_height;
  }
  const int top = static_cast<int>(std::ceil(band));
  const int view_height = std::max(1, height - under - top);
  const bool marks = state.camera.mode == ViewMode::Side && !state.flat;
  const double ground_room = marks ? kGroundMarks * marks_px(px) / view_height : 0.0;
  for (int i = 0; i < count; ++i) {
    const int x0 = static_cast<int>(hud_width + views_width * i / count);
    const int x1 = static_cast<int>(hud_width + views_width * (i + 1) / count);
    const walk::IkMode mode = !state.compare ? state.session.spec().ik
                              : i == 0       ? walk::IkMode::Seed
                                             : walk::IkMode::Exact;
    layout.views.push_back({{x0, under, x1 - x0, view_height},
                            {double(x0), double(top), double(x1 - x0), double(view_height)},
                            mode,
                            std::move(titles[static_cast<size_t>(i)]),
                            title_sizes[static_cast<size_t>(i)],
                            ground_room});
  }
  return layout;
}

SceneBox camera_box(const ViewState& state) {
  const Session& session = state.session;
  SceneBox box = session.scene_box();
  const double follow = session.follow_width();
  const double whole = box.max.x() - box.min.x();
  if (whole <= follow) return box;
  // Centred on the hips, but never past the walk's ends.
  const double hip = walk::at(state.frame().joints, walk::Joint::Hip).x();
  const double half = 0.5 * follow;
  const double centre = std::clamp(hip, box.min.x() + half, box.max.x() - half);
  box.min.x() = centre - half;
  box.max.x() = centre + half;
  return box;
}

ViewMatrices matrices_of(const ViewState& state, const SceneView& view) {
  return view_matrices(state.camera, camera_box(state),
                       double(view.viewport.width) / view.viewport.height, view.ground_room);
}

std::vector<std::pair<std::string, glm::dvec2>> joint_pixels(const ViewState& state,
                                                             const Layout& layout, int height) {
  return joint_pixels_at(state, layout, height, state.player.frame());
}

std::vector<std::pair<std::string, glm::dvec2>> joint_pixels_at(const ViewState& state,
                                                                const Layout& layout, int height,
                                                                size_t index) {
  const SceneView& view = layout.views.front();
  const ViewMatrices m = matrices_of(state, view);
  const walk::Frame& frame = state.session.frame_at(view.mode, index);
  std::vector<std::pair<std::string, glm::dvec2>> joints;
  for (int j = 0; j < walk::kJointCount; ++j) {
    const auto joint = static_cast<walk::Joint>(j);
    joints.emplace_back(std::string(walk::joint_name(joint)),
                        project_to_pixel(m, view.viewport, height, walk::at(frame.joints, joint)));
  }
  return joints;
}

int lesson_scroll_limit(const Layout& layout) {
  return layout.lesson.scroll.last_offset();
}

std::optional<ParamClick> param_click(const Layout& layout, double x, double y) {
  const ParamPanelLayout& panel = layout.params;
  if (panel.rect.width <= 0 || !panel.rect.contains(x, y) || y < panel.first_row_y) {
    return std::nullopt;
  }
  const int row = static_cast<int>((y - panel.first_row_y) / panel.row_height);
  if (row >= panel.rows.shown) return std::nullopt;
  const int index = panel.rows.first + row;
  if (x >= panel.plus_x) return ParamClick{index, +1};
  if (x >= panel.minus_x) return ParamClick{index, -1};
  return ParamClick{index, 0};
}

}  // namespace preview
