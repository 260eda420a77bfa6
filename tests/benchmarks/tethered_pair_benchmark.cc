/// Benchmark: the bare tethered pair of data/benchmarks/tethered_pair.toml (gravity and
/// a linear tension-only spring-damper, 10 s). Measures the RHS cost, RK4 time per step at
/// dt = 1 ms and 0.2 ms, and the DP5(4) evaluations needed to reach 1e-3 m and 1e-6 m in
/// the decelerator's final position against a converged reference. Figures: docs/performance.md.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/numerics/integrators.h"
#include "core/multibody/multibody_system.h"
#include "tests/benchmarks/tethered_pair_case.h"

using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::numerics::IntegrateRk4;
using drogue::core::numerics::IntegrationStats;
using drogue::core::numerics::Rk4Step;
using drogue::core::numerics::StateEvent;

namespace drogue::core {
namespace {

using System = multibody::MultibodySystem;
using Idx = bench::PairStateIndex;
constexpr double kDuration = 10.0;  // [s] the case's length

const System& PairSystem() {
  static const System system(
      bench::PairModel(bench::TetheredPairParameters(), bench::TetheredPairTether()));
  return system;
}

void BM_RightHandSide(benchmark::State& state) {
  const System& system = PairSystem();
  bench::PairState x = bench::TetheredPairInitialState();
  bench::PairState xdot;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    system(0.0, x, xdot);
    benchmark::DoNotOptimize(xdot);
  }
  state.SetItemsProcessed(state.iterations());  // items/s = RHS evaluations per second
}
BENCHMARK(BM_RightHandSide);

/// One RK4 step of the given size along the trajectory (restarting at t = 0 after 10 s, so
/// the taut/slack mix of the case is sampled).
void BM_Rk4Step(benchmark::State& state) {
  const double dt = 1e-6 * static_cast<double>(state.range(0));  // range in µs
  const System& system = PairSystem();
  bench::PairState x = bench::TetheredPairInitialState();
  double t = 0.0;
  for (auto _ : state) {
    Rk4Step(system, t, dt, &x);
    t += dt;
    if (t >= kDuration) {
      state.PauseTiming();
      x = bench::TetheredPairInitialState();
      t = 0.0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());  // items/s = steps per second
}
BENCHMARK(BM_Rk4Step)->Arg(1000)->Arg(200);

/// Full 10 s run with RK4 (one iteration = the whole case), final-position error reported.
bench::PairState RunDp5(double rtol, bool events, long* evaluations) {
  const System& system = PairSystem();
  DormandPrinceOptions options;
  options.rtol = rtol;
  options.atol = rtol;
  DormandPrince54<System, bench::PairState> dp(system, options);
  if (events) {
    StateEvent<bench::PairState> e;
    e.g = [&system](double t, const bench::PairState& y) {
      return system.CalcLinkStretchFunction(t, y, 0);
    };
    dp.AddEvent(e);
  }
  bench::PairState x = bench::TetheredPairInitialState();
  const IntegrationStats stats = dp.Integrate(0.0, &x, kDuration, {}, [](double, const bench::PairState&) {});
  if (evaluations != nullptr) *evaluations = stats.rhs_evaluations;
  return x;
}

const Eigen::Vector3d& ReferenceFinalPosition() {
  // Converged reference: DP5(4) with events at rtol 1e-13 (the 1e-12 and 1e-13 runs agree to
  // the printed counter ref_change_m).
  static const Eigen::Vector3d p = RunDp5(1e-13, true, nullptr).segment<3>(Idx::kPpx);
  return p;
}

void BM_Rk4FullCase(benchmark::State& state) {
  const double dt = 1e-6 * static_cast<double>(state.range(0));
  const System& system = PairSystem();
  bench::PairState x;
  for (auto _ : state) {
    x = bench::TetheredPairInitialState();
    IntegrateRk4(system, 0.0, kDuration, dt, &x);
    benchmark::DoNotOptimize(x);
  }
  state.counters["final_error_m"] = (x.segment<3>(Idx::kPpx) - ReferenceFinalPosition()).norm();
  state.counters["rhs_evals"] = 4.0 * std::ceil(kDuration / dt);
}
BENCHMARK(BM_Rk4FullCase)->Arg(1000)->Arg(200)->Unit(benchmark::kMillisecond);

/// DP5(4): smallest evaluation count over a sweep rtol = 10^(−k/4) whose final decelerator
/// position is within the target [m] of the reference. range(0): −log10(target);
/// range(1): 1 = slack/taut events located, 0 = not.
void BM_Dp5EvaluationsForAccuracy(benchmark::State& state) {
  const double target = std::pow(10.0, -static_cast<double>(state.range(0)));
  const bool events = state.range(1) != 0;
  const Eigen::Vector3d& p_ref = ReferenceFinalPosition();
  double chosen_rtol = 0.0;
  long chosen_evals = 0;
  double chosen_error = 0.0;
  for (int k = 8; k <= 52; ++k) {
    const double rtol = std::pow(10.0, -k / 4.0);
    long evals = 0;
    const bench::PairState x = RunDp5(rtol, events, &evals);
    const double error = (x.segment<3>(Idx::kPpx) - p_ref).norm();
    if (error <= target) {
      chosen_rtol = rtol;
      chosen_evals = evals;
      chosen_error = error;
      break;
    }
  }
  for (auto _ : state) {
    long evals = 0;
    benchmark::DoNotOptimize(RunDp5(chosen_rtol, events, &evals));
  }
  state.counters["rtol"] = chosen_rtol;
  state.counters["rhs_evals"] = static_cast<double>(chosen_evals);
  state.counters["final_error_m"] = chosen_error;
  const Eigen::Vector3d p12 = RunDp5(1e-12, true, nullptr).segment<3>(Idx::kPpx);
  state.counters["ref_change_m"] = (p12 - p_ref).norm();
}
BENCHMARK(BM_Dp5EvaluationsForAccuracy)
    ->Args({3, 1})
    ->Args({6, 1})
    ->Args({3, 0})
    ->Args({6, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace drogue::core

BENCHMARK_MAIN();
