#include "solver/model/pseudo_inverse.h"

#include <cmath>
#include <limits>

namespace walk {

namespace {
// The factors D⁺ of either inverse: 1/σᵢ above the threshold (λ = 0), or σᵢ/(σᵢ² + λ²).
Vec2 inverse_singular_values(const Svd2& svd, double relative_threshold, double lambda) {
  Vec2 inverse = Vec2::Zero();
  const double cutoff = relative_threshold * svd.sigma[0];
  for (int i = 0; i < 2; ++i) {
    const double sigma = svd.sigma[i];
    if (lambda > 0) {
      const double denominator = sigma * sigma + lambda * lambda;
      inverse[i] = denominator > 0 ? sigma / denominator : 0.0;
    } else if (sigma > cutoff && sigma > 0) {
      inverse[i] = 1.0 / sigma;
    }
  }
  return inverse;
}
}  // namespace

NormalEigen normal_eigen(const Mat2& M) {
  // MᵀM = [[p, q], [q, r]]: λ₀ = (p + r)/2 + √(((p − r)/2)² + q²) is its larger eigenvalue
  // (σ₀²), and λ₁ = det(MᵀM)/λ₀ = det(M)²/λ₀ the smaller (σ₁²).
  const double p = M.col(0).squaredNorm(), r = M.col(1).squaredNorm();
  const double q = M.col(0).dot(M.col(1));
  const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  const double half_gap = (p - r) / 2;
  const double lambda0 = (p + r) / 2 + std::sqrt(half_gap * half_gap + q * q);
  NormalEigen e;
  e.sigma0_sq = lambda0;
  e.sigma1_sq = lambda0 > 0 ? det * det / lambda0 : 0.0;
  const Vec2 v = half_gap >= 0 ? Vec2(lambda0 - r, q) : Vec2(q, lambda0 - p);
  const double length_sq = v.squaredNorm();
  e.v0 = length_sq > 0 ? Vec2(v / std::sqrt(length_sq)) : Vec2(1.0, 0.0);
  return e;
}

Vec2 apply_pseudo_inverse(const Mat2& M, const NormalEigen& e, const Vec2& b,
                          double relative_threshold, double lambda) {
  const Vec2 mtb = M.transpose() * b;
  const Vec2 v1{-e.v0.y(), e.v0.x()};
  const double lambda_sq = lambda * lambda;
  const double cutoff = relative_threshold * relative_threshold * e.sigma0_sq;
  Vec2 result = Vec2::Zero();
  if (lambda > 0 || e.sigma0_sq > 0) {
    const double d0 = e.sigma0_sq + lambda_sq;
    if (d0 > 0) result += e.v0 * (e.v0.dot(mtb) / d0);
  }
  if (lambda > 0 || (e.sigma1_sq > cutoff && e.sigma1_sq > 0)) {
    const double d1 = e.sigma1_sq + lambda_sq;
    if (d1 > 0) result += v1 * (v1.dot(mtb) / d1);
  }
  return result;
}

Svd2 svd2(const Mat2& M) {
  // The right singular vectors are the eigenvectors of the symmetric MᵀM and σᵢ² its
  // eigenvalues (normal_eigen above: no angles, no trig). σ₁ = |det M|/σ₀ from σ₀σ₁ = |det M|
  // stays accurate where a difference of eigenvalues would cancel to rounding noise.
  const NormalEigen e = normal_eigen(M);
  const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  Svd2 svd;
  svd.sigma[0] = std::sqrt(e.sigma0_sq);
  svd.sigma[1] = svd.sigma[0] > 0 ? std::abs(det) / svd.sigma[0] : 0.0;
  svd.V.col(0) = e.v0;
  svd.V.col(1) = Vec2(-e.v0.y(), e.v0.x());
  // uᵢ = M vᵢ / σᵢ; u₁ ⟂ u₀ with the orientation det(M) gives (also when σ₁ = 0).
  const Vec2 u0 = svd.sigma[0] > 0 ? Vec2(M * e.v0 / svd.sigma[0]) : Vec2(1.0, 0.0);
  svd.U.col(0) = u0;
  svd.U.col(1) = (det < 0 ? -1.0 : 1.0) * Vec2(-u0.y(), u0.x());
  return svd;
}

double condition_number(const Svd2& svd) {
  if (svd.sigma[1] <= 0) return std::numeric_limits<double>::infinity();
  return svd.sigma[0] / svd.sigma[1];
}

Mat2 pseudo_inverse(const Svd2& svd, double relative_threshold) {
  return svd.V * inverse_singular_values(svd, relative_threshold, 0.0).asDiagonal() *
         svd.U.transpose();
}

Mat2 damped_inverse(const Svd2& svd, double lambda) {
  return svd.V * inverse_singular_values(svd, 0.0, lambda).asDiagonal() * svd.U.transpose();
}

}  // namespace walk
