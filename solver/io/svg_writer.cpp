#include "solver/io/svg_writer.h"

#include <fmt/format.h>
#include <fmt/printf.h>

#include "solver/base/xml.h"

namespace walk {

namespace {

constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";

std::string hex(const Colour& c) {
  return fmt::format("#{:06x}", c.hex());
}

std::string px(double v) {
  return fmt::sprintf("%.2f", v);
}

std::string number(const char* format, double v) {
  return fmt::sprintf(format, v);
}

// ` name="value"`, or nothing for an empty value.
std::string attribute(const char* name, const std::string& value) {
  return value.empty() ? std::string() : fmt::format(" {}=\"{}\"", name, xml_escape(value));
}

std::string dash_attribute(const Dashes& dash) {
  if (dash.empty()) return {};
  std::string list;
  for (size_t i = 0; i < dash.size(); ++i) list += (i ? " " : "") + number("%g", dash[i]);
  return " stroke-dasharray=\"" + list + "\"";
}

std::string opacity_attribute(float opacity) {
  return opacity < 1.0f ? " opacity=\"" + number("%g", opacity) + "\"" : std::string();
}

std::string outline_attributes(const std::optional<Colour>& outline, double width) {
  return outline ? " stroke=\"" + hex(*outline) + "\" stroke-width=\"" + number("%g", width) + "\""
                 : std::string();
}

// Each mark as its element, spelt as the drawing says.
struct ElementWriter {
  const SvgSpelling& spelling;
  std::string& out;

  std::string stroke(const Colour& colour, double width) const {
    return " stroke=\"" + hex(colour) + "\" stroke-width=\"" +
           number(spelling.stroke_width, width) + "\"";
  }

  void operator()(const Rect& r) const {
    out += "<rect x=\"" + px(r.x) + "\" y=\"" + px(r.y) + "\" width=\"" + px(r.w) + "\" height=\"" +
           px(r.h) + "\" fill=\"" + (r.fill ? hex(*r.fill) : "none") + "\"" +
           outline_attributes(r.outline, r.outline_width) + opacity_attribute(r.opacity) + "/>\n";
  }
  void operator()(const Line& l) const {
    out += "<line" + attribute("class", l.css_class) + " x1=\"" + px(l.a.x()) + "\" y1=\"" +
           px(l.a.y()) + "\" x2=\"" + px(l.b.x()) + "\" y2=\"" + px(l.b.y()) + "\"" +
           stroke(l.colour, l.width) + (l.round_ends ? " stroke-linecap=\"round\"" : "") +
           opacity_attribute(l.opacity) + dash_attribute(l.dash) + "/>\n";
  }
  void operator()(const Polyline& l) const {
    std::string points;
    for (size_t i = 0; i < l.points.size(); ++i) {
      if (i && !spelling.points_first) points += ' ';
      points += px(l.points[i].x()) + "," + px(l.points[i].y());
      if (spelling.points_first) points += ' ';
    }
    out += "<polyline";
    if (spelling.points_first) out += " points=\"" + points + "\"";
    out += " fill=\"none\"" + stroke(l.colour, l.width) + " stroke-linejoin=\"round\"";
    if (!spelling.points_first) out += " stroke-linecap=\"butt\"";
    out += dash_attribute(l.dash) + opacity_attribute(l.opacity) + attribute("class", l.css_class);
    if (!spelling.points_first) out += " points=\"" + points + "\"";
    out += "/>\n";
  }
  void operator()(const Circle& c) const {
    out += "<circle cx=\"" + px(c.centre.x()) + "\" cy=\"" + px(c.centre.y()) + "\" r=\"" +
           px(c.radius) + "\" fill=\"" + hex(c.fill) + "\"" +
           outline_attributes(c.outline, c.outline_width) + opacity_attribute(c.opacity) +
           attribute("class", c.css_class) + "/>\n";
  }
  void operator()(const Arc& a) const {
    const Vec2 from = a.centre + a.radius * a.from, to = a.centre + a.radius * a.to;
    const double cross = a.from.x() * a.to.y() - a.from.y() * a.to.x();
    out += "<path d=\"M " + px(from.x()) + " " + px(from.y()) + " A " + px(a.radius) + " " +
           px(a.radius) + " 0 0 " + (cross > 0 ? "1" : "0") + " " + px(to.x()) + " " + px(to.y()) +
           "\" fill=\"none\"" + stroke(a.colour, a.width) + attribute("class", a.css_class) +
           "/>\n";
  }
  void operator()(const Text& t) const {
    const char* anchor = t.anchor == TextAnchor::Start    ? "start"
                         : t.anchor == TextAnchor::Middle ? "middle"
                                                          : "end";
    const std::string fill = " fill=\"" + hex(t.colour) + "\"";
    const std::string text_anchor = std::string(" text-anchor=\"") + anchor + "\"";
    out += "<text x=\"" + px(t.at.x()) + "\" y=\"" + px(t.at.y()) + "\" font-size=\"" +
           number(spelling.font_size, t.size) + "\"" +
           (spelling.fill_before_anchor ? fill + text_anchor : text_anchor + fill);
    if (t.halo) {
      out +=
          " stroke=\"#ffffff\" stroke-width=\"4\" stroke-linejoin=\"round\" "
          "paint-order=\"stroke\"";
    }
    if (t.bold) out += " font-weight=\"bold\"";
    if (t.italic) out += " font-style=\"italic\"";
    out += attribute("class", t.css_class) + ">" + xml_escape(t.text) + "</text>\n";
  }
  void operator()(const GroupStart& g) const {
    out += "<g";
    for (const auto& [name, value] : g.attributes) out += attribute(name.c_str(), value);
    out += ">\n";
  }
  void operator()(const GroupEnd&) const { out += "</g>\n"; }
  void operator()(const ClipRect& c) const {
    out += "<clipPath id=\"" + xml_escape(c.id) + "\"><rect x=\"" + px(c.x) + "\" y=\"" + px(c.y) +
           "\" width=\"" + px(c.w) + "\" height=\"" + px(c.h) + "\"/></clipPath>\n";
  }
  void operator()(const SvgMarkup& m) const { out += m.svg; }
};

}  // namespace

std::string to_svg(const Drawing& drawing) {
  std::string out;
  if (drawing.spelling.xml_declaration) out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"{2}\">\n",
      drawing.width, drawing.height, kFont);
  out += "<rect width=\"100%\" height=\"100%\" fill=\"" + hex(drawing.background) + "\"/>\n";
  const ElementWriter write{drawing.spelling, out};
  for (const Mark& mark : drawing.marks) std::visit(write, mark);
  out += "</svg>\n";
  return out;
}

}  // namespace walk
