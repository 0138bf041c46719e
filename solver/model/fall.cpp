#include "solver/model/fall.h"

#include <cmath>

#include "solver/base/input_error.h"

namespace walk {

const char* fall_model_name(FallModel model) {
  return name_of(kFallModelNames, model);
}

FallModel parse_fall_model(const std::string& name) {
  return parse_enum(kFallModelNames, name, "fall model");
}

PendulumBody pendulum_body(const Params& p) {
  const double hip = 2 * p.L;
  // Solid sphere: (2/5) m w² about its centre, moved to the foot by m·hip² (parallel axes).
  const double body_inertia = 0.4 * p.body_mass * p.w * p.w + p.body_mass * hip * hip;
  // A uniform rod of length 2L about its end: m (2L)² / 3; two legs.
  const double leg_inertia = 2 * p.leg_mass * hip * hip / 3;
  return {body_inertia + leg_inertia, p.body_mass * hip + 2 * p.leg_mass * p.L, p.gravity};
}

namespace {
// (α, ω)' = (ω, −g·M r·cos α / I)
FallState derivative(const PendulumBody& body, const FallState& s) {
  return {s.omega, -body.gravity * body.moment * std::cos(s.alpha) / body.inertia};
}
FallState add(const FallState& s, const FallState& d, double h) {
  return {s.alpha + h * d.alpha, s.omega + h * d.omega};
}
}  // namespace

FallState pendulum_advance(const PendulumBody& body, FallState state, double dt) {
  const double h = dt / kPendulumSubsteps;
  for (int i = 0; i < kPendulumSubsteps; ++i) {
    const FallState k1 = derivative(body, state);
    const FallState k2 = derivative(body, add(state, k1, h / 2));
    const FallState k3 = derivative(body, add(state, k2, h / 2));
    const FallState k4 = derivative(body, add(state, k3, h));
    state.alpha += h / 6 * (k1.alpha + 2 * k2.alpha + 2 * k3.alpha + k4.alpha);
    state.omega += h / 6 * (k1.omega + 2 * k2.omega + 2 * k3.omega + k4.omega);
  }
  return state;
}

double pendulum_energy(const PendulumBody& body, const FallState& state) {
  return 0.5 * body.inertia * state.omega * state.omega +
         body.gravity * body.moment * std::sin(state.alpha);
}

std::vector<double> fall_angles(const Params& p, FallModel model) {
  std::vector<double> alphas(static_cast<size_t>(p.N) + 1);
  if (model == FallModel::Quadratic) {
    for (int i = 0; i <= p.N; ++i) alphas[static_cast<size_t>(i)] = quadratic_alpha(p, i * p.dt);
    return alphas;
  }
  const PendulumBody body = pendulum_body(p);
  FallState state{p.c0, p.c1};
  for (int i = 0; i <= p.N; ++i) {
    alphas[static_cast<size_t>(i)] = state.alpha;
    state = pendulum_advance(body, state, p.dt);
  }
  return alphas;
}

}  // namespace walk
