/// Tests of the tethered pair on the multibody engine (core/multibody/multibody_system.h, the
/// benchmark pair as bench::PairModel): its geometry, conservation of energy (with tether
/// strain energy) and of momentum, the Kirchhoff apparent-mass terms (the engine's
/// WriteKirchhoffDeceleratorDerivative on a lone decelerator), and ceres::Jet Jacobians
/// against central differences (taut and slack tether).

#include "core/multibody/multibody_system.h"

#include <cmath>
#include <cstdio>
#include <type_traits>
#include <vector>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "core/numerics/integrators.h"
#include "tests/benchmarks/tethered_pair_case.h"
#include "tests/core/multibody/lone_decelerator.h"

using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::models::InertiaTensorFrom1974;
using drogue::core::numerics::IntegrationStats;
using drogue::core::multibody::MultibodySystem;
using drogue::core::numerics::StateEvent;
using drogue::core::models::UnpackRigidBody;

namespace drogue::core {
namespace {

using Idx = bench::PairStateIndex;
using bench::TetheredPairInitialState;
using bench::TetheredPairParameters;
using bench::TetheredPairTether;
using multibody::MultibodySystem;

/// The pair of `p` with tether `law` on the engine.
MultibodySystem Pair(const bench::PairParameters& p, const bench::LinearTether& law) {
  return MultibodySystem(bench::PairModel(p, law));
}

/// [J] kinetic + gravity potential + tether strain energy.
double TotalEnergy(const MultibodySystem& system, const Eigen::VectorXd& x) {
  return system.CalcKineticEnergy(x) + system.CalcGravityPotential(x) +
         system.CalcElasticEnergy(x);
}

TEST(TetheredPair, BenchmarkInitialTetherLength) {
  const MultibodySystem system = Pair(TetheredPairParameters(), TetheredPairTether());
  const multibody::LinkState tether = system.CalcLink(0.0, TetheredPairInitialState(), 0);
  // The case states L = 2.557 m at t = 0 (4 printed digits): (0.5, 0.2, 2.5) m from Bt to Pc.
  constexpr double kPrintedDigitsTolerance = 0.0005;
  EXPECT_NEAR(tether.length_m, 2.557, kPrintedDigitsTolerance);
  EXPECT_FALSE(tether.slack);
  EXPECT_GT(tether.tension_N, 0.0);
}

/// Adaptive integration of the pair with slack↔taut event location; calls f(t, x) at
/// every output time.
/// (A system without a tether — the lone decelerator — is integrated without the event.)
template <class System, class F>
IntegrationStats RunPair(const System& system, bench::PairState* x, double t_end, double rtol,
                         F&& f) {
  DormandPrinceOptions options;
  options.rtol = rtol;
  options.atol = rtol;
  DormandPrince54<System, bench::PairState> dp(system, options);
  if constexpr (std::is_same_v<System, MultibodySystem>) {
    StateEvent<bench::PairState> slack_taut;
    slack_taut.g = [&system](double t, const bench::PairState& y) {
      return system.CalcLinkStretchFunction(t, y, 0);
    };
    dp.AddEvent(slack_taut);
  }
  std::vector<double> out;
  for (int i = 0; i <= 1000; ++i) out.push_back(t_end * i / 1000.0);
  return dp.Integrate(0.0, x, t_end, out, f);
}

TEST(TetheredPair, UndampedPairInVacuumConservesEnergyWithStrainEnergy) {
  bench::LinearTether law = TetheredPairTether();
  law.damping = 0.0;
  const MultibodySystem system = Pair(TetheredPairParameters(), law);
  bench::PairState x = TetheredPairInitialState();
  const double e0 = TotalEnergy(system, x);
  // Scale: the initial kinetic energy (~9e8 J); the potential's zero is arbitrary, so a
  // relative drift against it would flatter the result.
  const double ke0 = 0.5 * 65000.0 * x.segment<3>(Idx::kVx).squaredNorm() +
                     0.5 * 400.0 * x.segment<3>(Idx::kVpx).squaredNorm();
  double max_drift = 0.0, max_strain = 0.0;
  int slack_samples = 0;
  const auto stats = RunPair(system, &x, 10.0, 1e-10, [&](double t, const bench::PairState& y) {
    max_drift = std::max(max_drift, std::abs(TotalEnergy(system, y) - e0) / ke0);
    const multibody::LinkState tether = system.CalcLink(t, y, 0);
    if (tether.slack) ++slack_samples;
    max_strain = std::max(max_strain, system.CalcElasticEnergy(y));
  });
  std::printf("energy: drift %.2e of KE0, %ld evaluations, %zu slack/taut events, max strain %.3e J\n",
              max_drift, stats.rhs_evaluations, stats.events.size(), max_strain);
  // The run must exercise the tether: strain energy exchanged, and slack phases.
  EXPECT_GT(max_strain, 1e3);
  EXPECT_GT(slack_samples, 0);
  EXPECT_GE(stats.events.size(), 2u);
  // DP5(4) at rtol 1e-10 over ~1e4 steps: the drift is the accumulated local error, ~1e-10
  // per unit time relative; 1e-8 bounds it with margin.
  constexpr double kEnergyDriftTolerance = 1e-8;
  EXPECT_LT(max_drift, kEnergyDriftTolerance);
}

TEST(TetheredPair, DampedPairWithoutGravityConservesMomentum) {
  // The tether's damping dissipates energy but its force is internal (equal and opposite,
  // along the line Bt–Pc), so linear and angular momentum of the pair are conserved.
  bench::PairParameters p = TetheredPairParameters();
  p.g_I = Eigen::Vector3d::Zero();
  const MultibodySystem system = Pair(p, TetheredPairTether());
  bench::PairState x = TetheredPairInitialState();
  const Eigen::Vector3d p0 = system.CalcLinearMomentum(x);
  const Eigen::Vector3d h0 = system.CalcAngularMomentum(x);
  double max_p = 0.0, max_h = 0.0;
  RunPair(system, &x, 10.0, 1e-10, [&](double, const bench::PairState& y) {
    max_p = std::max(max_p, (system.CalcLinearMomentum(y) - p0).norm() / p0.norm());
    max_h = std::max(max_h, (system.CalcAngularMomentum(y) - h0).norm() / h0.norm());
  });
  std::printf("momentum: linear drift %.2e, angular drift %.2e (relative)\n", max_p, max_h);
  // Linear momentum: the internal forces cancel exactly in each stage, leaving roundoff of
  // ~1e4 steps on a 1e7 kg m/s momentum.
  constexpr double kLinearMomentumTolerance = 1e-12;
  // Angular momentum about the inertial origin involves p × m v with |p| ~ 3 km: integration
  // error of the positions enters directly; rtol 1e-10 bounds it with margin at 1e-9.
  constexpr double kAngularMomentumTolerance = 1e-9;
  EXPECT_LT(max_p, kLinearMomentumTolerance);
  EXPECT_LT(max_h, kAngularMomentumTolerance);
}

TEST(TetheredPair, ConstantApparentMassConservesKirchhoffEnergyAndMomentum) {
  // Kirchhoff's equations for a body in an ideal fluid at rest conserve the kinetic energy
  // ½ vᵀ M v + ½ ωᵀ J ω (M, J including the apparent parts) with no external load. A lone
  // decelerator (tether far from taut, no gravity) is such a body.
  const test::ConstantApparentMass added{300.0, 150.0, 500.0, 20000.0};
  const auto system = test::LoneDecelerator(added);
  bench::PairState x = TetheredPairInitialState();
  x.segment<3>(Idx::kWpx) << 0.2, 0.3, -0.1;
  const auto energy = [&](const bench::PairState& y) {
    const auto dc = UnpackRigidBody<double>(y, Idx::kDecelerator);
    const Eigen::Vector3d v_P = dc.R_IB.transpose() * dc.v_IBcm_I;
    const Eigen::Vector3d M(400.0 + 300.0, 400.0 + 150.0, 400.0 + 150.0);
    const Eigen::Vector3d J(2400.0 + 500.0, 51000.0 + 20000.0, 51000.0 + 20000.0);
    return 0.5 * v_P.dot(M.cwiseProduct(v_P)) + 0.5 * dc.w_IB_B.dot(J.cwiseProduct(dc.w_IB_B));
  };
  const double e0 = energy(x);
  double max_drift = 0.0;
  double max_lateral = 0.0;  // the Munk moment must actually turn the velocity
  const Eigen::Vector3d v0 = x.segment<3>(Idx::kVpx);
  RunPair(system, &x, 10.0, 1e-11, [&](double, const bench::PairState& y) {
    max_drift = std::max(max_drift, std::abs(energy(y) - e0) / e0);
    max_lateral = std::max(max_lateral, (y.segment<3>(Idx::kVpx) - v0).norm());
  });
  std::printf("Kirchhoff: energy drift %.2e, velocity change %.3e m/s\n", max_drift, max_lateral);
  EXPECT_GT(max_lateral, 1e-3);
  constexpr double kKirchhoffEnergyTolerance = 1e-9;  // rtol 1e-11 over ~1e3 steps
  EXPECT_LT(max_drift, kKirchhoffEnergyTolerance);
}

// ---- Jacobians -------------------------------------------------------------------------

constexpr int kN = bench::PairStateIndex::kSize;
using Jet = ceres::Jet<double, kN>;
using Jacobian = Eigen::Matrix<double, kN, kN>;

template <class System>
Jacobian JetJacobian(const System& system, const bench::PairState& x) {
  bench::PairStateOf<Jet> xj;
  for (int i = 0; i < kN; ++i) xj(i) = Jet(x(i), i);
  bench::PairStateOf<Jet> fj;
  system.CalcDerivative(0.0, xj, &fj);
  Jacobian J;
  for (int i = 0; i < kN; ++i) J.row(i) = fj(i).v.transpose();
  return J;
}

template <class System>
Jacobian CentralDifferenceJacobian(const System& system, const bench::PairState& x) {
  Jacobian J;
  for (int j = 0; j < kN; ++j) {
    // One absolute step for all components: the derivative depends on positions only
    // through differences of metres (the tether stretch, ~0.5 m), not on their 3 km size.
    // h = 1e-5 balances the O(h²) truncation (tether stiffness makes f''' large) against
    // the O(ε |f| / h) roundoff; dividing by the actually represented step removes the
    // representation error of x ± h near 3000 m.
    constexpr double kStep = 1e-5;
    bench::PairState xp = x, xm = x, fp, fm;
    xp(j) += kStep;
    xm(j) -= kStep;
    system.CalcDerivative(0.0, xp, &fp);
    system.CalcDerivative(0.0, xm, &fm);
    J.col(j) = (fp - fm) / (xp(j) - xm(j));
  }
  return J;
}

// Central differences with h = 1e-5 carry a truncation error ~h²·f''' and a roundoff error
// ~ε|f|/h ≈ 1e-8 absolute; relative to the largest Jacobian entry (~1e4–1e5, tether
// stiffness over mass) both are far below 1e-6, the brief's level, used as the bound.
constexpr double kJacobianRelativeTolerance = 1e-6;

void ExpectJacobiansAgree(const Jacobian& jet, const Jacobian& fd, const char* what) {
  const double scale = jet.cwiseAbs().maxCoeff();
  const double diff = (jet - fd).cwiseAbs().maxCoeff();
  std::printf("%s: max |J_jet − J_fd| = %.3e of max |J| = %.3e (rel %.2e)\n", what, diff, scale,
              diff / scale);
  EXPECT_LT(diff, kJacobianRelativeTolerance * scale) << what;
  // Not trivially identical: the two methods differ by truncation/roundoff (nonzero), and
  // the Jacobian is not empty.
  EXPECT_GT(diff, 0.0) << what;
  EXPECT_GT(scale, 0.1) << what;  // at least the quaternion kinematics (½ ω entries)
}

bench::PairParameters AsymmetricPairParameters() {
  bench::PairParameters p = TetheredPairParameters();
  // Offset c.g. and products of inertia exercise every term of the forebody equations.
  p.forebody.I_Bcm_B = InertiaTensorFrom1974(232000.0, 11577000.0, 11000000.0, 3000.0, -5000.0,
                                             8000.0);
  p.forebody.p_BoBcm_B = Eigen::Vector3d(-12.0, 0.1, -0.2);
  p.p_BoBt_B = Eigen::Vector3d(13.5, 0.3, 0.1);
  return p;
}

TEST(TetheredPair, JetJacobianMatchesCentralDifferencesTaut) {
  const MultibodySystem system = Pair(AsymmetricPairParameters(), TetheredPairTether());
  bench::PairState x = TetheredPairInitialState();
  x.segment<3>(Idx::kWpx) << 0.2, -0.1, 0.3;
  ASSERT_FALSE(system.CalcLink(0.0, x, 0).slack);
  const Jacobian jet = JetJacobian(system, x);
  ExpectJacobiansAgree(jet, CentralDifferenceJacobian(system, x), "taut");
  // The tether couples the bodies: decelerator acceleration depends on forebody position.
  const double coupling = jet.block<3, 3>(Idx::kVpx, Idx::kPx).norm();
  EXPECT_GT(coupling, 1e3);
}

TEST(TetheredPair, JetJacobianMatchesCentralDifferencesSlack) {
  const MultibodySystem system = Pair(AsymmetricPairParameters(), TetheredPairTether());
  bench::PairState x = TetheredPairInitialState();
  x(Idx::kPpx + 2) -= 1.5;  // decelerator 1.5 m lower: L ≈ 1.2 m < L0 = 2 m
  ASSERT_TRUE(system.CalcLink(0.0, x, 0).slack);
  const Jacobian jet = JetJacobian(system, x);
  ExpectJacobiansAgree(jet, CentralDifferenceJacobian(system, x), "slack");
  // Slack: no coupling at all between the bodies.
  const double lower = jet.block<13, 13>(Idx::kDecelerator, Idx::kForebody).norm();
  const double upper = jet.block<13, 13>(Idx::kForebody, Idx::kDecelerator).norm();
  EXPECT_EQ(lower, 0.0);
  EXPECT_EQ(upper, 0.0);
}

TEST(TetheredPair, JetJacobianMatchesCentralDifferencesGeneralState) {
  // A tumbled, non-unit-quaternion state (the derivative must be right off the unit sphere
  // too, as RK stages are): the pair with a taut tether, and the lone decelerator with
  // apparent mass on (the engine's Kirchhoff equations; the engine's pair carries apparent
  // mass only through the 1974 laws, tested in quaternion_jacobian_test).
  const MultibodySystem system = Pair(AsymmetricPairParameters(), TetheredPairTether());
  const bench::PairParameters p = AsymmetricPairParameters();
  bench::PairState x = TetheredPairInitialState();
  x.segment<4>(Idx::kQ0) << 0.6, 0.1, -0.75, 0.3;
  x.segment<4>(Idx::kQp0) << 0.65, -0.2, 0.7, 0.1;
  x.segment<3>(Idx::kWx) << 0.3, -0.4, 0.2;
  x.segment<3>(Idx::kWpx) << -0.5, 0.6, 0.4;
  // Place the decelerator so the tether is taut at this attitude: Pc 3 m beyond Bt.
  const auto fb = UnpackRigidBody<double>(x, Idx::kForebody);
  const auto dc = UnpackRigidBody<double>(x, Idx::kDecelerator);
  const Eigen::Vector3d p_Bt = fb.PointPosition(Eigen::Vector3d(p.p_BoBt_B - p.forebody.p_BoBcm_B));
  const Eigen::Vector3d p_PcPo_I =
      -(dc.R_IB * Eigen::Vector3d(p.decelerator.confluence_distance, 0.0, 0.0));
  x.segment<3>(Idx::kPpx) = p_Bt + Eigen::Vector3d(1.0, -2.0, 2.0) + p_PcPo_I;
  ASSERT_FALSE(system.CalcLink(0.0, x, 0).slack);
  ExpectJacobiansAgree(JetJacobian(system, x), CentralDifferenceJacobian(system, x), "general");
  const test::ConstantApparentMass added{300.0, 150.0, 500.0, 20000.0};
  const auto lone = test::LoneDecelerator(added);
  ExpectJacobiansAgree(JetJacobian(lone, x), CentralDifferenceJacobian(lone, x),
                       "general, lone decelerator with apparent mass");
}

}  // namespace
}  // namespace drogue::core
