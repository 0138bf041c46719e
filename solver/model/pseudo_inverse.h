// The pseudo-inverse of the seed's §4: decompose M = U D Vᵀ and take M⁺ = V D⁺ Uᵀ, where
// D⁺ inverts the singular values and sets the "nonsense" ones — those below a relative
// threshold — to 0. Damped least squares is the smooth alternative: D⁺ = σ / (σ² + λ²).
//
// Every Jacobian here is 2×2, so the SVD is done in closed form (no iterations): that is
// what makes an IK step cost tens of nanoseconds. tests/solver/pseudo_inverse_test.cpp
// checks it against Eigen's JacobiSVD.
#pragma once

#include "solver/model/conventions.h"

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

// The same decomposition seen from MᵀM = V D² Vᵀ, which is all the IK step needs: since
// uᵢ = M vᵢ / σᵢ, M⁺b = Σ vᵢ (vᵢ · Mᵀb) / σᵢ² over the σᵢ kept — and the damped inverse is
// Σ vᵢ (vᵢ · Mᵀb) / (σᵢ² + λ²). No U, no σ itself: two square roots instead of five, which
// is what makes this the hot path (svd2 stays for the diagnostics and the tests).
struct NormalEigen {
  Vec2 v0;           // the first right singular vector (v₁ is v₀ turned by 90°)
  double sigma0_sq;  // σ₀²
  double sigma1_sq;  // σ₁² = det(M)² / σ₀²
};
NormalEigen normal_eigen(const Mat2& M);

// M⁺b (λ = 0, σᵢ < threshold·σ₀ dropped) or the damped (JᵀJ + λ²)⁻¹Jᵀb (λ > 0).
Vec2 apply_pseudo_inverse(const Mat2& M, const NormalEigen& e, const Vec2& b,
                          double relative_threshold, double lambda);

inline bool is_rank_deficient(const NormalEigen& e, double relative_threshold) {
  return e.sigma1_sq <= relative_threshold * relative_threshold * e.sigma0_sq;
}

}  // namespace walk
