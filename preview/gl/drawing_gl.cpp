#include "preview/gl/drawing_gl.h"

#include <GL/gl.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "preview/stipple.h"

namespace preview {

namespace {

void colour(const walk::Colour& c, float opacity) {
  glColor4f(c.r, c.g, c.b, opacity);
}

// A stroke through `points`, smoothed and stippled as its dashes say.
void stroke(const std::vector<walk::Vec2>& points, const walk::Colour& c, double width,
            const walk::Dashes& dash, float opacity) {
  const Stipple stipple = stipple_of(dash);
  const bool dashed = stipple.pattern != 0xffff;
  glEnable(GL_LINE_SMOOTH);
  if (dashed) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(stipple.factor, stipple.pattern);
  }
  glLineWidth(static_cast<float>(width));
  colour(c, opacity);
  glBegin(GL_LINE_STRIP);
  for (const walk::Vec2& p : points) glVertex2d(p.x(), p.y());
  glEnd();
  if (dashed) glDisable(GL_LINE_STIPPLE);
  glDisable(GL_LINE_SMOOTH);
  glLineWidth(1.0f);
}

struct MarkDrawer {
  const TextRenderer& text;

  void operator()(const walk::Rect& r) const {
    if (!r.fill) return;  // an outline only: the handout's, never on screen
    colour(*r.fill, r.opacity);
    fill_rect(r.x, r.y, r.w, r.h);
  }
  void operator()(const walk::Polyline& l) const {
    stroke(l.points, l.colour, l.width, l.dash, l.opacity);
  }
  void operator()(const walk::Line& l) const {
    stroke({l.a, l.b}, l.colour, l.width, l.dash, l.opacity);
  }
  void operator()(const walk::Circle& c) const {
    colour(c.fill, c.opacity);
    glBegin(GL_TRIANGLE_FAN);
    constexpr int kSides = 32;
    for (int i = 0; i < kSides; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kSides;
      glVertex2d(c.centre.x() + c.radius * std::cos(a), c.centre.y() + c.radius * std::sin(a));
    }
    glEnd();
  }
  void operator()(const walk::Text& t) const {
    const double w = t.anchor == walk::TextAnchor::Start ? 0.0 : text.width(t.text, t.size);
    text.draw(walk::start_x(t, w), t.at.y(), t.text, t.size,
              Rgb{t.colour.r, t.colour.g, t.colour.b});
  }
  // The handout's marks: not drawn on screen.
  void operator()(const walk::Arc&) const {}
  void operator()(const walk::GroupStart&) const {}
  void operator()(const walk::GroupEnd&) const {}
  void operator()(const walk::ClipRect&) const {}
  void operator()(const walk::SvgMarkup&) const {}
};

}  // namespace

void draw_drawing(const TextRenderer& text, const walk::Drawing& drawing) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const MarkDrawer draw{text};
  for (const walk::Mark& mark : drawing.marks) std::visit(draw, mark);
}

void fill_rect(double x, double y, double w, double h) {
  glBegin(GL_QUADS);
  glVertex2d(x, y);
  glVertex2d(x + w, y);
  glVertex2d(x + w, y + h);
  glVertex2d(x, y + h);
  glEnd();
}

}  // namespace preview
