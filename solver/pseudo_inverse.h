// The pseudo-inverse of the seed's §4: decompose M = U D Vᵀ and take M⁺ = V D⁺ Uᵀ, where
// D⁺ inverts the singular values and sets the "nonsense" ones — those below a relative
// threshold — to 0. Damped least squares is the smooth alternative: D⁺ = σ / (σ² + λ²).
//
// Every Jacobian here is 2×2, so the SVD is done in closed form (no iterations): that is
// what makes an IK step cost tens of nanoseconds. tests/solver/pseudo_inverse_test.cpp
// checks it against Eigen's JacobiSVD.
#pragma once

#include "conventions.h"

namespace walk {

struct Svd2 {
  Mat2 U;      // left singular vectors (columns), a rotation or reflection
  Vec2 sigma;  // σ₀ ≥ σ₁ ≥ 0
  Mat2 V;      // right singular vectors (columns)
};

// M = U · diag(σ) · Vᵀ, in closed form.
Svd2 svd2(const Mat2& M);

// σ₀ / σ₁, or +infinity when σ₁ = 0.
double condition_number(const Svd2& svd);

// M⁺ = V D⁺ Uᵀ, with σᵢ < threshold · σ₀ treated as 0 (and everything 0 when σ₀ = 0).
Mat2 pseudo_inverse(const Svd2& svd, double relative_threshold);

// Damped least squares: V · diag(σᵢ / (σᵢ² + λ²)) · Uᵀ = Jᵀ (J Jᵀ + λ² I)⁻¹.
Mat2 damped_inverse(const Svd2& svd, double lambda);

// The factors D⁺ of either inverse: 1/σᵢ above the threshold (λ = 0), or σᵢ/(σᵢ² + λ²).
Vec2 inverse_singular_values(const Svd2& svd, double relative_threshold, double lambda);

// M⁺·b without forming M⁺: V · (D⁺ · (Uᵀ b)). This is the IK step's hot path.
inline Vec2 apply_inverse(const Svd2& svd, const Vec2& d_plus, const Vec2& b) {
  return svd.V * d_plus.cwiseProduct(svd.U.transpose() * b);
}

}  // namespace walk
