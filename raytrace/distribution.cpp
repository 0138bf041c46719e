#include "raytrace/distribution.h"

#include <numeric>

namespace walk::rt {

Distribution1D::Distribution1D(std::vector<float> weights)
    : weights_(std::move(weights)), inverse_size_(1.0f / static_cast<float>(weights_.size())) {
  const int n = size();
  cdf_.assign(n + 1, 0.0f);
  for (int i = 0; i < n; ++i) cdf_[i + 1] = cdf_[i] + weights_[i] / static_cast<float>(n);
  integral_ = cdf_[n];
  for (int i = 1; i <= n; ++i) {
    // An all-zero row samples uniformly rather than dividing by zero.
    cdf_[i] =
        integral_ > 0.0f ? cdf_[i] / integral_ : static_cast<float>(i) / static_cast<float>(n);
  }
  cdf_[n] = 1.0f;
  density_.resize(n);
  inverse_width_.resize(n);
  for (int i = 0; i < n; ++i) {
    density_[i] = integral_ > 0.0f ? weights_[i] / integral_ : 1.0f;
    const float width = cdf_[i + 1] - cdf_[i];
    inverse_width_[i] = width > 0.0f ? 1.0f / width : 0.0f;
  }
  guide_.resize(size_t(4) * n);
  int cell = 0;
  for (int k = 0; k < 4 * n; ++k) {
    const float u = static_cast<float>(k) / static_cast<float>(4 * n);
    while (cell < n - 1 && cdf_[cell + 1] <= u) ++cell;
    guide_[k] = cell;
  }
}

float Distribution1D::sample(float u, float* pdf, int* index) const {
  const int n = size();
  // The cell i with cdf[i] <= u < cdf[i+1] (the first such, skipping empty cells).
  int i = guide_[std::clamp(static_cast<int>(u * static_cast<float>(4 * n)), 0, 4 * n - 1)];
  while (i < n - 1 && cdf_[i + 1] <= u) ++i;
  const float offset = std::min((u - cdf_[i]) * inverse_width_[i], 0x1.fffffep-1f);
  if (pdf) *pdf = density_[i];
  if (index) *index = i;
  return std::min((static_cast<float>(i) + offset) * inverse_size_, 0x1.fffffep-1f);
}

float Distribution1D::pdf(float x) const {
  const int i = std::clamp(static_cast<int>(x * static_cast<float>(size())), 0, size() - 1);
  return density_[i];
}

namespace {
std::vector<float> row_sums(const std::vector<float>& weights, int width, int height) {
  std::vector<float> sums(height);
  for (int y = 0; y < height; ++y) {
    const auto row = weights.begin() + static_cast<ptrdiff_t>(y) * width;
    sums[y] = std::accumulate(row, row + width, 0.0f) / static_cast<float>(width);
  }
  return sums;
}
}  // namespace

Distribution2D::Distribution2D(const std::vector<float>& weights, int width, int height)
    : marginal_(row_sums(weights, width, height)),
      width_(width),
      height_(height),
      inverse_width_count_(1.0f / static_cast<float>(width)) {
  density_.resize(size_t(width) * height);
  row_cdf_.reserve(size_t(width + 1) * height);
  row_inverse_width_.reserve(size_t(width) * height);
  row_guide_.reserve(size_t(4) * width * height);
  for (int y = 0; y < height; ++y) {
    const auto begin = weights.begin() + static_cast<ptrdiff_t>(y) * width;
    const Distribution1D row(std::vector<float>(begin, begin + width));
    for (int x = 0; x < width; ++x) {
      density_[size_t(y) * width + x] =
          marginal_.pdf((static_cast<float>(y) + 0.5f) / static_cast<float>(height)) *
          row.pdf((static_cast<float>(x) + 0.5f) / static_cast<float>(width));
    }
    row_cdf_.insert(row_cdf_.end(), row.cdf().begin(), row.cdf().end());
    row_inverse_width_.insert(row_inverse_width_.end(), row.inverse_width().begin(),
                              row.inverse_width().end());
    row_guide_.insert(row_guide_.end(), row.guide().begin(), row.guide().end());
  }
}

Vec2f Distribution2D::sample(const Vec2f& u, float* pdf) const {
  int row;
  const float v = marginal_.sample(u.y, nullptr, &row);
  // Distribution1D::sample on the row's slice of the flat tables.
  const int n = width_;
  const float* cdf = &row_cdf_[size_t(row) * (n + 1)];
  const float* inverse_width = &row_inverse_width_[size_t(row) * n];
  const int* guide = &row_guide_[size_t(row) * 4 * n];
  int i = guide[std::clamp(static_cast<int>(u.x * static_cast<float>(4 * n)), 0, 4 * n - 1)];
  while (i < n - 1 && cdf[i + 1] <= u.x) ++i;
  const float offset = std::min((u.x - cdf[i]) * inverse_width[i], 0x1.fffffep-1f);
  // The joint density of the cell is the product of the marginal's and the row's.
  *pdf = density_[size_t(row) * n + i];
  return {std::min((static_cast<float>(i) + offset) * inverse_width_count_, 0x1.fffffep-1f), v};
}

float Distribution2D::pdf(const Vec2f& p) const {
  const int x = std::clamp(static_cast<int>(p.x * static_cast<float>(width_)), 0, width_ - 1);
  const int y = std::clamp(static_cast<int>(p.y * static_cast<float>(height_)), 0, height_ - 1);
  return density_[size_t(y) * width_ + x];
}

}  // namespace walk::rt
