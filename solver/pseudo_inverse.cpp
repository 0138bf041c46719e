#include "pseudo_inverse.h"

#include <cmath>
#include <limits>

namespace walk {

namespace {
Mat2 rotation(double angle) {
  Mat2 R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}
}  // namespace

Svd2 svd2(const Mat2& M) {
  // Write M = [[E + F, G − H], [G + H, E − F]]: a rotation-like part (E, H) and a
  // reflection-like part (F, G). Then M = R(φ) · diag(Q + R, Q − R) · R(θ) with
  // Q = |(E, H)|, R = |(F, G)|, and the angles below.
  const double E = (M(0, 0) + M(1, 1)) / 2, F = (M(0, 0) - M(1, 1)) / 2;
  const double G = (M(1, 0) + M(0, 1)) / 2, H = (M(1, 0) - M(0, 1)) / 2;
  const double Q = std::hypot(E, H), R = std::hypot(F, G);
  const double a1 = std::atan2(G, F), a2 = std::atan2(H, E);
  const double theta = (a2 - a1) / 2, phi = (a2 + a1) / 2;
  Svd2 svd;
  svd.U = rotation(phi);
  svd.V = rotation(-theta);  // Vᵀ = R(θ)
  // σ₀σ₁ = |det M|: dividing the determinant by σ₀ keeps a tiny σ₁ accurate where
  // Q − R would cancel to rounding noise.
  const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  const double sigma0 = Q + R;
  svd.sigma = {sigma0, sigma0 > 0 ? std::abs(det) / sigma0 : 0.0};
  if (Q - R < 0) svd.U.col(1) = -svd.U.col(1);  // a reflection: move the sign into U
  return svd;
}

double condition_number(const Svd2& svd) {
  if (svd.sigma[1] <= 0) return std::numeric_limits<double>::infinity();
  return svd.sigma[0] / svd.sigma[1];
}

Mat2 pseudo_inverse(const Svd2& svd, double relative_threshold) {
  Vec2 inverse = Vec2::Zero();
  const double cutoff = relative_threshold * svd.sigma[0];
  for (int i = 0; i < 2; ++i) {
    if (svd.sigma[i] > cutoff && svd.sigma[i] > 0) inverse[i] = 1.0 / svd.sigma[i];
  }
  return svd.V * inverse.asDiagonal() * svd.U.transpose();
}

Mat2 damped_inverse(const Svd2& svd, double lambda) {
  Vec2 inverse;
  for (int i = 0; i < 2; ++i) {
    const double denominator = svd.sigma[i] * svd.sigma[i] + lambda * lambda;
    inverse[i] = denominator > 0 ? svd.sigma[i] / denominator : 0.0;
  }
  return svd.V * inverse.asDiagonal() * svd.U.transpose();
}

}  // namespace walk
