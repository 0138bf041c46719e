// The one metric ruler: which ticks a ruler of the walk's x draws and which it numbers,
// for every ruler the programs draw (the class view's side view, the strip's plate, the
// handout's Muybridge plate). A tick every tenth of a metre; the numbered ones every 0.5,
// 1, 2, 5, 10, 20 … m, the first step at which the numbers fit. Counted in whole tenths,
// so 0.5 m steps add up exactly.
#pragma once

#include <functional>

namespace walk {

struct MetricRuler {
  long first = 0, last = -1;  // the ticks, in tenths of a metre
  long numbered_every = 5;    // tenths from one numbered tick to the next
  bool numbered(long tenth) const { return tenth % numbered_every == 0; }
  static double metres(long tenths) { return static_cast<double>(tenths) / 10.0; }
};

// The tenths of a metre in [from, to] (m, either order), numbered at the first step of
// 0.5, 1, 2, 5, 10, 20 … m that `numbers_fit` accepts (given the ruler with that step), or
// every `most` m when none up to it does.
MetricRuler metric_ruler(double from, double to, double most,
                         const std::function<bool(const MetricRuler&)>& numbers_fit);

}  // namespace walk
