#include "raytrace/app/plate.h"

#include <algorithm>
#include <cmath>

#include "solver/model/input_error.h"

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
  p.caption_height = static_cast<int>(std::lround(2.9 * p.caption_px));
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
  text.draw(band, 0, static_cast<int>(std::lround(1.15 * px)), caption.title,
            fitted(caption.title, px), kPlateInk);
  text.draw(band, 0, static_cast<int>(std::lround(2.35 * px)), caption.detail,
            fitted(caption.detail, static_cast<int>(std::lround(0.85 * px))), kPlateInk);
  copy_rows(false);
}

}  // namespace walk::rt
