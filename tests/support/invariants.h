// DESIGN's invariants of every timeline, as one checker the tests share.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "solver/model/input_error.h"
#include "solver/model/pose.h"
#include "solver/model/state_machine.h"
#include "solver/model/timeline.h"

namespace walk::testing {

// Largest change of any joint angle between consecutive frames that the invariants allow.
// A frame moves the leg by |δp| ≈ (distance)/N; with N ≥ 5 and targets within 2L, no joint
// needs more than a few tens of degrees per frame.
inline constexpr double kMaxAngleStep = radians(45);

inline bool finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

inline void check_invariants(const Timeline& tl) {
  const Params& p = tl.spec.params;
  const double ground_tolerance = 1e-9 * p.L;
  for (size_t i = 0; i < tl.frames.size(); ++i) {
    const Frame& f = tl.frames[i];
    INFO("frame " << f.index << " state " << state_name(f.state) << " step " << f.step);
    for (const Vec3& j : f.joints) REQUIRE(finite(j));
    REQUIRE(std::isfinite(f.pose.right.theta));
    REQUIRE(std::isfinite(f.pose.left.theta));
    // The knee bends only backward and within its range.
    for (const LegAngles& leg : {f.pose.right, f.pose.left}) {
      REQUIRE(leg.zeta >= 0.0);
      REQUIRE(leg.zeta <= p.zeta_max + 1e-12);
    }
    // No foot below the ground.
    REQUIRE(at(f.joints, Joint::FootR).y() >= -ground_tolerance);
    REQUIRE(at(f.joints, Joint::FootL).y() >= -ground_tolerance);
    if (i == 0) continue;
    const Frame& g = tl.frames[i - 1];
    REQUIRE(f.index == g.index + 1);
    // A foot planted in both frames does not slide.
    if (f.planted_right && g.planted_right) {
      REQUIRE((at(f.joints, Joint::FootR) - at(g.joints, Joint::FootR)).norm() <= 1e-9 * p.L);
    }
    if (f.planted_left && g.planted_left) {
      REQUIRE((at(f.joints, Joint::FootL) - at(g.joints, Joint::FootL)).norm() <= 1e-9 * p.L);
    }
    // Consecutive frames differ by a bounded angle.
    const double angles[] = {f.pose.right.theta - g.pose.right.theta,
                             f.pose.right.zeta - g.pose.right.zeta,
                             f.pose.left.theta - g.pose.left.theta,
                             f.pose.left.zeta - g.pose.left.zeta, f.pose.pitch - g.pose.pitch};
    for (double d : angles) REQUIRE(std::abs(d) <= kMaxAngleStep);
  }
}

// A random parameter set that is valid for the figure (validate_walk accepts it). Draws
// until one passes; the ranges are wide enough to reach the edges of the reachable set.
inline WalkSpec random_spec(std::mt19937& rng, FigureKind figure, IkMode ik, FallModel fall) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    WalkSpec spec;
    spec.figure = figure;
    spec.ik = ik;
    spec.fall = fall;
    spec.params = default_params(figure);
    Params& p = spec.params;
    p.L = 0.3 + 0.5 * U(rng);
    p.w = 0.25 * p.L + 0.5 * p.L * U(rng);
    p.a = 1.5 * p.w * U(rng);
    p.theta1 = radians(10 + 60 * U(rng));
    p.s = p.L * (0.2 + 1.2 * U(rng));
    p.N = 5 + static_cast<int>(60 * U(rng));
    p.dt = 0.005 + 0.04 * U(rng);
    const double T = p.N * p.dt;
    // A fall to α₁ between 50° and 89°, split at random between c1 and c2.
    const double drop = radians(1 + 39 * U(rng));
    const double share = U(rng);
    p.c1 = -share * drop / T;
    p.c2 = -(1 - share) * drop / (T * T);
    p.dtheta4 = radians(0.2 + 3 * U(rng));
    p.clearance = 0.2 * p.L * U(rng);
    spec.steps = 1 + static_cast<int>(10 * U(rng)) % 10;
    try {
      validate_walk(spec);
      return spec;
    } catch (const InputError&) {
    }
  }
  FAIL("no valid random parameter set found");
  return {};
}

}  // namespace walk::testing
