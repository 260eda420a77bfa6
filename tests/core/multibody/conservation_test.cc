/// Conservation in free flight (no gravity, no air): a tree of three rigid bodies and a riser
/// of beads, with damped tension-only links attached off the c.g., keeps its linear and
/// angular momentum (the links' forces are equal, opposite and along the line between their
/// attachment points); the quaternions stay unit after projection; a rolled axisymmetric body
/// keeps its roll (the results do not depend on the body axes' roll about its axis).

#include <cmath>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/numerics/integrators.h"
#include "tests/benchmarks/tethered_pair_case.h"
#include "tests/core/multibody/chain_model.h"

using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::NodeInitialState;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::numerics::Rk4Step;

namespace drogue::core::multibody {
namespace {

constexpr double kStep = 2e-4;     // [s] RK4; the stiffest bead segment's period is ~4 ms
constexpr double kDuration = 3.0;  // [s] several taut/slack cycles of every link
/// Linear momentum is a linear invariant: RK4 keeps it to rounding, ~1e-16 relative per step
/// over 15 000 steps (measured ~2e-14).
constexpr double kLinearMomentumRelTol = 1e-12;
/// Angular momentum is quadratic: RK4 keeps it only to its truncation error; at this step the
/// measured drift is 1.2e-9 relative (a wrong lever arm gives far more; see the report).
constexpr double kAngularMomentumRelTol = 1e-8;
/// |q| after projection: one rounding of the normalization.
constexpr double kUnitNormTol = 4e-16;

TEST(MultibodyConservation, MomentumAndAngularMomentumInFreeFlight) {
  const test::ChainCase c = test::MakeChain(4, 0.0, 30.0);
  const MultibodySystem system(c.model);
  Eigen::VectorXd x = system.PackState(c.initial);
  const Eigen::Vector3d p0 = system.CalcLinearMomentum(x);
  const Eigen::Vector3d h0 = system.CalcAngularMomentum(x);
  int taut_steps = 0;
  const long n = static_cast<long>(kDuration / kStep);
  double worst_p = 0.0, worst_h = 0.0, worst_norm = 0.0;
  for (long i = 0; i < n; ++i) {
    Rk4Step(system, static_cast<double>(i) * kStep, kStep, &x);
    worst_p = std::max(worst_p, (system.CalcLinearMomentum(x) - p0).norm() / p0.norm());
    worst_h = std::max(worst_h, (system.CalcAngularMomentum(x) - h0).norm() / h0.norm());
    for (int node = 0; node < 3; ++node) {
      const int o = system.layout().offset(node) + RigidBodyStateIndex::kQ0;
      worst_norm = std::max(worst_norm, std::abs(x.segment<4>(o).norm() - 1.0));
    }
    for (int l = 0; l < static_cast<int>(c.model.links.size()); ++l) {
      if (!system.CalcLink(0.0, x, l).slack) ++taut_steps;
    }
  }
  EXPECT_GT(taut_steps, n);  // the links do carry load
  EXPECT_LT(worst_p, kLinearMomentumRelTol);
  EXPECT_LT(worst_h, kAngularMomentumRelTol);
  EXPECT_LT(worst_norm, kUnitNormTol);
  RecordProperty("linear_momentum_drift", std::to_string(worst_p));
  RecordProperty("angular_momentum_drift", std::to_string(worst_h));
}

/// The benchmark pair with its axisymmetric chute rolled by 40° about the chute's own X
/// axis (its attachment lies on that axis): every position, and the chute's axis, are the
/// same trajectory up to rounding.
TEST(MultibodyConservation, RolledAxisymmetricBodyKeepsItsRoll) {
  constexpr double kRoll = 40.0 * M_PI / 180.0;  // [rad]
  /// Positions after 2 s agree to the rounding of ~10⁴ RK4 steps on 3 km: ~1e-9 m measured.
  constexpr double kPositionTol = 1e-7;  // [m]
  const MultibodySystem system(
      bench::PairModel(bench::TetheredPairParameters(), bench::TetheredPairTether()));
  const Eigen::VectorXd x0(bench::TetheredPairInitialState());
  std::vector<NodeInitialState> rolled = system.UnpackState(x0);
  const Eigen::Quaterniond roll(Eigen::AngleAxisd(kRoll, Eigen::Vector3d::UnitX()));
  rolled[1].q_IB = rolled[1].q_IB * roll;        // B' = B rotated by the roll
  rolled[1].w_IB_B = roll.conjugate() * rolled[1].w_IB_B;  // the same ω, in the new axes
  Eigen::VectorXd x = x0;
  Eigen::VectorXd y = system.PackState(rolled);
  for (int i = 0; i < 2000; ++i) {
    Rk4Step(system, i * 1e-3, 1e-3, &x);
    Rk4Step(system, i * 1e-3, 1e-3, &y);
  }
  const auto a = system.UnpackState(x);
  const auto b = system.UnpackState(y);
  for (int node = 0; node < 2; ++node) {
    EXPECT_LT((a[node].p_IBcm_I - b[node].p_IBcm_I).norm(), kPositionTol) << node;
  }
  const Eigen::Vector3d axis_a = a[1].q_IB.normalized() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d axis_b = b[1].q_IB.normalized() * Eigen::Vector3d::UnitX();
  EXPECT_LT((axis_a - axis_b).norm(), 1e-9);
  // And the roll is kept: B' is still B rotated by the same roll about its axis.
  const Eigen::Quaterniond relative = a[1].q_IB.normalized().conjugate() * b[1].q_IB.normalized();
  EXPECT_NEAR(Eigen::AngleAxisd(relative).angle(), kRoll, 1e-9);
}

}  // namespace
}  // namespace drogue::core::multibody
