// A flat 2-D drawing in pixels (origin top-left, y down): rectangles, lines, polylines
// (dashed), circles, arcs and anchored texts, each with its opacity, in the order drawn.
// Every 2-D picture the programs make is one: the joint-angle plot (walk-solve --plot, as
// SVG and PNG), the handout's figures, and the class view's live plot and ground marks
// (drawn by preview/gl/drawing_gl). svg_writer.h writes one as SVG.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "solver/model/conventions.h"

namespace walk {

using Rgb = std::uint32_t;  // 0xRRGGBB

// A colour as the screen takes it, three channels in [0, 1]; one given as 0xRRGGBB comes
// back as the same six digits.
struct Colour {
  float r = 0, g = 0, b = 0;
  constexpr Colour() = default;
  constexpr Colour(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  constexpr Colour(Rgb hex)  // NOLINT(google-explicit-constructor): a colour written as hex
      : r(channel(hex, 16)), g(channel(hex, 8)), b(channel(hex, 0)) {}
  Rgb hex() const;
  bool operator==(const Colour&) const = default;

 private:
  static constexpr float channel(Rgb hex, int shift) {
    return static_cast<float>((hex >> shift) & 0xff) / 255.0f;
  }
};

struct Rect {
  double x, y, w, h;
  std::optional<Colour> fill;  // none: only its outline
  float opacity = 1.0f;
  std::optional<Colour> outline = std::nullopt;
  double outline_width = 1.0;
};

// A polyline's dashes: on, off, on, off … in pixels; empty: solid.
using Dashes = std::vector<double>;

struct Polyline {
  std::vector<Vec2> points;
  Colour colour;
  double width = 1.0;
  Dashes dash = {};
  float opacity = 1.0f;
  std::string css_class = {};  // the SVG's class, for a test to find it by
};

// A straight line between two points (the SVG's <line>), with its ends rounded or not.
struct Line {
  Vec2 a, b;
  Colour colour;
  double width = 1.0;
  Dashes dash = {};
  bool round_ends = false;
  float opacity = 1.0f;
  std::string css_class = {};
};

struct Circle {
  Vec2 centre;
  double radius;
  Colour fill;
  float opacity = 1.0f;
  std::optional<Colour> outline = std::nullopt;
  double outline_width = 1.0;
  std::string css_class = {};
};

// An arc of a circle from one direction (a unit vector, y down) to another, the shorter way.
struct Arc {
  Vec2 centre;
  double radius;
  Vec2 from, to;
  Colour colour;
  double width = 1.0;
  std::string css_class = {};
};

enum class TextAnchor { Start, Middle, End };

struct Text {
  Vec2 at;  // the baseline's anchor point
  std::string text;
  double size = 14.0;  // pixels
  Colour colour = Rgb{0x222222};
  TextAnchor anchor = TextAnchor::Start;
  bool bold = false;
  bool italic = false;
  bool halo = false;  // a white outline under the letters, so a line it crosses never hides it
  std::string css_class = {};
};

// Marks between a group's start and its end belong together (the SVG's <g>, with these
// attributes, e.g. class="panel" or clip-path="url(#panel1)").
struct GroupStart {
  std::vector<std::pair<std::string, std::string>> attributes;
};
struct GroupEnd {};

// A rectangle that a group may clip to, by its id.
struct ClipRect {
  std::string id;
  double x, y, w, h;
};

// Markup only an SVG has (the handout's rotated axis label), copied into it as it is.
struct SvgMarkup {
  std::string svg;
};

using Mark = std::variant<Rect, Line, Polyline, Circle, Arc, Text, GroupStart, GroupEnd, ClipRect,
                          SvgMarkup>;

// How the SVG writer spells a drawing. The plot and the handout's figures had a writer
// each before they shared this one; each keeps its spelling, so its files stay byte for
// byte what they were.
struct SvgSpelling {
  bool xml_declaration = true;        // an "<?xml …?>" line first
  const char* stroke_width = "%.3g";  // a line's width (printf)
  const char* font_size = "%g";       // a text's size (printf)
  // A polyline's points as its first attribute, each followed by a space (else as its
  // last, between spaces), and no stroke-linecap (else "butt", said).
  bool points_first = false;
  bool fill_before_anchor = true;  // a text's fill before its text-anchor
};
inline constexpr SvgSpelling kPlotSpelling{};
inline constexpr SvgSpelling kHandoutSpelling{false, "%.2f", "%.1f", true, false};

struct Drawing {
  double width = 0, height = 0;
  Colour background = Rgb{0xffffff};
  SvgSpelling spelling = kPlotSpelling;
  std::vector<Mark> marks;  // in the order drawn

  template <class M>
  void add(M mark) {
    marks.emplace_back(std::move(mark));
  }
  // Every mark of `marks`, after those already drawn (a layer drawn over them).
  template <class M>
  void add_all(std::vector<M> layer) {
    for (M& mark : layer) add(std::move(mark));
  }
};

// Marks gathered by kind, to be drawn fills first, then strokes, then texts: the plots and
// the class view's ground marks paint in that order, whatever order they lay out in.
struct PaintLayers {
  std::vector<Rect> rects;
  std::vector<Polyline> lines;
  std::vector<Text> texts;
  void paint_onto(Drawing& drawing) && {
    drawing.add_all(std::move(rects));
    drawing.add_all(std::move(lines));
    drawing.add_all(std::move(texts));
  }
};

// Where a text `width` pixels wide starts, by its anchor.
inline double start_x(const Text& text, double width) {
  return text.anchor == TextAnchor::Start    ? text.at.x()
         : text.anchor == TextAnchor::Middle ? text.at.x() - width / 2
                                             : text.at.x() - width;
}

// The drawing's marks of one kind, in the order drawn (for tests and measurements).
template <class M>
std::vector<const M*> marks_of(const Drawing& drawing) {
  std::vector<const M*> found;
  for (const Mark& mark : drawing.marks) {
    if (const M* m = std::get_if<M>(&mark)) found.push_back(m);
  }
  return found;
}

}  // namespace walk
