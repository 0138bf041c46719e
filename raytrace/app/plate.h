// A plate after Muybridge's: separate panels on a grid, read left to right and top to
// bottom, each with a caption under it (its number, state and time). The strip and its
// contact sheet are plates; this is their geometry and their assembly from the panels'
// renders. Pure functions of sizes and pixels, so they are tested without rendering.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "raytrace/app/text_raster.h"
#include "raytrace/image.h"
#include "raytrace/scene_desc.h"

namespace walk::rt {

// A panel's caption: a title line (its number and state) and a detail line (time, frame).
struct Caption {
  std::string title;
  std::string detail;
};

struct PlateLayout {
  int panels = 0;
  int columns = 0, rows = 0;
  int panel_width = 0, panel_height = 0;  // each panel's render, pixels
  int gutter = 0;                         // between panels and around them
  int caption_height = 0;                 // under each panel: the ruler, then the text
  int ruler_height = 0;                   // the top of the caption's band
  int caption_px = 0;                     // the caption's font size, pixels to the em
  int width = 0, height = 0;              // the whole plate

  // The top-left corner of panel i (0 is the top left, then along the row).
  std::array<int, 2> origin(int i) const;
};

// Rows of at most six, as even as they go: 4 → 1 × 4, 7 → 2 × 4 (4 + 3), 12 → 2 × 6.
int plate_columns(int panels);

// The plate of `panels` panels `width` pixels wide. `height` 0 derives it from panels
// 4:5 (portrait: a standing figure); otherwise the panels fill `height`. Throws
// InputError when the size leaves a panel smaller than 8 × 8 pixels.
PlateLayout plate_layout(int panels, int width, int height = 0);

// Panel i's render (`panel`, panel_width × panel_height) into the plate at its place;
// the plate is width × height with the gutters left as they are.
void place_panel(Image& plate, const Image& panel, const PlateLayout& layout, int i);
void place_panel(Srgb8Image& plate, const std::vector<uint8_t>& panel_rgb,
                 const PlateLayout& layout, int i);

// The caption of panel i under it, clipped to its width (a long line is shrunk to fit).
void draw_caption(Srgb8Image& plate, const TextRaster& text, const PlateLayout& layout, int i,
                  const Caption& caption);

// How an orthographic side view maps the walk's axis onto a panel's columns: linearly, and
// the same at every depth, so one ruler reads true for the whole panel.
struct PanelScale {
  double x_at_centre = 0.0;       // world x (m) at the panel's middle (the film's centre)
  double pixels_per_metre = 0.0;  // negative where x grows to the left
  double column(double x, int panel_width) const {
    return 0.5 * panel_width + (x - x_at_centre) * pixels_per_metre;
  }
};

// The scale of `camera` on a panel `panel_height` pixels tall: for an orthographic camera
// whose film's horizontal runs along ±x (to 0.1°); empty for a perspective or an oblique
// view, where x has no one scale.
std::optional<PanelScale> side_scale(const CameraDesc& camera, int panel_height);

// One mark of a ruler: its column in the panel, whether it is a major (every 0.5 m) or a
// minor (every 0.1 m) tick, and its number ("1.5 m"), empty for most ticks.
struct RulerTick {
  double column;
  bool major;
  std::string label;
};

// The ruler's marks inside a panel `panel_width` wide: minor ticks when they stand at
// least 4 pixels apart, majors when 3 apart, numbered every 0.5, 1, 2, 5, 10… m, the first
// step at which no two numbers (each `label_width` wide, plus a gap of `gap` pixels) touch
// and none crosses the panel's sides. Each number's room is that of its negative, so the
// panels of one plate (one scale) are numbered at one step.
std::vector<RulerTick> ruler_ticks(const PanelScale& scale, int panel_width,
                                   const std::function<int(const std::string&)>& label_width,
                                   int gap);

// A metric ruler along the top of panel i's caption band: the walk's x in metres under
// each column of the panel, so strides and feet can be read off the plate (Muybridge's
// subjects walked before a numbered grid).
void draw_ruler(Srgb8Image& plate, const TextRaster& text, const PlateLayout& layout, int i,
                const PanelScale& scale);

// The paper around the panels, sRGB.
inline constexpr std::array<uint8_t, 3> kPlatePaper{246, 244, 238};
inline constexpr std::array<uint8_t, 3> kPlateInk{24, 24, 28};
inline constexpr std::array<uint8_t, 3> kPlateTick{120, 120, 124};  // the ruler's tenths

// Panel i's caption, place and scale as text for the plate's files, so that the EXR, which
// has no captions or ruler drawn on it (its pixels stay linear light), still says them:
//   walk:panel_N        "TITLE; DETAIL" (N = i + 1, as the caption numbers it)
//   walk:panel_N_box    "X Y W H", the panel's pixels in the plate (top left, size)
//   walk:panel_N_scale  "X0 PPM" for a side view: the walk's x (m) at the panel's middle
//                       column, and pixels a metre (negative where x grows to the left), so
//                       column = W/2 + (x − X0)·PPM, as the PNG's ruler reads
void add_panel_text(std::map<std::string, std::string>& text, const PlateLayout& layout, int i,
                    const Caption& caption, const std::optional<PanelScale>& scale);

}  // namespace walk::rt
