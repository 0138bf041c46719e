// The one SVG writer: each mark as its element, in the order drawn, spelt as the drawing's
// SvgSpelling says (the plot's and the handout's, which differ in a few places).
#include <catch2/catch.hpp>

#include <string>

#include "solver/io/drawing.h"
#include "solver/io/svg_writer.h"

namespace walk {

TEST_CASE("a colour given in hex comes back as the same six digits", "[svg]") {
  for (const Rgb hex : {0x000000u, 0xffffffu, 0x3c6ea8u, 0x010203u, 0xfefdfcu}) {
    CHECK(Colour(hex).hex() == hex);
  }
}

TEST_CASE("the SVG writer writes each mark in order, spelt as the drawing says", "[svg]") {
  Drawing d;
  d.width = 40;
  d.height = 30;
  d.add(Rect{1, 2, 3, 4, Rgb{0x102030}});
  d.add(Polyline{{{0, 0}, {10, 5}}, Rgb{0xff0000}, 2.4, {9, 5}});
  d.add(Text{{5, 6}, "a < b", 12, Rgb{0x444444}, TextAnchor::End, true});
  const std::string plot = to_svg(d);
  CHECK(plot.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "));
  CHECK(plot.find("width=\"40\" height=\"30\" viewBox=\"0 0 40 30\"") != std::string::npos);
  const size_t rect =
      plot.find("<rect x=\"1.00\" y=\"2.00\" width=\"3.00\" height=\"4.00\" fill=\"#102030\"/>\n");
  const size_t line = plot.find(
      "<polyline fill=\"none\" stroke=\"#ff0000\" stroke-width=\"2.4\" stroke-linejoin=\"round\" "
      "stroke-linecap=\"butt\" stroke-dasharray=\"9 5\" points=\"0.00,0.00 10.00,5.00\"/>\n");
  const size_t text = plot.find(
      "<text x=\"5.00\" y=\"6.00\" font-size=\"12\" fill=\"#444444\" text-anchor=\"end\" "
      "font-weight=\"bold\">a &lt; b</text>\n");
  REQUIRE(rect != std::string::npos);
  REQUIRE(line != std::string::npos);
  REQUIRE(text != std::string::npos);
  CHECK((rect < line && line < text));
  CHECK(plot.ends_with("</svg>\n"));

  // The handout's spelling of the same marks.
  d.spelling = kHandoutSpelling;
  const std::string handout = to_svg(d);
  CHECK(handout.starts_with("<svg "));
  CHECK(
      handout.find("<polyline points=\"0.00,0.00 10.00,5.00 \" fill=\"none\" stroke=\"#ff0000\" "
                   "stroke-width=\"2.40\" stroke-linejoin=\"round\" stroke-dasharray=\"9 5\"/>") !=
      std::string::npos);
  CHECK(handout.find("<text x=\"5.00\" y=\"6.00\" font-size=\"12.0\" text-anchor=\"end\" "
                     "fill=\"#444444\" font-weight=\"bold\">") != std::string::npos);
}

TEST_CASE("the SVG writer draws lines, circles, arcs, groups and their attributes", "[svg]") {
  Drawing d;
  d.width = d.height = 100;
  d.spelling = kHandoutSpelling;
  d.add(GroupStart{{{"class", "panel"}, {"data-frame", "3"}}});
  d.add(ClipRect{"panel1", 0, 0, 50, 50});
  d.add(Line{{0, 0}, {1, 1}, Rgb{0x222222}, 3.5, {}, true, 1.0f, "thigh"});
  d.add(Line{{0, 0}, {1, 1}, Rgb{0x222222}, 1.0, {}, false, 0.7f});
  d.add(Circle{{5, 5}, 5.5, Rgb{0xffffff}, 1.0f, Rgb{0x222222}, 2.0, "hinge"});
  d.add(Arc{{0, 0}, 10, {1, 0}, {0, 1}, Rgb{0xc0392b}, 2.0, "arc theta"});
  d.add(GroupEnd{});
  const std::string svg = to_svg(d);
  for (const char* element :
       {"<g class=\"panel\" data-frame=\"3\">\n",
        "<clipPath id=\"panel1\"><rect x=\"0.00\" y=\"0.00\" width=\"50.00\" "
        "height=\"50.00\"/></clipPath>\n",
        "<line class=\"thigh\" x1=\"0.00\" y1=\"0.00\" x2=\"1.00\" y2=\"1.00\" stroke=\"#222222\" "
        "stroke-width=\"3.50\" stroke-linecap=\"round\"/>\n",
        "stroke-width=\"1.00\" opacity=\"0.7\"/>\n",
        "<circle cx=\"5.00\" cy=\"5.00\" r=\"5.50\" fill=\"#ffffff\" stroke=\"#222222\" "
        "stroke-width=\"2\" class=\"hinge\"/>\n",
        "<path d=\"M 10.00 0.00 A 10.00 10.00 0 0 1 0.00 10.00\" fill=\"none\" stroke=\"#c0392b\" "
        "stroke-width=\"2.00\" class=\"arc theta\"/>\n",
        "</g>\n</svg>\n"}) {
    INFO(element);
    CHECK(svg.find(element) != std::string::npos);
  }
}

}  // namespace walk
