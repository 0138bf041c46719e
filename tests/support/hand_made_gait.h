// A natural walk's contacts made by hand, for the gait measures' tests: 400 frames of
// 0.01 s, 100 a cycle (1 s); in each cycle the right foot is down for [0, 60 %) and the
// left for [50 %, 100 %) and [0, 10 %): right heel strikes at frames 100, 200 and 300, both
// feet down 20 % of the time. Joints and angles are left for each test to fill in.
#pragma once

#include <cmath>

#include "solver/model/timeline.h"

namespace walk::testing {

inline Timeline hand_made_gait() {
  Timeline tl;
  tl.spec.figure = FigureKind::Stick;
  tl.spec.gait = Gait::Natural;
  tl.spec.steps = 6;
  tl.spec.params.dt = 0.01;
  tl.spec.params.gravity = 9.81;
  for (int i = 0; i < 400; ++i) {
    Frame f;
    f.index = i;
    f.time = i * 0.01;
    const double c = std::fmod(i / 100.0, 1.0);
    f.contact_right = c < 0.6 ? Contact::Flat : Contact::Swing;
    f.contact_left = (c >= 0.5 || c < 0.1) ? Contact::Flat : Contact::Swing;
    tl.frames.push_back(f);
  }
  return tl;
}

}  // namespace walk::testing
