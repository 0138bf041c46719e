// What the side view draws on the ground (issue 13): a metric ruler (a tick every 0.1 m, a
// number every 0.5 m or more, so that numbers never touch), a footprint for every plant of
// each foot in the walk, and this frame's contacts (which foot is on the ground, and how:
// heel, flat, toe). Footprints and contacts come from the frames' Contact flags.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "preview/camera.h"
#include "solver/io/drawing.h"
#include "solver/model/timeline.h"

namespace preview {

// One plant of a foot: the frames it stays on the ground and where it stands (x, m).
struct Footprint {
  walk::Side side;
  int first, last;      // frame indices, inclusive
  double x_from, x_to;  // heel to toe (the seed's point foot: its sphere's width)
};
// Every plant of both feet, in order of first frame. `foot_radius`: the seed's foot sphere.
std::vector<Footprint> footprints(const walk::Timeline& timeline, double foot_radius);

// Where a foot touches the ground now: its contact and the part of the foot that touches.
struct ContactMark {
  walk::Side side;
  walk::Contact contact;  // never Swing
  double x_from, x_to;
};
std::vector<ContactMark> contact_marks(const walk::Timeline& timeline, const walk::Frame& frame,
                                       double foot_radius);

// The ruler's ticks along x (m): every 0.1 m, and the numbered ones `label_step` apart,
// the smallest of 0.5, 1, 2, 5, 10 m whose numbers (`label_width` px wide at most) leave a
// gap of `gap` px at `px_per_metre`.
struct RulerTicks {
  std::vector<double> minor, numbered;
  double label_step = 0.5;
};
RulerTicks ruler_ticks(double x_from, double x_to, double px_per_metre, double label_width,
                       double gap);
std::string ruler_label(double x);  // "1.5 m"

// The ground marks of the side view in one view's pixels (origin top-left of the window):
// under the drawn ground's line (at `ground_height`, m), a lane of the right foot's prints
// and one of the left's, then the ruler; the contacts light up on the ground line.
struct SideMarks {
  walk::Drawing drawing;
  double ground_y = 0;      // the drawn ground's line, px
  double px_per_metre = 0;  // the view's scale
  RulerTicks ticks;
  std::vector<walk::Rect> number_boxes;  // where the ruler's numbers are drawn
  std::vector<ContactMark> contacts;     // this frame's
};
SideMarks side_marks(const walk::Timeline& timeline, size_t frame, const ViewMatrices& matrices,
                     const Viewport& viewport, int window_height, double ground_height, double px,
                     const std::function<double(std::string_view, double)>& measure);

}  // namespace preview
