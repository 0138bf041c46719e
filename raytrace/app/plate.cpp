#include "raytrace/app/plate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/base/input_error.h"
#include "solver/io/ruler.h"

namespace walk::rt {

namespace {
constexpr int kMaxColumns = 6;
}

std::array<int, 2> PlateLayout::origin(int i) const {
  const int column = i % columns, row = i / columns;
  return {gutter + column * (panel_width + gutter),
          gutter + row * (panel_height + caption_height + gutter)};
}

int plate_columns(int panels) {
  const int n = std::max(panels, 1);
  const int rows = (n + kMaxColumns - 1) / kMaxColumns;
  return (n + rows - 1) / rows;
}

PlateLayout plate_layout(int panels, int width, int height) {
  PlateLayout p;
  p.panels = std::max(panels, 1);
  p.columns = plate_columns(p.panels);
  p.rows = (p.panels + p.columns - 1) / p.columns;
  p.gutter = std::max(2, width / 160);
  p.width = width;
  p.panel_width = (width - (p.columns + 1) * p.gutter) / p.columns;
  // Two lines of text, legible at print size yet below a tenth of the panel's width.
  p.caption_px = std::clamp(p.panel_width / 14, 9, 28);
  p.ruler_height = static_cast<int>(std::lround(1.35 * p.caption_px));
  p.caption_height = p.ruler_height + static_cast<int>(std::lround(2.9 * p.caption_px));
  if (height <= 0) {
    p.panel_height = p.panel_width * 5 / 4;
    p.height = p.rows * (p.panel_height + p.caption_height) + (p.rows + 1) * p.gutter;
  } else {
    p.height = height;
    p.panel_height = (height - (p.rows + 1) * p.gutter) / p.rows - p.caption_height;
  }
  if (p.panel_width < 8 || p.panel_height < 8) {
    throw InputError("--size " + std::to_string(width) + "x" + std::to_string(height) +
                     " leaves each of the " + std::to_string(p.panels) + " panels (" +
                     std::to_string(p.columns) + " a row, " + std::to_string(p.rows) +
                     " rows) smaller than 8x8 pixels; allowed a larger --size");
  }
  return p;
}

void place_panel(Image& plate, const Image& panel, const PlateLayout& layout, int i) {
  const auto [x0, y0] = layout.origin(i);
  for (int y = 0; y < panel.height && y0 + y < plate.height; ++y) {
    for (int x = 0; x < panel.width && x0 + x < plate.width; ++x) {
      const size_t from = panel.index(x, y), to = plate.index(x0 + x, y0 + y);
      plate.color[to] = panel.color[from];
      plate.albedo[to] = panel.albedo[from];
      plate.normal[to] = panel.normal[from];
      plate.depth[to] = panel.depth[from];
      plate.samples[to] = panel.samples[from];
    }
  }
}

void place_panel(Srgb8Image& plate, const std::vector<uint8_t>& panel_rgb,
                 const PlateLayout& layout, int i) {
  const auto [x0, y0] = layout.origin(i);
  const int w = std::min(layout.panel_width, plate.width - x0);
  for (int y = 0; y < layout.panel_height && y0 + y < plate.height; ++y) {
    std::copy_n(&panel_rgb[size_t(y) * size_t(layout.panel_width) * 3], size_t(w) * 3,
                &plate.rgb[(size_t(y0 + y) * size_t(plate.width) + size_t(x0)) * 3]);
  }
}

void draw_caption(Srgb8Image& plate, const TextRaster& text, const PlateLayout& layout, int i,
                  const Caption& caption) {
  // Not a structured binding: the lambdas below use x0 (C++20, but not clang 14's).
  const std::array<int, 2> corner = layout.origin(i);
  const int x0 = corner[0], y0 = corner[1];
  const int px = layout.caption_px;
  const int top = y0 + layout.panel_height;
  // Drawn into the caption's band alone, so nothing spills onto the next panel.
  Srgb8Image band{layout.panel_width, layout.caption_height, {}};
  band.rgb.resize(size_t(band.width) * size_t(band.height) * 3);
  auto copy_rows = [&](bool into_band) {
    for (int y = 0; y < band.height && top + y < plate.height; ++y) {
      uint8_t* row = &plate.rgb[(size_t(top + y) * size_t(plate.width) + size_t(x0)) * 3];
      uint8_t* own = &band.rgb[size_t(y) * size_t(band.width) * 3];
      const size_t bytes = size_t(std::min(band.width, plate.width - x0)) * 3;
      into_band ? std::copy_n(row, bytes, own) : std::copy_n(own, bytes, row);
    }
  };
  copy_rows(true);
  // Each line at the caption's size, or smaller until it fits the panel's width.
  auto fitted = [&](const std::string& line, int size) {
    while (size > 6 && text.width(line, size) > layout.panel_width) --size;
    return size;
  };
  const int below_ruler = layout.ruler_height;
  text.draw(band, 0, below_ruler + static_cast<int>(std::lround(1.15 * px)), caption.title,
            fitted(caption.title, px), kPlateInk);
  text.draw(band, 0, below_ruler + static_cast<int>(std::lround(2.35 * px)), caption.detail,
            fitted(caption.detail, static_cast<int>(std::lround(0.85 * px))), kPlateInk);
  copy_rows(false);
}

std::optional<PanelScale> side_scale(const CameraDesc& camera, int panel_height) {
  if (camera.ortho_height <= 0.0f || panel_height <= 0) return std::nullopt;
  // The film's horizontal, as Camera builds it: forward × up.
  const Vec3f forward = glm::normalize(camera.target - camera.eye);
  const Vec3f right = glm::normalize(glm::cross(forward, camera.up));
  if (!(std::abs(right.x) >= std::cos(glm::radians(0.1f)))) return std::nullopt;
  // The film's centre is on the eye (travel: a still's camera stands still, else its
  // mid-shutter place); a column's parallel ray lies at eye.x + right.x · s.
  Vec3f eye = camera.eye;
  if (!camera.travel.empty()) eye += camera.travel[camera.travel.size() / 2];
  const double per_metre = static_cast<double>(panel_height) / camera.ortho_height;
  return PanelScale{eye.x, std::copysign(per_metre, static_cast<double>(right.x))};
}

std::vector<RulerTick> ruler_ticks(const PanelScale& scale, int panel_width,
                                   const std::function<int(const std::string&)>& label_width,
                                   int gap) {
  std::vector<RulerTick> ticks;
  const double spacing = std::abs(scale.pixels_per_metre);  // pixels a metre
  if (!(spacing > 0.0) || panel_width <= 0) return ticks;
  // The panel's x range.
  const double a = scale.x_at_centre - 0.5 * panel_width / spacing;
  const double b = scale.x_at_centre + 0.5 * panel_width / spacing;
  const bool minors = 0.1 * spacing >= 4.0;
  const bool majors = 0.5 * spacing >= 3.0;
  auto name = [](long tenths) {
    char s[32];
    std::snprintf(s, sizeof s, "%g m", static_cast<double>(tenths) / 10.0);
    return std::string(s);
  };
  // Numbered every `step` tenths (0.5, 1, 2, 5, 10, 20… m): the first at which the widest
  // number in the panel and a gap fit between two numbered ticks. Each is measured as if
  // it were negative, so that every panel of a plate (one scale) is numbered at the same
  // step whether or not it shows the walk's start.
  const MetricRuler ruler = metric_ruler(a, b, 5e7, [&](const MetricRuler& r) {
    const long step = r.numbered_every;
    int widest = 0;
    for (long t = r.first - (r.first % step); t <= r.last; t += step) {
      if (t >= r.first) widest = std::max(widest, label_width(name(t == 0 ? 0 : -std::abs(t))));
    }
    return widest + gap <= static_cast<double>(step) * 0.1 * spacing;
  });
  for (long t = ruler.first; t <= ruler.last; ++t) {
    const bool numbered = ruler.numbered(t), major = numbered || t % 5 == 0;
    if (!numbered && !(major ? majors : minors)) continue;
    RulerTick tick{scale.column(static_cast<double>(t) / 10.0, panel_width), major, ""};
    if (numbered) {
      const std::string label = name(t);
      const double half = 0.5 * label_width(label);
      // Whole inside the panel, or not at all.
      if (tick.column - half >= 0.0 && tick.column + half <= panel_width) tick.label = label;
    }
    ticks.push_back(std::move(tick));
  }
  return ticks;
}

void draw_ruler(Srgb8Image& plate, const TextRaster& text, const PlateLayout& layout, int i,
                const PanelScale& scale) {
  const std::array<int, 2> corner = layout.origin(i);
  const int x0 = corner[0], top = corner[1] + layout.panel_height;
  const int px = layout.caption_px;
  const int number_px = std::max(7, static_cast<int>(std::lround(0.62 * px)));
  const int line_y = top + std::max(1, static_cast<int>(std::lround(0.18 * px)));
  const int thickness = std::max(1, px / 14);
  const int minor_length = std::max(2, static_cast<int>(std::lround(0.25 * px)));
  const int major_length = std::max(3, static_cast<int>(std::lround(0.45 * px)));
  // Rectangles clipped to the panel's columns and the ruler's rows: nothing leaves them.
  auto fill = [&](int xa, int xb, int ya, int yb, const std::array<uint8_t, 3>& colour) {
    xa = std::max(xa, x0), xb = std::min({xb, x0 + layout.panel_width, plate.width});
    ya = std::max(ya, top), yb = std::min({yb, top + layout.ruler_height, plate.height});
    for (int y = ya; y < yb; ++y) {
      for (int x = xa; x < xb; ++x) {
        std::copy(colour.begin(), colour.end(), &plate.rgb[(size_t(y) * plate.width + x) * 3]);
      }
    }
  };
  fill(x0, x0 + layout.panel_width, line_y, line_y + thickness, kPlateInk);
  const std::vector<RulerTick> ticks = ruler_ticks(
      scale, layout.panel_width, [&](const std::string& s) { return text.width(s, number_px); },
      number_px / 2);
  for (const RulerTick& tick : ticks) {
    const int x = x0 + static_cast<int>(std::floor(tick.column)) - thickness / 2;
    fill(x, x + thickness, line_y, line_y + (tick.major ? major_length : minor_length),
         tick.major ? kPlateInk : kPlateTick);
    if (tick.label.empty()) continue;
    const int w = text.width(tick.label, number_px);
    text.draw(plate, x0 + static_cast<int>(std::lround(tick.column - 0.5 * w)),
              line_y + major_length + number_px, tick.label, number_px, kPlateInk);
  }
}

void add_panel_text(std::map<std::string, std::string>& text, const PlateLayout& layout, int i,
                    const Caption& caption, const std::optional<PanelScale>& scale) {
  const std::string key = "walk:panel_" + std::to_string(i + 1);
  text[key] = caption.detail.empty() ? caption.title : caption.title + "; " + caption.detail;
  const auto [x, y] = layout.origin(i);
  text[key + "_box"] = std::to_string(x) + " " + std::to_string(y) + " " +
                       std::to_string(layout.panel_width) + " " +
                       std::to_string(layout.panel_height);
  if (scale) {
    text[key + "_scale"] =
        format_number(scale->x_at_centre) + " " + format_number(scale->pixels_per_metre);
  }
}

}  // namespace walk::rt
