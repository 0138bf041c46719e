#include "preview/panels.h"

#include <GL/gl.h>

#include <algorithm>
#include <sstream>

#include "preview/keys.h"

namespace preview {

namespace {
constexpr double kLineSpacing = 1.32;  // baseline to baseline, in font sizes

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

double font_px(int window_height) {
  return std::max(14.0, window_height / 29.0);
}

void draw_panel(const PixelRect& r, float opacity) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.02f, 0.03f, 0.05f, opacity);
  glBegin(GL_QUADS);
  glVertex2d(r.x, r.y);
  glVertex2d(r.x + r.width, r.y);
  glVertex2d(r.x + r.width, r.y + r.height);
  glVertex2d(r.x, r.y + r.height);
  glEnd();
}

void draw_hud(const TextRenderer& text, const std::vector<HudLine>& lines, const PixelRect& rect) {
  draw_panel(rect, 0.85f);
  // Shrink the font if the panel is narrow, so the widest line still fits.
  double px = font_px(static_cast<int>(rect.height));
  const double margin = 0.6 * px;
  double widest = 0;
  for (const HudLine& line : lines) {
    widest = std::max(widest, text.width(line.text, px * style_scale(line.style)));
  }
  if (widest > rect.width - 2 * margin) px *= (rect.width - 2 * margin) / widest;
  double y = rect.y + margin;
  for (const HudLine& line : lines) {
    const double size = px * style_scale(line.style);
    y += size * kLineSpacing;
    text.draw(rect.x + margin, y - 0.3 * size, line.text, size, style_colour(line.style));
  }
}

std::vector<std::string> wrap_text(const TextRenderer& text, const std::string& words, double width,
                                   double px) {
  std::vector<std::string> lines;
  std::istringstream stream(words);
  std::string word, line;
  while (stream >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text.width(candidate, px) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void draw_narrative(const TextRenderer& text, const std::string& title,
                    const std::string& narrative, const PixelRect& area, double px) {
  if (narrative.empty()) return;
  const double margin = 0.6 * px;
  std::vector<std::string> lines = wrap_text(text, narrative, area.width - 4 * margin, px);
  constexpr size_t kMaxLines = 5;  // more would hide the figure
  if (lines.size() > kMaxLines) {
    lines.resize(kMaxLines);
    lines.back() += " \u2026";
  }
  const double title_px = title.empty() ? 0.0 : 0.8 * px;
  const double height =
      (static_cast<double>(lines.size()) * px + title_px) * kLineSpacing + 2 * margin;
  const PixelRect panel{area.x + margin, area.y + area.height - height - margin,
                        area.width - 2 * margin, height};
  draw_panel(panel, 0.8f);
  double y = panel.y + margin;
  if (!title.empty()) {
    y += title_px * kLineSpacing;
    text.draw(panel.x + margin, y - 0.3 * title_px, title, title_px, colours::kTextDim);
  }
  for (const std::string& line : lines) {
    y += px * kLineSpacing;
    text.draw(panel.x + margin, y - 0.3 * px, line, px, colours::kText);
  }
}

void draw_notice(const TextRenderer& text, const std::string& notice, const PixelRect& area,
                 double px) {
  if (notice.empty()) return;
  const double margin = 0.5 * px;
  const std::vector<std::string> lines = wrap_text(text, notice, area.width - 4 * margin, px);
  const double height = static_cast<double>(lines.size()) * px * kLineSpacing + 2 * margin;
  const PixelRect panel{area.x + margin, area.y + margin, area.width - 2 * margin, height};
  draw_panel(panel, 0.85f);
  double y = panel.y + margin;
  for (const std::string& line : lines) {
    y += px * kLineSpacing;
    text.draw(panel.x + margin, y - 0.3 * px, line, px, colours::kNotice);
  }
}

void draw_help(const TextRenderer& text, int width, int height) {
  std::vector<const KeyBinding*> rows;
  for (const KeyBinding& binding : key_bindings()) {
    if (!binding.label.empty()) rows.push_back(&binding);
  }
  const int per_column = static_cast<int>(rows.size() + 1) / 2;
  const double px =
      std::min(font_px(height) * 0.92, 0.8 * height / ((per_column + 2) * kLineSpacing));
  const double label_width = 8 * text.width("M", px);
  const double column_width = label_width + 26 * text.width("M", px);
  const PixelRect panel{(width - 2 * column_width - 2 * px) / 2,
                        (height - (per_column + 2) * px * kLineSpacing) / 2,
                        2 * column_width + 2 * px, (per_column + 2) * px * kLineSpacing};
  draw_panel(panel, 0.9f);
  text.draw(panel.x + px, panel.y + px * 1.1, "keys (h closes)", px, colours::kHeading);
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const double x = panel.x + px + (i / per_column) * column_width;
    const double y = panel.y + (i % per_column + 2) * px * kLineSpacing;
    text.draw(x, y, rows[i]->label, px, colours::kHeading);
    text.draw(x + label_width, y, rows[i]->help, px, colours::kText);
  }
}

void draw_label(const TextRenderer& text, const std::string& label, double x, double y, double px,
                const Rgb& colour) {
  const double w = text.width(label, px);
  draw_panel({x - w / 2 - 0.25 * px, y - 0.55 * px, w + 0.5 * px, 1.15 * px}, 0.6f);
  text.draw(x - w / 2, y + 0.35 * px, label, px, colour);
}

}  // namespace preview
