// The closed-form 2×2 SVD and the pseudo-inverse M⁺ = V D⁺ Uᵀ of the seed's §4.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <random>

#include "solver/model/pseudo_inverse.h"

using namespace walk;

TEST_CASE("svd2 reconstructs M and matches Eigen's JacobiSVD singular values") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int n = 0; n < 10000; ++n) {
    Mat2 M;
    M << u(rng), u(rng), u(rng), u(rng);
    if (n % 10 == 0) M.col(1) = 0.5 * M.col(0);  // rank 1 now and then
    const Svd2 svd = svd2(M);
    REQUIRE((svd.U * svd.sigma.asDiagonal() * svd.V.transpose() - M).norm() <=
            1e-12 * (1 + M.norm()));
    REQUIRE((svd.U.transpose() * svd.U - Mat2::Identity()).norm() < 1e-12);
    REQUIRE((svd.V.transpose() * svd.V - Mat2::Identity()).norm() < 1e-12);
    REQUIRE(svd.sigma[0] >= svd.sigma[1]);
    REQUIRE(svd.sigma[1] >= 0.0);
    const Eigen::JacobiSVD<Mat2> reference(M);
    REQUIRE((svd.sigma - reference.singularValues()).norm() <= 1e-12 * (1 + M.norm()));
  }
}

TEST_CASE("the pseudo-inverse satisfies the four Moore-Penrose conditions") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int n = 0; n < 2000; ++n) {
    Mat2 A;
    A << u(rng), u(rng), u(rng), u(rng);
    if (n % 2) A.row(1) = -1.5 * A.row(0);  // singular half the time
    const Mat2 P = pseudo_inverse(svd2(A), 1e-9);
    const double scale = 1 + A.norm() * P.norm();
    REQUIRE((A * P * A - A).norm() <= 1e-10 * scale * A.norm());
    REQUIRE((P * A * P - P).norm() <= 1e-10 * scale * (1 + P.norm()));
    REQUIRE(((A * P).transpose() - A * P).norm() <= 1e-10 * scale);
    REQUIRE(((P * A).transpose() - P * A).norm() <= 1e-10 * scale);
    if (n % 2 == 0 && std::abs(A.determinant()) > 1e-3) {
      REQUIRE((P - A.inverse()).norm() <= 1e-8 * (1 + A.inverse().norm()));
    }
  }
}

TEST_CASE("singular values below the threshold are treated as zero") {
  // diag(1, 1e-9): with threshold 1e-6 the second direction is dropped, with 1e-12 kept.
  Mat2 A = Mat2::Zero();
  A(0, 0) = 1.0;
  A(1, 1) = 1e-9;
  const Mat2 dropped = pseudo_inverse(svd2(A), 1e-6);
  const Mat2 kept = pseudo_inverse(svd2(A), 1e-12);
  CHECK(dropped(1, 1) == Approx(0.0).margin(1e-12));
  CHECK(kept(1, 1) == Approx(1e9).epsilon(1e-12));
  CHECK(dropped(0, 0) == Approx(1.0));
  // The zero matrix has the zero pseudo-inverse, not NaN.
  CHECK(pseudo_inverse(svd2(Mat2::Zero()), 1e-9).norm() == 0.0);
}

TEST_CASE("damped least squares equals J^T (J J^T + lambda^2 I)^-1") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-2, 2), l(0.01, 1.0);
  for (int n = 0; n < 2000; ++n) {
    Mat2 J;
    J << u(rng), u(rng), u(rng), u(rng);
    const double lambda = l(rng);
    const Mat2 expected =
        J.transpose() * (J * J.transpose() + lambda * lambda * Mat2::Identity()).inverse();
    REQUIRE((damped_inverse(svd2(J), lambda) - expected).norm() <= 1e-10 * (1 + expected.norm()));
  }
}

TEST_CASE("condition number is sigma0/sigma1, infinite when singular") {
  Mat2 A;
  A << 3, 0, 0, 0.5;
  CHECK(condition_number(svd2(A)) == Approx(6.0));
  A << 1, 2, 2, 4;
  CHECK(std::isinf(condition_number(svd2(A))));
}

TEST_CASE("the IK's normal-equations form gives the same M+ b and damped inverse") {
  // M⁺b = Σ vᵢ(vᵢ·Mᵀb)/σᵢ² must equal V D⁺ Uᵀ b from the full SVD, kept or dropped alike.
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-2, 2), l(0.01, 1.0);
  for (int n = 0; n < 5000; ++n) {
    Mat2 M;
    M << u(rng), u(rng), u(rng), u(rng);
    if (n % 3 == 0) M.col(1) = 0.7 * M.col(0);  // rank 1
    const Vec2 b{u(rng), u(rng)};
    const NormalEigen e = normal_eigen(M);
    const Vec2 expected = pseudo_inverse(svd2(M), 1e-8) * b;
    REQUIRE((apply_pseudo_inverse(M, e, b, 1e-8, 0.0) - expected).norm() <=
            1e-9 * (1 + expected.norm()));
    const double lambda = l(rng);
    const Vec2 damped = damped_inverse(svd2(M), lambda) * b;
    REQUIRE((apply_pseudo_inverse(M, e, b, 0.0, lambda) - damped).norm() <=
            1e-10 * (1 + damped.norm()));
    REQUIRE(is_rank_deficient(e, 1e-8) == (n % 3 == 0));
  }
}
