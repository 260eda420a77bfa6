// Issue 22 item 4: the opening load of a canopy whose CdS grows as (t/t_f)^n, run through the
// sequence engine (a canopy stage begun by start_inflation at line stretch, its fill time
// t_f = n_fill·D0/v0 computed by the runner), against Pflanz's closed form
// (docs/inflation.md): a body of mass m in horizontal flight, no gravity, constant density,
// decelerated by a massless canopy. The canopy is the body's own drag: a massless canopy on
// a rigid link moves with the body and hands it its drag, so the two are one point mass with
// the canopy's CdS(t).
//
// Closed form (τ = t/t_f ≤ 1, A = 2m/(ρ·S·v0·t_f)):
//   v0/v = 1 + τ^(n+1)/(A(n+1)),  F/(½ρv0²S) = τ^n (v/v0)²,
//   peak at τ* = (n(n+1)A/(n+2))^(1/(n+1)) when τ* < 1 (else at τ = 1),
//   X1 = τ*^n ((n+2)/(2n+2))² there.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::multibody::CanopyStage;
using drogue::core::sequence::Event;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;

namespace drogue::core::multibody {
namespace {

using seqtest::kRho;

constexpr double kFullDragArea = 10.0;   ///< [m²] S, the stage's CdS
constexpr double kDiameter = 4.0;        ///< [m] D0
constexpr double kFillConstant = 8.0;    ///< n_fill: t_f = 8·4/50 = 0.64 s
constexpr double kSpeed = 50.0;          ///< [m/s] v0 at line stretch
constexpr double kFillTime = kFillConstant * kDiameter / kSpeed;  ///< [s] the test's own t_f

/// Rows every t_f/4000: the peak's time is read to 1.25e-4·t_f (half a row), and a peak at
/// t = t_f (a kink: F rises with slope ≤ n·F/t_f) is missed by at most n/4000 = 0.15 % of F.
constexpr int kRowsPerFill = 4000;
/// The acceptance tolerances of issue 22 item 4: X1 to 0.5 %, the peak's time to 1 % of t_f.
constexpr double kX1Tolerance = 0.005;
constexpr double kPeakTimeTolerance = 0.01;
/// v(t_f) against the closed form: DP5(4) at rtol 1e-8 over a smooth fill (relative).
constexpr double kSpeedTolerance = 1e-6;

struct ClosedForm {
  double x1;      ///< F_max / (½ρ v0² S)
  double tau;     ///< t_peak / t_f
  double v_fill;  ///< [m/s] v(t_f)
};

ClosedForm PflanzClosedForm(double n, double a) {
  const double tau_star = std::pow(n * (n + 1.0) * a / (n + 2.0), 1.0 / (n + 1.0));
  const double tau = std::min(1.0, tau_star);
  const double v_ratio = 1.0 / (1.0 + std::pow(tau, n + 1.0) / (a * (n + 1.0)));
  return {std::pow(tau, n) * v_ratio * v_ratio, tau, kSpeed / (1.0 + 1.0 / (a * (n + 1.0)))};
}

struct EngineRun {
  double x1 = 0.0, tau = 0.0, v_fill = 0.0;
};

// The body (mass from A) flies along +X at kSpeed, no gravity; its canopy stretches at t = 0.
SequenceCase PflanzCase(double n, double a) {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.gravity.g = 0.0;
  const double mass = a * kRho * kFullDragArea * kSpeed * kFillTime / 2.0;
  Node body = seqtest::PointMass("body", mass);
  body.aero.kind = NodeAero::Kind::kDragArea;  // from CdS = 0 (no bag drag)
  body.aero.canopy.diameter_m = kDiameter;
  CanopyStage full;
  full.drag_area_m2 = kFullDragArea;
  full.fill_constant = kFillConstant;
  full.exponent = n;
  body.aero.canopy.stages = {full};
  c.initial.nodes = {body};
  c.initial_state = {seqtest::At({0.0, 0.0, 1000.0}, {kSpeed, 0.0, 0.0})};
  Event stretch = seqtest::TimeEvent("line_stretch", 0.0);
  Action inflate;
  inflate.kind = Action::Kind::kStartInflation;
  inflate.name = "body";
  stretch.actions = {inflate};
  c.events = {stretch};
  c.t_end_s = 1.5 * kFillTime;
  c.output_interval_s = kFillTime / kRowsPerFill;
  return c;
}

// F = m·|dv/dt| from the engine's own derivative at every row; its peak and v(t_f).
EngineRun RunEngine(double n, double a) {
  const SequenceCase c = PflanzCase(n, a);
  const double mass = c.initial.nodes[0].mass_kg;
  EngineRun run;
  double f_max = -1.0, v_at_fill = 0.0, dt_fill = 1e300;
  const SequenceResult r = RunSequence(c, SequenceOptions{}, [&](const SequenceRow& row) {
    Eigen::VectorXd xdot(row.x->size());
    (*row.system)(row.t_s, *row.x, xdot);
    const int i = row.system->layout().offset(0);
    const double force = mass * xdot.segment<3>(i + 3).norm();
    if (force > f_max) {
      f_max = force;
      run.tau = row.t_s / kFillTime;
    }
    if (std::abs(row.t_s - kFillTime) < dt_fill) {
      dt_fill = std::abs(row.t_s - kFillTime);
      v_at_fill = row.x->segment<3>(i + 3).norm();
    }
  });
  EXPECT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  EXPECT_LT(dt_fill, 1e-12) << "no row at t_f";
  run.x1 = f_max / (0.5 * kRho * kSpeed * kSpeed * kFullDragArea);
  run.v_fill = v_at_fill;
  return run;
}

class Pflanz : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(Pflanz, OpeningLoadFactorAndPeakTimeMatchTheClosedForm) {
  const auto [n, a] = GetParam();
  const ClosedForm expected = PflanzClosedForm(n, a);
  const EngineRun got = RunEngine(n, a);
  EXPECT_NEAR(got.x1 / expected.x1, 1.0, kX1Tolerance) << "X1 " << got.x1 << " vs " << expected.x1;
  EXPECT_NEAR(got.tau, expected.tau, kPeakTimeTolerance) << "t_peak/t_f";
  EXPECT_NEAR(got.v_fill / expected.v_fill, 1.0, kSpeedTolerance) << "v(t_f)";
}

// n = 1, 2, 6 over A = 0.03 … 100: the peak inside the fill (small A) and at its end (large A).
INSTANTIATE_TEST_SUITE_P(ExponentsAndBallisticParameters, Pflanz,
                         ::testing::Combine(::testing::Values(1.0, 2.0, 6.0),
                                            ::testing::Values(0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 100.0)));

// The closed form itself at two hand-checked points (not the engine): n = 1, A = 0.1:
// τ* = (0.2/3)^(1/2) = 0.2582, X1 = 0.2582·(3/4)² = 0.1452; n = 6, A = 100: τ* > 1, so the
// peak is at t_f with X1 = 1/(1 + 1/700)² = 0.99715.
TEST(PflanzFormula, HandCheckedPoints) {
  EXPECT_NEAR(PflanzClosedForm(1.0, 0.1).tau, std::sqrt(0.2 / 3.0), 1e-15);
  EXPECT_NEAR(PflanzClosedForm(1.0, 0.1).x1, std::sqrt(0.2 / 3.0) * 0.5625, 1e-15);
  EXPECT_EQ(PflanzClosedForm(6.0, 100.0).tau, 1.0);
  EXPECT_NEAR(PflanzClosedForm(6.0, 100.0).x1, 1.0 / std::pow(1.0 + 1.0 / 700.0, 2), 1e-15);
}

}  // namespace
}  // namespace drogue::core::multibody
