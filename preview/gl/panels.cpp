#include "preview/gl/panels.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "preview/gl/drawing_gl.h"
#include "preview/keys.h"
#include "preview/param_panel.h"

namespace preview {

namespace {

double style_scale(LineStyle style) {
  switch (style) {
    case LineStyle::Title:
      return 1.1;
    case LineStyle::Heading:
      return 1.35;
    case LineStyle::Body:
      return 1.0;
    case LineStyle::Dim:
      return 0.86;
  }
  return 1.0;
}

const Rgb& style_colour(LineStyle style) {
  switch (style) {
    case LineStyle::Title:
      return colours::kText;
    case LineStyle::Heading:
      return colours::kHeading;
    case LineStyle::Body:
      return colours::kText;
    case LineStyle::Dim:
      return colours::kTextDim;
  }
  return colours::kText;
}
}  // namespace

void draw_panel(const PixelRect& r, float opacity) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.02f, 0.03f, 0.05f, opacity);
  fill_rect(r.x, r.y, r.width, r.height);
}

// The HUD's font size follows the panel, never its text: sized so that kHudColumns
// (screen_layout.h) of the monospace font fit the panel's width (the HUD's longest lines are ~33
// characters), it stays put while a key changes what the lines say (F7 made "quadratic" "pendulum"
// and every line jumped in size). A line longer than that is drawn smaller on its own.

void draw_hud(const TextRenderer& text, const std::vector<HudLine>& lines, const PixelRect& rect,
              double px) {
  draw_panel(rect, 0.85f);
  const double budget = text.width(std::string(kHudColumns, 'M'), px);
  const double fits = rect.width - 1.2 * px;  // the margins, 0.6 px each side
  if (budget > fits) px *= fits / budget;
  const double margin = 0.6 * px;
  double y = rect.y + margin;
  for (const HudLine& line : lines) {
    double size = px * style_scale(line.style);
    y += size * kLineSpacing;
    const double width = text.width(line.text, size);
    const double room = rect.width - 2 * margin;
    const double own = width > room ? size * room / width : size;
    text.draw(rect.x + margin, y - 0.3 * size, line.text, own, style_colour(line.style));
  }
}

void draw_text_panel(const TextRenderer& text, const TextPanel& panel) {
  if (panel.rect.height <= 0 || (panel.lines.empty() && panel.pinned.empty())) return;
  const PixelRect& r = panel.rect;
  draw_panel(r, 0.85f);
  double y = r.y + panel.margin;
  for (const auto* lines : {&panel.pinned, &panel.lines}) {
    for (const PanelLine& line : *lines) {
      y += line.px * kLineSpacing;
      text.draw(r.x + panel.margin, y - 0.3 * line.px, line.text, line.px, line.colour);
    }
  }
  const ScrollWindow& scroll = panel.scroll;
  if (!scroll.more_above() && !scroll.more_below()) return;
  double pinned = 0;
  for (const PanelLine& line : panel.pinned) pinned += line.px * kLineSpacing;
  if (!panel.status.empty() && !panel.pinned.empty()) {  // right of the last pinned line
    const double size = panel.pinned.back().px;
    text.draw(r.x + r.width - panel.margin - 0.8 * size - text.width(panel.status, size),
              r.y + panel.margin + pinned - 0.3 * size, panel.status, size, colours::kHeading);
  }
  // The scroll bar beside the scrolled lines: the track is all the text, the thumb the part
  // shown.
  const double px = panel.lines.empty() ? panel.pinned.front().px : panel.lines.front().px;
  const double track_x = r.x + r.width - 0.5 * px, track_w = 0.25 * px;
  const double track_y = r.y + panel.margin + pinned + 0.2 * px;
  const double track_h = r.y + r.height - panel.margin - track_y;
  draw_panel({track_x, track_y, track_w, track_h}, 0.9f);
  glColor4f(colours::kTextDim[0], colours::kTextDim[1], colours::kTextDim[2], 0.9f);
  const double top = track_y + track_h * scroll.first / scroll.total;
  const double height = std::max(0.5 * px, track_h * scroll.shown / scroll.total);
  fill_rect(track_x, top, track_w, height);
}

void draw_param_panel(const TextRenderer& text, const ViewState& state,
                      const ParamPanelLayout& panel) {
  if (panel.rect.width <= 0) return;
  draw_panel(panel.rect, 0.85f);
  const double px = panel.px;
  text.draw(panel.rect.x + panel.margin, panel.first_row_y - 0.3 * px * kLineSpacing,
            state.params.typing ? "Enter sets, Esc cancels" : "parameters (e closes)", px,
            colours::kHeading);
  const walk::Params& params = state.session.spec().params;
  for (int row = 0; row < panel.rows.shown; ++row) {
    const int index = panel.rows.first + row;
    const double top = panel.first_row_y + row * panel.row_height;
    const bool selected = index == state.params.selected;
    if (selected) {
      glColor4f(colours::kHeading[0], colours::kHeading[1], colours::kHeading[2], 0.18f);
      glBegin(GL_QUADS);
      glVertex2d(panel.rect.x, top);
      glVertex2d(panel.rect.x + panel.rect.width, top);
      glVertex2d(panel.rect.x + panel.rect.width, top + panel.row_height);
      glVertex2d(panel.rect.x, top + panel.row_height);
      glEnd();
    }
    const double baseline = top + panel.row_height - 0.35 * px;
    // A parameter this gait does not read is dim: stepping it moves nothing.
    const bool used =
        gait_uses(walk::param_specs()[static_cast<size_t>(index)].name, state.session.spec().gait);
    text.draw(panel.rect.x + panel.margin, baseline, param_row(state.params, index, params), px,
              selected ? colours::kHeading
              : used   ? colours::kText
                       : colours::kTextDim);
    for (const auto& [x, sign] :
         {std::pair{panel.minus_x, "\u2212"}, std::pair{panel.plus_x, "+"}}) {
      draw_panel({x, top + 0.1 * px, panel.button_width, panel.row_height - 0.2 * px}, 0.95f);
      // On whole pixels: the minus is a stroke a pixel or two thick, which a fractional
      // baseline spread over two rows at half strength (it looked faint beside the +).
      text.draw(std::round(x + 0.5 * (panel.button_width - text.width(sign, px))),
                std::round(baseline), sign, px, colours::kHeading);
    }
  }
  // Rows above or below the window: say so, as the lesson panel does.
  const double mark = 0.75 * px;
  if (panel.rows.more_above()) {
    text.draw(panel.minus_x, panel.first_row_y - 0.3 * px * kLineSpacing, "\u2191", mark,
              colours::kTextDim);
  }
  if (panel.rows.more_below()) {
    text.draw(panel.minus_x, panel.first_row_y + panel.rows.shown * panel.row_height + mark,
              "\u2193 more", mark, colours::kTextDim);
  }
}

void draw_help(const TextRenderer& text, int width, int height) {
  const HelpLayout help =
      help_layout(width, height, [&](std::string_view t, double px) { return text.width(t, px); });
  // Nearly opaque: at 0.9 the HUD's text showed through between the help's lines.
  draw_panel(help.panel, 0.97f);
  for (const HelpLayout::Line& line : help.lines) {
    text.draw(line.x, line.y, line.text, help.px, line.key ? colours::kHeading : colours::kText);
  }
}

void draw_label(const TextRenderer& text, const PlacedLabel& label, double px, const Rgb& colour) {
  if (label.leader) {
    // From the point to the nearest point of the box.
    const double x =
        std::clamp(label.anchor.x, label.x - label.width / 2, label.x + label.width / 2);
    const double y =
        std::clamp(label.anchor.y, label.y - label.height / 2, label.y + label.height / 2);
    glColor4f(colour[0], colour[1], colour[2], 0.9f);
    glLineWidth(1.5f);
    glBegin(GL_LINES);
    glVertex2d(label.anchor.x, label.anchor.y);
    glVertex2d(x, y);
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glVertex2d(label.anchor.x, label.anchor.y);
    glEnd();
  }
  const double w = text.width(label.text, px);
  draw_panel({label.x - w / 2 - 0.25 * px, label.y - 0.55 * px, w + 0.5 * px, 1.15 * px}, 0.6f);
  text.draw(label.x - w / 2, label.y + 0.35 * px, label.text, px, colour);
}

}  // namespace preview
