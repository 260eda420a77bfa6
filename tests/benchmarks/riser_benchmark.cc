/// Benchmark: cost per simulated second of a drogue-like pair on a 30 m riser
/// (tests/benchmarks/drogue_riser_case.h), the riser massless (one link) or as 20 lumped
/// masses (issue 14, item 4: target ≤ 10× the massless link), and explicit DP5(4) against
/// SUNDIALS CVODE BDF and ARKODE IMEX (when built with SUNDIALS) at matched accuracy.
/// Every run covers kDuration = 1 s from the snatch start, so a run's time is the time per
/// simulated second. Accuracy: the booster's and the chute's final c.g. positions against a
/// converged DP5(4) reference of the same model. Figures: docs/performance.md, docs/riser.md.
///
/// Arguments: range(0) = beads (0: the massless link), range(1) = the riser's damping
/// (RiserDamping: 0 none, 1 light = 5 % of critical in the fundamental, 2 the pair's
/// η = 2e4 N s, overdamping every mode); the *ForAccuracy ones: range(2) = −log10(target [m]).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <cstdint>
#include <tuple>
#include <utility>

#include "core/multibody/multibody_system.h"
#include "core/numerics/integrators.h"
#include "tests/benchmarks/drogue_riser_case.h"
#ifdef DROGUE_HAVE_SUNDIALS
#include "tests/benchmarks/sundials_integration.h"

using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::numerics::IntegrationStats;
using drogue::core::multibody::MultibodySystem;
#endif

namespace drogue::core::bench {
namespace {

using multibody::MultibodySystem;
using State = Eigen::VectorXd;
constexpr double kDuration = 1.0;      // [s] simulated per run
constexpr double kTolerance = 1e-6;    // rtol = atol of the fixed-tolerance comparison
constexpr double kReferenceTolerance = 1e-12;  // rtol = atol of the reference run

/// One case's system, initial state and reference final state, built once.
struct Prepared {
  DrogueRiserCase c;
  std::unique_ptr<MultibodySystem> system;
  State reference;
};

struct RunResult {
  State x;
  long rhs_evaluations = 0;
  long steps = 0;
  long rejected = 0;
  long jacobians = 0;  ///< implicit methods: difference-quotient Jacobians formed
};

RunResult RunDp5(const Prepared& p, double tol) {
  DormandPrinceOptions options;
  options.rtol = tol;
  options.atol = tol;
  DormandPrince54<MultibodySystem, State> dp(*p.system, options);
  RunResult r;
  r.x = p.c.x0;
  const IntegrationStats s = dp.Integrate(0.0, &r.x, kDuration, {}, [](double, const State&) {});
  r.rhs_evaluations = s.rhs_evaluations;
  r.steps = s.accepted_steps;
  r.rejected = s.rejected_steps;
  return r;
}

const Prepared& Case(const benchmark::State& state) {
  static std::map<std::pair<int64_t, int64_t>, std::unique_ptr<Prepared>> cache;
  std::unique_ptr<Prepared>& slot = cache[{state.range(0), state.range(1)}];
  if (!slot) {
    slot = std::make_unique<Prepared>();
    slot->c = MakeDrogueRiserCase(static_cast<int>(state.range(0)),
                                  static_cast<RiserDamping>(state.range(1)));
    slot->system = std::make_unique<MultibodySystem>(slot->c.model);
    slot->reference = RunDp5(*slot, kReferenceTolerance).x;
  }
  return *slot;
}

/// [m] The larger of the booster's and the chute's c.g. position errors (nodes 0 and 1:
/// rigid bodies, p first).
double FinalError(const Prepared& p, const State& x) {
  const multibody::StateLayout& layout = p.system->layout();
  double e = 0.0;
  for (int node = 0; node < 2; ++node) {
    const int o = layout.offset(node);
    e = std::max(e, (x.segment<3>(o) - p.reference.segment<3>(o)).norm());
  }
  return e;
}

void SetCounters(benchmark::State& state, const Prepared& p, const RunResult& r) {
  state.counters["states"] = static_cast<double>(p.system->state_size());
  state.counters["rhs_evals"] = static_cast<double>(r.rhs_evaluations);
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["rejected"] = static_cast<double>(r.rejected);
  state.counters["final_error_m"] = FinalError(p, r.x);
  if (r.jacobians > 0) state.counters["jacobians"] = static_cast<double>(r.jacobians);
}

/// DP5(4) at rtol = atol = kTolerance, the same for the massless and the beaded riser.
void BM_Dp5(benchmark::State& state) {
  const Prepared& p = Case(state);
  RunResult r;
  for (auto _ : state) {
    r = RunDp5(p, kTolerance);
    benchmark::DoNotOptimize(r.x.data());
  }
  SetCounters(state, p, r);
}
BENCHMARK(BM_Dp5)
    ->ArgsProduct({{0, 5, 10, 20}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

/// One RHS evaluation at the initial state (items/s = evaluations per second).
void BM_RightHandSide(benchmark::State& state) {
  const Prepared& p = Case(state);
  State xdot;
  for (auto _ : state) {
    p.system->CalcDerivative(0.0, p.c.x0, &xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RightHandSide)->Args({0, 2})->Args({20, 2});

using Run = RunResult (*)(const Prepared&, double);

/// The loosest tolerance 10^(−k/4), k = 8…48, whose run is within `target` [m] of the
/// reference (the tightest when none is), found once per (integrator, case, target).
double ToleranceForAccuracy(const benchmark::State& state, const Prepared& p, Run run) {
  static std::map<std::tuple<Run, int64_t, int64_t, int64_t>, double> cache;
  const auto key = std::make_tuple(run, state.range(0), state.range(1), state.range(2));
  const auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  const double target = std::pow(10.0, -static_cast<double>(state.range(2)));
  double tol = 0.0;
  for (int k = 8; k <= 48; ++k) {
    tol = std::pow(10.0, -k / 4.0);
    if (FinalError(p, run(p, tol).x) <= target) break;
  }
  cache[key] = tol;
  return tol;
}

/// The run of `run` at the tolerance that meets range(2)'s accuracy.
void MeasureForAccuracy(benchmark::State& state, Run run) {
  const Prepared& p = Case(state);
  const double tol = ToleranceForAccuracy(state, p, run);
  RunResult r;
  for (auto _ : state) {
    r = run(p, tol);
    benchmark::DoNotOptimize(r.x.data());
  }
  SetCounters(state, p, r);
  state.counters["tol"] = tol;
}

void BM_Dp5ForAccuracy(benchmark::State& state) { MeasureForAccuracy(state, RunDp5); }
BENCHMARK(BM_Dp5ForAccuracy)
    ->ArgsProduct({{0, 20}, {1, 2}, {3, 5}})
    ->Unit(benchmark::kMillisecond);

#ifdef DROGUE_HAVE_SUNDIALS
RunResult FromSundials(const SundialsStats& s, State x) {
  RunResult r;
  r.x = std::move(x);
  r.rhs_evaluations = s.rhs_evaluations;
  r.steps = s.steps;
  r.rejected = s.error_test_failures;
  r.jacobians = s.jacobian_evaluations;
  return r;
}

RunResult RunCvode(const Prepared& p, double tol) {
  State x = p.c.x0;
  const SundialsStats s = IntegrateCvodeBdf(*p.system, kDuration, tol, tol, &x);
  return FromSundials(s, std::move(x));
}

const BandOrdering& Band(const Prepared& p) {
  static std::map<const Prepared*, BandOrdering> cache;
  const auto found = cache.find(&p);
  if (found != cache.end()) return found->second;
  return cache[&p] = MakeBandOrdering(*p.system);
}

RunResult RunCvodeBand(const Prepared& p, double tol) {
  State x = p.c.x0;
  const SundialsStats s = IntegrateCvodeBdf(*p.system, kDuration, tol, tol, &x, &Band(p));
  return FromSundials(s, std::move(x));
}

const MultibodySystem& ExplicitPart(const Prepared& p) {
  static std::map<const Prepared*, std::unique_ptr<MultibodySystem>> cache;
  std::unique_ptr<MultibodySystem>& slot = cache[&p];
  if (!slot) slot = std::make_unique<MultibodySystem>(ExplicitPartModel(p.c.model));
  return *slot;
}

RunResult RunArkImex(const Prepared& p, double tol) {
  State x = p.c.x0;
  const SundialsStats s = IntegrateArkImex(*p.system, ExplicitPart(p), kDuration, tol, tol, &x);
  return FromSundials(s, std::move(x));
}

void BM_CvodeBdfForAccuracy(benchmark::State& state) { MeasureForAccuracy(state, RunCvode); }
BENCHMARK(BM_CvodeBdfForAccuracy)
    ->ArgsProduct({{0, 20}, {1, 2}, {3, 5}})
    ->Unit(benchmark::kMillisecond);

/// As BM_CvodeBdfForAccuracy with the band solver on the chain-ordered state.
void BM_CvodeBdfBandForAccuracy(benchmark::State& state) {
  MeasureForAccuracy(state, RunCvodeBand);
  state.counters["half_bandwidth"] = Band(Case(state)).half_bandwidth;
}
BENCHMARK(BM_CvodeBdfBandForAccuracy)
    ->ArgsProduct({{0, 20}, {1, 2}, {3, 5}})
    ->Unit(benchmark::kMillisecond);

void BM_ArkImexForAccuracy(benchmark::State& state) { MeasureForAccuracy(state, RunArkImex); }
BENCHMARK(BM_ArkImexForAccuracy)
    ->ArgsProduct({{0, 20}, {1, 2}, {3, 5}})
    ->Unit(benchmark::kMillisecond);
#endif

}  // namespace
}  // namespace drogue::core::bench

BENCHMARK_MAIN();
