/// Benchmark: the report's sample case (data/sample/sample_54ft_drogue.deck: the 54-ft drogue,
/// full physics: aero of both bodies, automatic inflation, apparent mass, quasilinear tether,
/// 1962 atmosphere, g(Z)) in both formulations. Measures right-hand-side evaluations per
/// second, RK4 steps per second (the quaternion target is ≤ 2 µs per step) and the whole 5 s
/// run (RunQuaternion and RunLegacy, rows discarded). Figures: docs/performance.md.
///
/// The RHS and step benchmarks sample states along the trajectory: they restart every 5 s of
/// simulated time at the initial state; the inflation latch is set as the run sets it.

#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include "core/multibody/multibody_system.h"
#include "core/numerics/integrators.h"
#include "core/io/read_case.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"
#include "legacy_euler/subr.h"
#include "tests/benchmarks/tethered_pair_case.h"

namespace drogue {
namespace {

const core::models::Case& SampleCase() {
  static const core::models::Case c =
      core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck").at(0);
  return c;
}

constexpr double kDt = 0.01;      // [s] the sample's DT1
constexpr double kDuration = 5.0; // [s] TTT

/// The quaternion model and one run's state (latch, clamp log).
struct QuaternionFixture {
  core::multibody::QuaternionModel model;
  core::quaternion::QuaternionRunState run;
  QuaternionFixture() : model(core::quaternion::MakeQuaternionModel(SampleCase(), core::quaternion::QuaternionOptions{})) {}
  core::bench::PairState Initial() const { return model.initial_state; }
  double AxialVelocity(const core::bench::PairState& x) const {
    const auto dc = core::models::UnpackRigidBody<double>(x, core::bench::PairStateIndex::kDecelerator);
    return (dc.R_IB.transpose() * dc.v_IBcm_I).x();
  }
};

void BM_QuaternionRhs(benchmark::State& state) {
  QuaternionFixture f;
  const core::multibody::MultibodySystem system(core::quaternion::MakeCaseMultibodyModel(f.model, f.run));
  core::bench::PairState x = f.Initial(), xdot;
  // A state in the inflated, taut part of the run (t = 1 s).
  double t = 0;
  for (; t < 1.0 - 1e-9; t += kDt) {
    core::models::LatchInflationState(f.model.inflation, t, kDt, f.AxialVelocity(x), &f.run.inflation);
    core::numerics::Rk4Step(system, t, kDt, &x);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    system(t, x, xdot);
    benchmark::DoNotOptimize(xdot);
  }
  state.SetItemsProcessed(state.iterations());  // items/s = RHS evaluations per second
}
BENCHMARK(BM_QuaternionRhs);

void BM_QuaternionRk4Step(benchmark::State& state) {
  QuaternionFixture f;
  const core::multibody::MultibodySystem system(core::quaternion::MakeCaseMultibodyModel(f.model, f.run));
  core::bench::PairState x = f.Initial();
  long k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k) * kDt;
    core::models::LatchInflationState(f.model.inflation, t, kDt, f.AxialVelocity(x), &f.run.inflation);
    core::numerics::Rk4Step(system, t, kDt, &x);
    benchmark::DoNotOptimize(x);
    if (static_cast<double>(++k) * kDt >= kDuration) {
      state.PauseTiming();
      x = f.Initial();
      f.run.inflation = core::models::InflationState{};
      k = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());  // items/s = RK4 steps per second
}
BENCHMARK(BM_QuaternionRk4Step);

void BM_QuaternionWholeRun(benchmark::State& state) {
  long evaluations = 0;
  for (auto _ : state) {
    const core::quaternion::RunSummary s =
        core::quaternion::RunQuaternion(SampleCase(), core::quaternion::QuaternionOptions{}, [](const core::output::OutputRow&) {});
    evaluations = s.rhs_evaluations;
    benchmark::DoNotOptimize(s.t_end);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_QuaternionWholeRun)->Unit(benchmark::kMillisecond);

// --- legacy ---------------------------------------------------------------------------

/// The legacy state as one vector of (q, q̇) for a plain RK4 step around EvaluateSubr (the
/// listing's own step adds its DT control and freeze bookkeeping, outside the hot path).
using LegacyVector = std::array<double, 2 * legacy_euler::q::kCount>;

/// The sample's legacy model and one run's state.
struct LegacyFixture {
  legacy_euler::LegacyModel model =
      legacy_euler::MakeLegacyModel(SampleCase(), legacy_euler::LegacyOptions{});
  legacy_euler::LegacyRunState run;
};

LegacyVector LegacyRate(LegacyFixture& f, double t, const LegacyVector& y, double& dt) {
  constexpr std::size_t n = legacy_euler::q::kCount;
  legacy_euler::LegacyState s;
  for (std::size_t i = 0; i < n; ++i) {
    s.q[i] = y[i];
    s.qd[i] = y[n + i];
  }
  const legacy_euler::LegacyAccelerations a = legacy_euler::EvaluateSubr(f.model, t, s, dt, f.run);
  LegacyVector k;
  for (std::size_t i = 0; i < n; ++i) {
    k[i] = y[n + i];
    k[n + i] = a[i];
  }
  return k;
}

LegacyVector LegacyInitial(const LegacyFixture& f) {
  const legacy_euler::LegacyState& s = f.model.initial;
  LegacyVector y;
  for (std::size_t i = 0; i < legacy_euler::q::kCount; ++i) {
    y[i] = s.q[i];
    y[legacy_euler::q::kCount + i] = s.qd[i];
  }
  return y;
}

void LegacyRk4Step(LegacyFixture& f, double t, double h, LegacyVector* y) {
  double dt = h;
  const auto axpy = [](const LegacyVector& a, double s, const LegacyVector& b) {
    LegacyVector r;
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + s * b[i];
    return r;
  };
  const LegacyVector k1 = LegacyRate(f, t, *y, dt);
  const LegacyVector k2 = LegacyRate(f, t + 0.5 * h, axpy(*y, 0.5 * h, k1), dt);
  const LegacyVector k3 = LegacyRate(f, t + 0.5 * h, axpy(*y, 0.5 * h, k2), dt);
  const LegacyVector k4 = LegacyRate(f, t + h, axpy(*y, h, k3), dt);
  for (std::size_t i = 0; i < y->size(); ++i) {
    (*y)[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
}

void BM_LegacyRhs(benchmark::State& state) {
  LegacyFixture f;
  LegacyVector y = LegacyInitial(f);
  double t = 0;
  for (; t < 1.0 - 1e-9; t += kDt) LegacyRk4Step(f, t, kDt, &y);
  for (auto _ : state) {
    double dt = kDt;
    benchmark::DoNotOptimize(y);
    LegacyVector k = LegacyRate(f, t, y, dt);
    benchmark::DoNotOptimize(k);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegacyRhs);

void BM_LegacyRk4Step(benchmark::State& state) {
  LegacyFixture f;
  LegacyVector y = LegacyInitial(f);
  long k = 0;
  for (auto _ : state) {
    LegacyRk4Step(f, static_cast<double>(k) * kDt, kDt, &y);
    benchmark::DoNotOptimize(y);
    if (static_cast<double>(++k) * kDt >= kDuration) {
      state.PauseTiming();
      f.run = legacy_euler::LegacyRunState{};  // a fresh run of the same model
      y = LegacyInitial(f);
      k = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegacyRk4Step);

void BM_LegacyWholeRun(benchmark::State& state) {
  for (auto _ : state) {
    const legacy_euler::RunSummary s = legacy_euler::RunLegacy(
        SampleCase(), legacy_euler::LegacyOptions{}, [](const core::output::OutputRow&) {});
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_LegacyWholeRun)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace drogue

BENCHMARK_MAIN();
