// walk-solve-bench: how fast the IK step and the whole walk are, beside baselines measured
// in the same run (these machines are noisy; only the ratios travel):
//   * our IK step (closed-form 2×2 SVD, M⁺ = V D⁺ Uᵀ, joint limits) on the lift chain;
//   * the same step with Eigen's JacobiSVD (the "plain Eigen" baseline);
//   * Orocos KDL's ChainIkSolverVel_pinv on the same two-link leg (where KDL is found).
//     KDL's Jacobian is 6×2 and hides the straight-leg singularity, so this compares step
//     throughput only, not behaviour;
//   * a whole 10-step walk, N = 100, exact mode: frames per second and ms per walk.
#include <benchmark/benchmark.h>

#include <Eigen/SVD>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "solver/model/ik.h"
#include "solver/model/state2_lift.h"
#include "solver/model/state_machine.h"

#ifdef WALK_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#endif

using namespace walk;

namespace {

constexpr double kL = 0.5;

// Configurations away from the singular straight knee, and small foot motions.
struct Workload {
  std::vector<Vec2> q, dp;
  Workload() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> theta(-0.5, 1.0), zeta(0.1, 1.5), d(-0.01, 0.01);
    for (int i = 0; i < 1024; ++i) {
      q.emplace_back(theta(rng), zeta(rng));
      dp.emplace_back(d(rng), d(rng));
    }
  }
};
const Workload& workload() {
  static const Workload w;  // built once, read-only
  return w;
}

void BM_IkStep_Walkcycle(benchmark::State& state) {
  const Workload& w = workload();
  const LiftChain chain{kL};
  IkSettings settings;
  settings.L = kL;
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 1023;
    benchmark::DoNotOptimize(ik_step(chain, w.q[k], w.dp[k], settings));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_IkStep_EigenJacobiSvd(benchmark::State& state) {
  const Workload& w = workload();
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 1023;
    const Mat2 J = lift_jacobian(kL, w.q[k]);
    const Eigen::JacobiSVD<Mat2> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Vec2 inverse = Vec2::Zero();
    for (int j = 0; j < 2; ++j) {
      const double s = svd.singularValues()[j];
      if (s > 1e-8 * svd.singularValues()[0]) inverse[j] = 1.0 / s;
    }
    Vec2 q = w.q[k] + svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose() * w.dp[k];
    q[1] = std::clamp(q[1], 0.0, radians(150));
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations());
}

#ifdef WALK_HAVE_KDL
void BM_IkStep_KdlPinv(benchmark::State& state) {
  const Workload& w = workload();
  // The leg in KDL's x–y plane: two revolute z joints, each link L down the y axis.
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, -kL, 0))));
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, -kL, 0))));
  KDL::ChainIkSolverVel_pinv solver(chain);
  KDL::JntArray q(2), qdot(2);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 1023;
    q(0) = w.q[k][0];
    q(1) = -w.q[k][1];
    const KDL::Twist twist(KDL::Vector(w.dp[k].x(), w.dp[k].y(), 0), KDL::Vector::Zero());
    solver.CartToJnt(q, twist, qdot);
    q(0) += qdot(0);
    q(1) += qdot(1);
    benchmark::DoNotOptimize(q.data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IkStep_KdlPinv);
#endif

void BM_Walk10Steps_N100_Exact(benchmark::State& state) {
  WalkSpec spec;
  spec.steps = 10;
  spec.params.N = 100;
  spec.params.dt = 0.005;  // the same 0.5 s fall, in 100 frames
  size_t frames = 0;
  for (auto _ : state) {
    const Timeline tl = solve_walk(spec);
    frames += tl.frames.size();
    benchmark::DoNotOptimize(tl.frames.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(frames));
}

BENCHMARK(BM_IkStep_Walkcycle);
BENCHMARK(BM_IkStep_EigenJacobiSvd);
BENCHMARK(BM_Walk10Steps_N100_Exact)->Unit(benchmark::kMillisecond);

// Keeps each run's rate and time so the ratios can be printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      // With --benchmark_repetitions keep the median; without, the single run.
      if (!run.aggregate_name.empty() && run.aggregate_name != "median") continue;
      const std::string name = run.run_name.function_name;
      const auto it = run.counters.find("items_per_second");
      if (it != run.counters.end()) rate_[name] = it->second.value;
      seconds_[name] = run.GetAdjustedRealTime();
    }
  }
  double rate(const std::string& name) const {
    const auto it = rate_.find(name);
    return it == rate_.end() ? 0.0 : it->second;
  }
  double time(const std::string& name) const {
    const auto it = seconds_.find(name);
    return it == seconds_.end() ? 0.0 : it->second;
  }

 private:
  std::map<std::string, double> rate_, seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double ours = reporter.rate("BM_IkStep_Walkcycle");
  const double eigen = reporter.rate("BM_IkStep_EigenJacobiSvd");
  const double kdl = reporter.rate("BM_IkStep_KdlPinv");
  std::printf("\nIK steps per second: walkcycle %.3g, Eigen JacobiSVD %.3g", ours, eigen);
  if (kdl > 0) std::printf(", KDL ChainIkSolverVel_pinv %.3g", kdl);
  std::printf("\n  walkcycle / Eigen JacobiSVD = %.1fx\n", eigen > 0 ? ours / eigen : 0.0);
  if (kdl > 0) std::printf("  walkcycle / KDL pinv        = %.1fx   (goal >= 20x)\n", ours / kdl);
  std::printf("10-step walk, N = 100, exact: %.3g frames/s, %.2f ms per walk   (goal < 5 ms)\n",
              reporter.rate("BM_Walk10Steps_N100_Exact"),
              reporter.time("BM_Walk10Steps_N100_Exact"));
  return 0;
}
