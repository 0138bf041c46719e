#include "preview/screen_layout.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "preview/hud_text.h"
#include "preview/keys.h"
#include "preview/player.h"
#include "solver/model/pose.h"
#include "solver/model/shapes.h"

namespace preview {

namespace {

constexpr double kHudShare = 0.34;        // of the window's width
constexpr double kNarrativeShare = 0.36;  // of the window's height, when a lesson is loaded
// The parameter panel's text after the values' column: a value and its unit
// ("9.81 m/s²", "25 frames").
constexpr int kParamValueColumns = 10;
constexpr double kPlotShare = 0.34;  // of the window's height, when the plot is shown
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

// The same, where the view is too narrow for the words.
const char* short_compare_title(walk::IkMode mode, walk::Gait gait) {
  if (gait == walk::Gait::Natural) return mode == walk::IkMode::Seed ? "seed's walk" : "natural";
  return mode == walk::IkMode::Seed ? "seed IK" : "exact IK";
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

// The lesson's text for the current state, wrapped to a panel of this width: its title
// (pinned at the top, with the scroll status beside its last line or on a line of its own)
// and the equation and narrative under it.
struct LessonText {
  std::vector<PanelLine> pinned, all;
  double title_px = 0, margin = 0, outer = 0, text_width = 0;
  bool status_own_line = false;  // when the text scrolls, the status needs a line of its own
  double height_for(int lines, double px) const {
    const double pinned_lines = double(pinned.size()) + (status_own_line ? 1 : 0);
    return pinned_lines * title_px * kLineSpacing + lines * px * kLineSpacing + 2 * margin +
           2 * outer;
  }
};

LessonText lesson_text(const ViewState& state, double width, double px,
                       const SizedMeasure& measure) {
  LessonText text;
  const LessonPanel& lesson = *state.lesson;
  const walk::StateKind kind = state.frame().state;
  const std::string& narrative = lesson.narrative(kind);
  const std::string& equation = lesson.equation(kind);
  if (narrative.empty() && equation.empty()) return text;
  text.margin = 0.6 * px;
  text.outer = text.margin;  // the panel stands off the area's edges by this
  const double scrollbar = 0.6 * px;
  text.text_width = width - 2 * text.outer - 2 * text.margin - scrollbar;
  const auto wrap = [&](const std::string& words, double size) {
    return wrap_words(words, text.text_width, [&](std::string_view t) { return measure(t, size); });
  };
  text.title_px = 0.8 * px;
  add_lines(text.pinned, wrap(lesson.title(), text.title_px), text.title_px, colours::kTextDim);
  add_lines(text.all, wrap(equation, px), px, colours::kHeading);
  add_lines(text.all, wrap(narrative, px), px, colours::kText);
  // The widest status beside the title's last line: both arrows, the text's digits
  // ("lines 24–24 of 25 · PgUp ↑ · PgDn ↓").
  const int total = static_cast<int>(text.all.size());
  const ScrollWindow middle{std::max(1, total - 1), 1, total + 1};
  const std::string widest = scroll_status(middle);
  const double beside =
      text.pinned.empty() ? text.text_width : measure(text.pinned.back().text, text.title_px);
  text.status_own_line = beside + px + measure(widest, text.title_px) > text.text_width;
  return text;
}

// The panel's height with its title and kMinLessonLines lines (0: nothing to show).
double lesson_min_height(const ViewState& state, double width, double px,
                         const SizedMeasure& measure) {
  const LessonText text = lesson_text(state, width, px, measure);
  if (text.all.empty()) return 0;
  // Whole pixels: the area is cut to them.
  return std::ceil(
      text.height_for(std::min<int>(kMinLessonLines, static_cast<int>(text.all.size())), px));
}

// The window of the lesson's lines the area has room for, at the bottom of the area and
// never above its top (the layout gives the area at least lesson_min_height).
TextPanel lesson_panel(const ViewState& state, const PixelRect& area, double px,
                       const SizedMeasure& measure) {
  TextPanel panel;
  LessonText text = lesson_text(state, area.width, px, measure);
  if (text.all.empty()) return panel;
  panel.margin = text.margin;
  panel.pinned = std::move(text.pinned);
  const double line = px * kLineSpacing;
  const int total = static_cast<int>(text.all.size());
  const bool here = state.lesson_scroll.span == span_of(state.timeline(), state.player.frame());
  const int offset = here ? state.lesson_scroll.offset : 0;
  const double pinned_height = double(panel.pinned.size()) * text.title_px * kLineSpacing;
  const double room = area.height - 2 * text.outer - 2 * panel.margin - pinned_height;
  const int fits = std::max(1, static_cast<int>(std::floor(room / line)));
  panel.scroll = scroll_window(total, fits, offset);
  panel.status = scroll_status(panel.scroll);
  const double beside =
      panel.pinned.empty() ? text.text_width : measure(panel.pinned.back().text, text.title_px);
  if (!panel.status.empty() &&
      beside + px + measure(panel.status, text.title_px) > text.text_width) {
    // The status on a line of its own: one line fewer for the text.
    panel.pinned.push_back({"", text.title_px, colours::kTextDim});
    const int fewer =
        std::max(1, static_cast<int>(std::floor((room - text.title_px * kLineSpacing) / line)));
    panel.scroll = scroll_window(total, fewer, offset);
    panel.status = scroll_status(panel.scroll);
  }
  panel.lines.assign(text.all.begin() + panel.scroll.first,
                     text.all.begin() + panel.scroll.first + panel.scroll.shown);
  const double pinned_now = double(panel.pinned.size()) * text.title_px * kLineSpacing;
  const double height = pinned_now + panel.scroll.shown * line + 2 * panel.margin;
  panel.rect = {area.x + text.outer, area.bottom() - text.outer - height,
                area.width - 2 * text.outer, height};
  return panel;
}

// The parameter panel's width: its rows' columns of its font and the two buttons.
double param_panel_width(double px, const SizedMeasure& measure) {
  const double panel_px = kParamPanelFontShare * px, column = measure("M", panel_px);
  return (param_value_column() + kParamValueColumns) * column + 4 * column + 1.5 * px;
}

// The size the panel is laid out at: the window's, unless its rows would take more than
// kMaxParamPanelShare of the width (a portrait window: 600x800 left the views 145 px, under
// kMinViewWidth, and cut their titles); then smaller, down to a body font of kMinHudPx.
double param_panel_base_px(double px, int window_width, const SizedMeasure& measure) {
  const double most = kMaxParamPanelShare * window_width, wide = param_panel_width(px, measure);
  if (wide <= most) return px;
  // The width grows with the font: two tries land on the share within a pixel.
  double fitted = px * most / wide;
  fitted *= most / param_panel_width(fitted, measure);
  return std::min(px, std::max(fitted, kMinHudPx / kParamPanelFontShare));
}

ParamPanelLayout param_panel(const ViewState& state, const PixelRect& rect, double px,
                             const SizedMeasure& measure) {
  ParamPanelLayout panel;
  if (!state.params.open) return panel;
  panel.px = kParamPanelFontShare * px;
  panel.margin = 0.5 * px;
  panel.row_height = panel.px * kLineSpacing;
  const double column = measure("M", panel.px);
  panel.button_width = 2 * column;
  panel.rect = {rect.x, rect.y, rect.width, std::max(0.0, rect.height)};
  // A heading row, then as many parameter rows as fit, around the selected one.
  const int fits =
      std::max(1, static_cast<int>((panel.rect.height - 2 * panel.margin) / panel.row_height) - 1);
  const int count = state.params.count();
  panel.rows = scroll_window(count, fits, state.params.selected - fits / 2);
  panel.first_row_y = rect.y + panel.margin + panel.row_height;
  panel.plus_x = panel.rect.x + rect.width - panel.margin - panel.button_width;
  panel.minus_x = panel.plus_x - panel.margin / 2 - panel.button_width;
  return panel;
}

// The HUD's essentials (hud_strip_lines) at the bottom of its column, in the parameter
// panel's font, each line wrapped whole to the column.
TextPanel hud_strip(const ViewState& state, const PixelRect& column, double px,
                    const SizedMeasure& measure) {
  TextPanel strip;
  const double size = 0.8 * px;
  strip.margin = 0.5 * px;
  const double room = column.width - 2 * strip.margin;
  for (const HudLine& line : hud_strip_lines(state.frame())) {
    add_lines(strip.lines,
              wrap_words(line.text, room, [&](std::string_view t) { return measure(t, size); }),
              size, line.style == LineStyle::Heading ? colours::kHeading : colours::kText);
  }
  const int count = static_cast<int>(strip.lines.size());
  strip.scroll = scroll_window(count, count, 0);
  const double height = count * size * kLineSpacing + 2 * strip.margin;
  strip.rect = {column.x, column.bottom() - height, column.width, height};
  return strip;
}

// The seed | exact titles of a view this wide: one line where it fits, else the name over
// the residual, else a shorter name, in a smaller font (down to marks_px) where even those
// do not fit (wrapped to a narrow view, they broke inside words into a column of syllables
// that pushed the figure out of the view; shrunk to fit a 70 px view, they were 4 px tall).
std::vector<std::string> compare_title_lines(const ViewState& state, walk::IkMode mode, double room,
                                             double& size, double min_size,
                                             const SizedMeasure& measure) {
  const walk::Frame& f = state.session.frame_at(mode, state.player.frame());
  const walk::Gait gait = state.session.spec().gait;
  const std::string name = compare_title(mode, gait);
  const std::string residual = fmt::format("residual {:.1e} m", f.ik.residual);
  const auto widest = [&](const std::vector<std::string>& lines) {
    double w = 0;
    for (const std::string& line : lines) w = std::max(w, measure(line, size));
    return w;
  };
  std::vector<std::string> lines = {name + "   " + residual};
  if (widest(lines) > room) lines = {name, residual};
  if (widest(lines) > room) lines = {short_compare_title(mode, gait), residual};
  const double w = widest(lines);
  if (w > room) size = std::max(min_size, size * room / w);
  return lines;
}

}  // namespace

double font_px(int window_width, int window_height) {
  return std::max(14.0, std::min(window_width, window_height) / 29.0);
}

Layout layout_for(const ViewState& state, int width, int height, const SizedMeasure& measure) {
  Layout layout;
  const double px = font_px(width, height);
  layout.px = px;
  double hud_width = state.flat ? 0.0 : std::round(kHudShare * width);
  if (!state.flat) {
    const double readable =
        std::ceil(measure(std::string(kHudColumns, 'M'), kMinHudPx) + 1.2 * kMinHudPx);
    hud_width = std::max(hud_width, std::min(readable, width - 2 * kMinViewWidth));
  }

  // Across: the HUD, the views, the parameter panel right of them. Where the panel would
  // leave the views narrower than kMinViewWidth (two of them, with b), it opens over the
  // HUD's column instead, widening it to the panel's width (the HUD is hidden while it is
  // open: the panel shows every parameter, the notice what changed).
  const bool panel_open = state.params.open && !state.flat;
  const double panel_base = panel_open ? param_panel_base_px(px, width, measure) : px;
  const double panel_width = panel_open ? param_panel_width(panel_base, measure) : 0.0;
  int count = state.compare ? 2 : 1;
  const double beside = width - hud_width - panel_width;
  const bool over_hud = panel_open && beside / count < kMinViewWidth &&
                        width - std::max(hud_width, panel_width) > beside;
  if (over_hud) hud_width = std::max(hud_width, std::round(panel_width));
  layout.hud = {0, 0, hud_width, double(height)};
  layout.scene = {hud_width, 0, width - hud_width, double(height)};
  const PixelRect& scene = layout.scene;
  const double views_width = scene.width - (panel_open && !over_hud ? panel_width : 0.0);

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
  // feet, and the angle plot above it; together they leave the views kMinViewShare. The
  // plot gives way first, down to kMinPlotShare, then the lesson, down to its title and
  // kMinLessonLines lines; then the plot again, and where it cannot keep kMinPlotHeight it
  // is not drawn (the lesson's one-line minimum ran onto the plot).
  const bool lesson_on = state.lesson && !state.flat;
  const bool plot_on = state.plot && !state.flat;
  const double lesson_min = lesson_on ? lesson_min_height(state, scene.width, px, measure) : 0.0;
  double lesson_height = lesson_on ? kNarrativeShare * height : 0.0;
  double plot_height = plot_on ? kPlotShare * height : 0.0;
  // A long notice (a refusal is six lines at 640x480) takes its room from under the views
  // while it shows, never from the views below kMinViewHeight (it squeezed them to 10 px).
  const double titles_most =
      state.compare && !state.flat ? 2 * layout.title_px * kLineSpacing + 0.5 * px : 0.0;
  const double under_room = std::max(0.0, std::min((1 - kMinViewShare) * height - kept_band,
                                                   height - band - titles_most - kMinViewHeight));
  if (lesson_height + plot_height > under_room) {
    if (plot_on) plot_height = std::max(kMinPlotShare * height, under_room - lesson_height);
    lesson_height = std::max(0.0, std::min(lesson_height, under_room - plot_height));
    if (lesson_on && lesson_height < lesson_min) {
      lesson_height = std::min(lesson_min, under_room);
      plot_height = under_room - lesson_height;
      if (plot_height < kMinPlotHeight) plot_height = 0;
    }
  }
  const int narrative_height = static_cast<int>(std::floor(lesson_height));
  layout.lesson_area = {scene.x, double(height - narrative_height), scene.width,
                        double(narrative_height)};
  if (narrative_height > 0) layout.lesson = lesson_panel(state, layout.lesson_area, px, measure);

  // The angle plot sits under the views, above the lesson: it never covers the figure,
  // the views shrink instead (and the camera frames the walk in what is left).
  const int plot_px = static_cast<int>(std::floor(plot_height));
  const int under = narrative_height + plot_px;
  if (plot_px > 0) {
    // The scene's whole width: the parameter panel ends above the plot (squeezed beside it,
    // the plot was 140 px wide at 640x480 and its legend ran into the HUD).
    const double margin = 0.3 * px;
    layout.plot_rect = {scene.x + margin, double(height - under) + margin, scene.width - 2 * margin,
                        double(plot_px) - 2 * margin};
    const PixelRect& r = layout.plot_rect;
    layout.plot = angle_plot(state.timeline(), state.player.frame(), r.x, r.y, r.width, r.height,
                             marks_px(px), measure);
  }

  // The parameter panel: right of the views from the band down to the plot, or over the
  // HUD's column from the top of the window to its bottom.
  if (panel_open) {
    // Over the HUD's column, the HUD's essentials stay in a strip at its bottom.
    if (over_hud) layout.hud_strip = hud_strip(state, layout.hud, px, measure);
    const double strip = layout.hud_strip.rect.height;
    const PixelRect rect = over_hud ? PixelRect{0, 0, hud_width, double(height) - strip}
                                    : PixelRect{scene.x + scene.width - panel_width, band,
                                                panel_width, double(height - under) - band};
    layout.params = param_panel(state, rect, panel_base, measure);
    layout.params.over_hud = over_hud;
  }

  // Two views side by side where each keeps kMinViewWidth and its title's residual line at
  // the least title size (a tall window's font did not fit it in 180 px), else stacked
  // where each keeps kMinViewHeight, else the walk asked for alone (the band says why).
  const double titles_room = std::max(0.0, double(height - under) - std::ceil(band));
  const double side_least =
      std::max(kMinViewWidth, measure("residual 0.0e+00 m", marks_px(px)) + 2 * px);
  if (count == 2 && !state.flat && views_width / 2 < side_least) {
    const double title_line = layout.title_px * kLineSpacing + 0.5 * px;
    if ((titles_room - 2 * title_line) / 2 >= kMinViewHeight) {
      layout.stacked = true;
    } else {
      count = 1;
      layout.compare_dropped = true;
    }
  }
  const auto mode_of = [&](int i) {
    if (count == 1) return state.session.spec().ik;
    return i == 0 ? walk::IkMode::Seed : walk::IkMode::Exact;
  };
  // The titles: in the band over side-by-side views, over each view when stacked.
  std::vector<std::vector<std::string>> titles(static_cast<size_t>(count));
  std::vector<double> title_sizes(static_cast<size_t>(count), layout.title_px);
  double title_height = 0;
  if (state.compare && !state.flat) {
    const double view_width = layout.stacked ? views_width : views_width / count;
    for (int i = 0; i < count; ++i) {
      const double room = std::max(1.0, view_width - 2 * px);
      double& size = title_sizes[static_cast<size_t>(i)];
      std::vector<std::string>& lines = titles[static_cast<size_t>(i)];
      if (layout.compare_dropped) {
        lines = {"b: too narrow for seed | exact"};
        const double w = measure(lines.front(), size);
        if (w > room) size *= room / w;
      } else {
        lines = compare_title_lines(state, mode_of(i), room, size, marks_px(px), measure);
      }
      title_height = std::max(title_height, double(lines.size()) * size * kLineSpacing + 0.5 * px);
    }
    if (!layout.stacked) band += title_height;
  }
  const int top = static_cast<int>(std::ceil(band));
  const int all_height = std::max(1, height - under - top);
  const bool marks = state.camera.mode == ViewMode::Side && !state.flat;
  for (int i = 0; i < count; ++i) {
    int x0 = static_cast<int>(hud_width + views_width * i / count);
    int x1 = static_cast<int>(hud_width + views_width * (i + 1) / count);
    int y0 = top, y1 = top + all_height;  // top-left origin
    if (layout.stacked) {
      x0 = static_cast<int>(hud_width);
      x1 = static_cast<int>(hud_width + views_width);
      const int title = static_cast<int>(std::ceil(title_height));
      y0 = top + all_height * i / 2 + title;
      y1 = top + all_height * (i + 1) / 2;
    }
    const int view_height = std::max(1, y1 - y0);
    const double ground_room = marks ? kGroundMarks * marks_px(px) / view_height : 0.0;
    const double title_y = layout.stacked ? top + all_height * i / 2 : layout.title_y;
    const double label_px = std::clamp(view_height / 16.0, marks_px(px), 0.8 * px);
    layout.label_px = i == 0 ? label_px : std::min(layout.label_px, label_px);
    layout.views.push_back({{x0, height - y1, x1 - x0, view_height},
                            {double(x0), double(y0), double(x1 - x0), double(view_height)},
                            mode_of(i),
                            std::move(titles[static_cast<size_t>(i)]),
                            title_sizes[static_cast<size_t>(i)],
                            title_y,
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

std::vector<PlacedLabel> view_labels(const ViewState& state, const SceneView& view,
                                     const Layout& layout, int height,
                                     const SizedMeasure& measure) {
  // The front view sees the swing leg's plane, where α and the target are, edge on: its fan
  // is a line, its target inside the body, and their labels, with nowhere clear of the
  // figure near them, hung on leaders across it.
  if (state.camera.mode == ViewMode::Front) return {};
  const walk::Timeline& timeline = state.session.timeline(view.mode);
  const walk::Frame& frame = state.session.frame_at(view.mode, state.player.frame());
  const ViewMatrices m = matrices_of(state, view);
  const auto to_pixel = [&](const walk::Vec3& p) {
    return project_to_pixel(m, view.viewport, height, p);
  };
  std::vector<std::pair<SceneLabel, glm::dvec2>> labels;
  for (SceneLabel& label : overlay_labels(timeline, frame)) {
    const glm::dvec2 at = to_pixel(label.at);
    labels.emplace_back(std::move(label), at);
  }
  // Inside the view; in the side view above the ground line, over the footprints and ruler.
  const walk::Shapes shapes = walk::make_shapes(timeline.spec.figure, timeline.spec.params, frame);
  const PixelRect& r = view.area;
  const double ground =
      state.camera.mode == ViewMode::Side
          ? std::min(r.bottom(), to_pixel(walk::Vec3(walk::at(frame.joints, walk::Joint::Hip).x(),
                                                     shapes.ground.height, 0))
                                     .y)
          : r.bottom();
  // The labels keep off the figure and off the target's square (α's covered it at 640x480).
  std::vector<PixelCapsule> keep_off = figure_on_screen(shapes, to_pixel);
  for (const auto& [label, at] : labels) {
    if (label.text == "target") keep_off.push_back({at, at, 0.5 * std::sqrt(2.0) * kTargetPointPx});
  }
  return place_labels(labels, layout.label_px, measure, keep_off,
                      {r.x, r.y, r.x + r.width, ground, r.height / 2});
}

int lesson_scroll_limit(const Layout& layout) {
  return layout.lesson.scroll.last_offset();
}

HelpLayout help_layout(int width, int height, const SizedMeasure& measure) {
  const std::vector<KeyBinding>& rows = key_bindings();
  const int count = static_cast<int>(rows.size());
  const int per_column = (count + 1) / 2;
  const double m = measure("M", 1);     // one column of the monospaced font at 1 px
  constexpr double kLabelColumns = 10;  // "PgUp PgDn" and a space
  const auto wrapped = [&](const KeyBinding& row, double columns) {
    return wrap_words(row.help, columns * m, [&](std::string_view t) { return measure(t, 1); });
  };
  // Every wrap width from 24 columns to the longest text's: the one whose font is largest.
  double longest = 24;
  for (const KeyBinding& row : rows) longest = std::max(longest, measure(row.help, 1) / m);
  double best_px = 0, best_columns = longest;
  for (double columns = 24; columns <= std::ceil(longest); ++columns) {
    int tallest = 0;
    for (int c = 0; c < 2; ++c) {
      int lines = 0;
      for (int i = c * per_column; i < std::min((c + 1) * per_column, count); ++i) {
        lines += static_cast<int>(wrapped(rows[static_cast<size_t>(i)], columns).size());
      }
      tallest = std::max(tallest, lines);
    }
    // Two widths of "M" to spare: with one, the longest text ran up to the next column's key.
    const double across = (2 * (kLabelColumns + columns + 2) + 2) * m;
    const double px =
        std::min({font_px(width, height) * 0.92, 0.8 * height / ((tallest + 2) * kLineSpacing),
                  0.96 * width / across});
    if (px >= best_px) {
      best_px = px;
      best_columns = columns;
    }
  }
  HelpLayout help;
  help.px = best_px;
  const double px = best_px, line = px * kLineSpacing;
  const double column_width = (kLabelColumns + best_columns + 2) * m * px;
  std::vector<std::vector<std::string>> texts;
  int tallest = 0;
  for (int c = 0; c < 2; ++c) {
    int lines = 0;
    for (int i = c * per_column; i < std::min((c + 1) * per_column, count); ++i) {
      texts.push_back(wrapped(rows[static_cast<size_t>(i)], best_columns));
      lines += static_cast<int>(texts.back().size());
    }
    tallest = std::max(tallest, lines);
  }
  const double panel_height = (tallest + 2) * line;
  help.panel = {(width - 2 * column_width - 2 * px) / 2, (height - panel_height) / 2,
                2 * column_width + 2 * px, panel_height};
  help.lines.push_back(
      {help.panel.x + px, help.panel.y + px * 1.1, "keys (h or Esc closes)", true});
  double y = 0;
  for (int i = 0; i < count; ++i) {
    if (i % per_column == 0) y = help.panel.y + 2 * line;
    const double x = help.panel.x + px + (i / per_column) * column_width;
    help.lines.push_back({x, y, std::string(rows[static_cast<size_t>(i)].label), true});
    for (const std::string& text : texts[static_cast<size_t>(i)]) {
      help.lines.push_back({x + kLabelColumns * m * px, y, text, false});
      y += line;
    }
  }
  return help;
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
