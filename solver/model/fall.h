// How fast the body falls in State 3: the angle α of the stance leg with the ground.
//
//  * quadratic — the seed's eq. (8): α = c₂t² + c₁t + c₀, t = 0, dt, …, N·dt.
//  * pendulum  — what eq. (8) stands in for: the whole figure as one rigid body rotating
//    about the stance foot under gravity (docs/fall.md). With I the moment of inertia
//    about the foot and M·r the first moment of mass (total mass times the height of the
//    centre of mass above the foot, when upright),
//        I α'' = −g · M r · cos α,          α(0) = c₀,  α'(0) = c₁,
//    so eq. (8) is this motion's Taylor series to second order when c₂ = α''(0)/2.
//    Integrated with classical Runge–Kutta (RK4) in kSubsteps sub-steps per frame; the
//    energy ½Iα'² + g·M r·sin α is conserved to better than 1e-9 relative.
#pragma once

#include <string>
#include <vector>

#include "solver/base/enum_names.h"
#include "solver/model/params.h"

namespace walk {

enum class FallModel { Quadratic, Pendulum };
inline constexpr EnumTable<FallModel, 2> kFallModelNames{
    {{FallModel::Quadratic, "quadratic"}, {FallModel::Pendulum, "pendulum"}}};
const char* fall_model_name(FallModel model);
FallModel parse_fall_model(const std::string& name);  // throws InputError

// eq. (8), in radians (c₀, c₁, c₂ are stored in rad, rad/s, rad/s²).
inline double quadratic_alpha(const Params& p, double t) {
  return p.c2 * t * t + p.c1 * t + p.c0;
}

// The figure's mass distribution about the stance foot, frozen in the rest pose: the body
// a solid sphere of radius w at the hip (height 2L), each leg a uniform rod from 0 to 2L.
struct PendulumBody {
  double inertia;  // I about the foot, kg·m²
  double moment;   // M·r: Σ mᵢ·(height of mᵢ's centre), kg·m
  double gravity;  // m/s²
};
PendulumBody pendulum_body(const Params& p);

struct FallState {
  double alpha;  // rad
  double omega;  // dα/dt, rad/s
};

inline constexpr int kPendulumSubsteps = 64;

// One frame (dt) of the pendulum, by RK4 in kPendulumSubsteps sub-steps.
FallState pendulum_advance(const PendulumBody& body, FallState state, double dt);
double pendulum_energy(const PendulumBody& body, const FallState& state);

// α at t = 0, dt, …, N·dt for the chosen model (N + 1 values).
std::vector<double> fall_angles(const Params& p, FallModel model);

}  // namespace walk
