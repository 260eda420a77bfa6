/// The pair as a special case of the multibody system: the benchmark pair (two rigid bodies,
/// one linear tension-only tether, constant gravity, no aerodynamics) integrated by
/// TetheredSystem (26-element fixed-size state) and by MultibodySystem (Eigen::VectorXd) must
/// agree bit for bit at every row, with RK4 and with DP5(4) (events and stop times included).

#include <vector>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/numerics/integrators.h"
#include "core/quaternion/tethered_system.h"
#include "tests/benchmarks/tethered_pair_case.h"
#include "tests/core/multibody/pair_model.h"

namespace drogue::core::multibody {
namespace {

using Pair = TetheredSystem<LinearTetherLaw>;

constexpr double kStep = 1e-3;      // [s] the benchmark's RK4 step (data/benchmarks)
constexpr double kDuration = 10.0;  // [s] the benchmark's run: the tether goes slack and taut

Eigen::VectorXd AsDynamic(const TetheredStated& x) { return Eigen::VectorXd(x); }

void ExpectBitwiseEqual(const TetheredStated& expected, const Eigen::VectorXd& actual,
                        double t) {
  ASSERT_EQ(actual.size(), TetheredStateIndex::kSize);
  for (int i = 0; i < TetheredStateIndex::kSize; ++i) {
    ASSERT_EQ(expected(i), actual(i)) << "element " << i << " at t = " << t;
  }
}

struct Fixture {
  TetheredSystemParameters parameters = bench::TetheredPairParameters();
  void UseGeneralDecelerator() {
    GeneralDeceleratorParameters g;
    g.I_Po_P = Eigen::Vector3d(2400.0, 51000.0, 51000.0).asDiagonal();
    g.p_PoPc_P = Eigen::Vector3d(19.5, 0.0, 0.0);
    parameters.decelerator.general = g;
  }
};

void RunRk4(const TetheredSystemParameters& parameters) {
  const Pair pair(parameters, bench::TetheredPairTether());
  const MultibodySystem system(test::PairModel(parameters, bench::TetheredPairTether()));
  TetheredStated x_pair = bench::TetheredPairInitialState();
  Eigen::VectorXd x = AsDynamic(x_pair);
  const long n = static_cast<long>(kDuration / kStep);
  int taut_rows = 0, slack_rows = 0;
  for (long i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * kStep;
    Rk4Step(pair, t, kStep, &x_pair);
    Rk4Step(system, t, kStep, &x);
    ExpectBitwiseEqual(x_pair, x, t + kStep);
    (pair.CalcTether(t, x_pair).slack ? slack_rows : taut_rows) += 1;
  }
  // The run exercises both branches of the tension-only law.
  EXPECT_GT(taut_rows, 0);
  EXPECT_GT(slack_rows, 0);
}

TEST(PairEquivalence, DerivativeBitwise) {
  const Fixture f;
  const Pair pair(f.parameters, bench::TetheredPairTether());
  const MultibodySystem system(test::PairModel(f.parameters, bench::TetheredPairTether()));
  TetheredStated x = bench::TetheredPairInitialState();
  x(TetheredStateIndex::kPpx + 2) += 3.0;  // stretch the tether: a taut derivative
  TetheredStated xdot_pair;
  pair(0.0, x, xdot_pair);
  Eigen::VectorXd xdot;
  system(0.0, AsDynamic(x), xdot);
  ASSERT_TRUE(pair.CalcTether(0.0, x).tension > 0.0);
  ExpectBitwiseEqual(xdot_pair, xdot, 0.0);
}

TEST(PairEquivalence, Rk4EveryStepBitwise) { RunRk4(Fixture{}.parameters); }

TEST(PairEquivalence, Rk4GeneralDeceleratorBitwise) {
  Fixture f;
  f.UseGeneralDecelerator();
  RunRk4(f.parameters);
}

TEST(PairEquivalence, DormandPrinceRowsEventsAndStopsBitwise) {
  const Fixture f;
  const Pair pair(f.parameters, bench::TetheredPairTether());
  const MultibodySystem system(test::PairModel(f.parameters, bench::TetheredPairTether()));
  DormandPrinceOptions options;
  options.rtol = 1e-9;
  options.atol = 1e-9;
  DormandPrince54<Pair, TetheredStated> dp_pair(pair, options);
  DormandPrince54<MultibodySystem, Eigen::VectorXd> dp(system, options);
  // Slack↔taut located on the dense output, and two scheduled stops.
  dp_pair.AddEvent({[&](double t, const TetheredStated& x) {
                      return pair.CalcTetherStretchFunction(t, x);
                    },
                    0, false, nullptr});
  dp.AddEvent({[&](double t, const Eigen::VectorXd& x) {
                 return system.CalcLinkStretchFunction(t, x, 0);
               },
               0, false, nullptr});
  dp_pair.SetStopTimes({1.25, 4.5}, nullptr);
  dp.SetStopTimes({1.25, 4.5}, nullptr);
  std::vector<double> outputs;
  for (int i = 0; i <= 100; ++i) outputs.push_back(0.1 * i);
  std::vector<TetheredStated> rows_pair;
  std::vector<Eigen::VectorXd> rows;
  TetheredStated x_pair = bench::TetheredPairInitialState();
  Eigen::VectorXd x = AsDynamic(x_pair);
  const IntegrationStats s_pair = dp_pair.Integrate(
      0.0, &x_pair, kDuration, outputs, [&](double, const TetheredStated& y) { rows_pair.push_back(y); });
  const IntegrationStats s = dp.Integrate(
      0.0, &x, kDuration, outputs, [&](double, const Eigen::VectorXd& y) { rows.push_back(y); });
  ASSERT_EQ(rows_pair.size(), outputs.size());
  ASSERT_EQ(rows.size(), outputs.size());
  for (std::size_t i = 0; i < rows.size(); ++i) ExpectBitwiseEqual(rows_pair[i], rows[i], outputs[i]);
  ExpectBitwiseEqual(x_pair, x, kDuration);
  EXPECT_EQ(s_pair.accepted_steps, s.accepted_steps);
  EXPECT_EQ(s_pair.rejected_steps, s.rejected_steps);
  EXPECT_EQ(s_pair.rhs_evaluations, s.rhs_evaluations);
  ASSERT_EQ(s_pair.events.size(), s.events.size());
  EXPECT_GT(s.events.size(), 0u);  // the tether does go slack and taut
  for (std::size_t i = 0; i < s.events.size(); ++i) EXPECT_EQ(s_pair.events[i].t, s.events[i].t);
}

}  // namespace
}  // namespace drogue::core::multibody
