// Piecewise-constant distributions (pbrt's PiecewiseConstant1D/2D), sampled by inverting
// the CDF so stratified and low-discrepancy numbers stay stratified after the mapping. The
// sky is importance sampled through one of these, built from its radiance on a grid.
#pragma once

#include <vector>

#include "raytrace/math.h"

namespace walk::rt {

class Distribution1D {
 public:
  explicit Distribution1D(std::vector<float> weights);  // weights ≥ 0, at least one
  // A continuous sample in [0,1); *pdf is the density there, *index the cell.
  float sample(float u, float* pdf, int* index) const;
  float pdf(float x) const;  // density at x in [0,1)
  float integral() const { return integral_; }
  int size() const { return static_cast<int>(weights_.size()); }
  const std::vector<float>& cdf() const { return cdf_; }
  const std::vector<float>& inverse_width() const { return inverse_width_; }
  const std::vector<int>& guide() const { return guide_; }

 private:
  std::vector<float> weights_, cdf_;
  std::vector<float> density_, inverse_width_;  // per cell: weight / integral, 1 / CDF step
  // guide_[k]: the cell holding u = k/(4n). Inversion starts there and walks a cell or two,
  // instead of a binary search whose unpredictable branches cost more than the rest of
  // a sky sample.
  std::vector<int> guide_;
  float inverse_size_;  // 1/n: a multiply where sampling would divide
  float integral_ = 0.0f;
};

// A density on [0,1)²: rows (v) chosen by their sums, then a column (u) within the row.
class Distribution2D {
 public:
  Distribution2D(const std::vector<float>& weights, int width, int height);
  Vec2f sample(const Vec2f& u, float* pdf) const;
  float pdf(const Vec2f& p) const;

 private:
  Distribution1D marginal_;
  int width_, height_;
  float inverse_width_count_;   // 1/width
  std::vector<float> density_;  // per cell, for pdf() and sample(): one lookup
  // The rows' conditional tables, flat and row after row (no per-row vectors to chase):
  // CDFs (width + 1 each), 1 / CDF step (width each), guides (4 width each).
  std::vector<float> row_cdf_, row_inverse_width_;
  std::vector<int> row_guide_;
};

}  // namespace walk::rt
