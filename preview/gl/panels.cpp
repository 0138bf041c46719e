#include "preview/gl/panels.h"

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

// The HUD's font size follows the panel, never its text: sized so that kHudColumns of the
// monospace font fit the panel's width (the HUD's longest lines are ~33 characters), it
// stays put while a key changes what the lines say (F7 made "quadratic" "pendulum" and
// every line jumped in size). A line longer than that is drawn smaller on its own.
constexpr int kHudColumns = 34;

void draw_hud(const TextRenderer& text, const std::vector<HudLine>& lines, const PixelRect& rect) {
  draw_panel(rect, 0.85f);
  double px = font_px(static_cast<int>(rect.height));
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

namespace {
struct BlockLine {
  std::string text;
  double px;
  Rgb colour;
};

double block_height(const std::vector<BlockLine>& lines, double margin) {
  double height = 2 * margin;
  for (const BlockLine& line : lines) height += line.px * kLineSpacing;
  return height;
}

// Lines on one panel whose top-left is (x, y).
void draw_block(const TextRenderer& text, const std::vector<BlockLine>& lines, double x, double y,
                double width, double margin) {
  draw_panel({x, y, width, block_height(lines, margin)}, 0.85f);
  for (const BlockLine& line : lines) {
    y += line.px * kLineSpacing;
    text.draw(x + margin, y + margin - 0.3 * line.px, line.text, line.px, line.colour);
  }
}

void add_wrapped(const TextRenderer& text, const std::string& words, double width, double px,
                 const Rgb& colour, size_t max_lines, std::vector<BlockLine>& lines) {
  std::vector<std::string> wrapped = wrap_text(text, words, width, px);
  if (wrapped.size() > max_lines) {  // more would hide the figure
    wrapped.resize(max_lines);
    wrapped.back() += " \u2026";
  }
  for (std::string& line : wrapped) lines.push_back({std::move(line), px, colour});
}
}  // namespace

void draw_narrative(const TextRenderer& text, const std::string& title,
                    const std::string& narrative, const std::string& equation,
                    const PixelRect& area, double px) {
  if (narrative.empty() && equation.empty()) return;
  const double margin = 0.6 * px, width = area.width - 2 * margin;
  std::vector<BlockLine> lines;
  if (!title.empty()) lines.push_back({title, 0.8 * px, colours::kTextDim});
  add_wrapped(text, narrative, width - 2 * margin, px, colours::kText, 5, lines);
  if (!equation.empty()) lines.push_back({equation, px, colours::kHeading});
  const double top = area.y + area.height - block_height(lines, margin) - margin;
  draw_block(text, lines, area.x + margin, top, width, margin);
}

void draw_notice(const TextRenderer& text, const std::string& notice, const PixelRect& area,
                 double px) {
  if (notice.empty()) return;
  const double margin = 0.5 * px, width = area.width - 2 * margin;
  std::vector<BlockLine> lines;
  add_wrapped(text, notice, width - 2 * margin, px, colours::kNotice, 4, lines);
  draw_block(text, lines, area.x + margin, area.y + margin, width, margin);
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
