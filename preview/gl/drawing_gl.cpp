#include "preview/gl/drawing_gl.h"

#include <GL/gl.h>

namespace preview {

void draw_screen_drawing(const TextRenderer& text, const ScreenDrawing& drawing) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_QUADS);
  for (const ScreenRect& r : drawing.rects) {
    glColor4f(r.colour[0], r.colour[1], r.colour[2], r.opacity);
    glVertex2d(r.x, r.y);
    glVertex2d(r.x + r.width, r.y);
    glVertex2d(r.x + r.width, r.y + r.height);
    glVertex2d(r.x, r.y + r.height);
  }
  glEnd();
  glEnable(GL_LINE_SMOOTH);
  for (const ScreenLine& line : drawing.lines) {
    const bool dashed = line.stipple.pattern != 0xffff;
    if (dashed) {
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(line.stipple.factor, line.stipple.pattern);
    }
    glLineWidth(static_cast<float>(line.width));
    glColor4f(line.colour[0], line.colour[1], line.colour[2], line.opacity);
    glBegin(GL_LINE_STRIP);
    for (const glm::dvec2& p : line.points) glVertex2d(p.x, p.y);
    glEnd();
    if (dashed) glDisable(GL_LINE_STIPPLE);
  }
  glDisable(GL_LINE_SMOOTH);
  glLineWidth(1.0f);
  for (const ScreenText& t : drawing.texts) {
    const double w = t.anchor == Anchor::Start ? 0.0 : text.width(t.text, t.px);
    const double x =
        t.anchor == Anchor::Start ? t.at.x : t.at.x - (t.anchor == Anchor::Middle ? w / 2 : w);
    text.draw(x, t.at.y, t.text, t.px, t.colour);
  }
}

}  // namespace preview
