// Pearson's correlation of two curves sampled at the same points: how alike their shapes
// are, whatever their offsets and scales (the gait report's arm against thigh, the gait
// lab's curves against the norm's mean).
#pragma once

#include <span>

namespace walk {

// In [−1, 1]; 0 when either curve is constant (it has no shape to compare). The curves
// have the same length.
double correlation(std::span<const double> a, std::span<const double> b);

}  // namespace walk
