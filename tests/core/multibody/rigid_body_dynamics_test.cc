/// Tests of core/models/rigid_body_dynamics.h through the engine's single-body system: the
/// 1974 inertia sign convention, torque-free motion against the closed-form references of
/// validation/torque_free_rigid_body/, conservation over 100 s, and tumbling through θ = ±90°.

#include "core/models/rigid_body_dynamics.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/numerics/integrators.h"
#include "core/multibody/multibody_system.h"
#include "tests/core/multibody/single_body_system.h"
#include "tests/core/multibody/quat_test_util.h"

using drogue::core::models::BodyLoad;
using drogue::core::models::CalcQuaternionRate;
using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::models::InertiaTensorFrom1974;
using drogue::core::models::RigidBodyKinematics;
using drogue::core::models::RigidBodyParameters;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::numerics::Rk4Step;
using drogue::core::models::RotationMatrixFromQuaternion;
using drogue::core::models::Vector3;

namespace drogue::core {
namespace {

using test::RigidBodyStated;
using test::SingleBodySystem;

using test::AttitudeErrorAngle;
using test::CsvTable;
using test::ReferencePath;
using Idx = RigidBodyStateIndex;

constexpr double kEps = 2.220446049250313e-16;

RigidBodyStated MakeState(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                          const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
  RigidBodyStated x;
  x.segment<3>(Idx::kPx) = p;
  x.segment<3>(Idx::kVx) = v;
  x(Idx::kQ0) = q.w();
  x.segment<3>(Idx::kQ0 + 1) = q.vec();
  x.segment<3>(Idx::kWx) = w;
  return x;
}

Eigen::Quaterniond QuaternionOf(const RigidBodyStated& x) {
  return Eigen::Quaterniond(x(Idx::kQ0), x(Idx::kQ0 + 1), x(Idx::kQ0 + 2), x(Idx::kQ0 + 3));
}

TEST(RigidBodyDynamics, InertiaTensorFollows1974KineticEnergySigns) {
  // 2T = Ixx ωx² + Iyy ωy² + Izz ωz² − 2 (Iyz ωy ωz + Ixz ωx ωz + Ixy ωx ωy) (report's T).
  const double ixx = 3, iyy = 5, izz = 7, ixy = 0.3, ixz = -0.4, iyz = 0.5;
  const Eigen::Matrix3d I = InertiaTensorFrom1974(ixx, iyy, izz, ixy, ixz, iyz);
  const Eigen::Vector3d w(0.7, -1.1, 1.9);
  const double two_t = ixx * w.x() * w.x() + iyy * w.y() * w.y() + izz * w.z() * w.z() -
                       2.0 * (iyz * w.y() * w.z() + ixz * w.x() * w.z() + ixy * w.x() * w.y());
  // An identity of a few products: a few ulps of the largest term.
  constexpr double kIdentityTolerance = 16 * kEps;
  EXPECT_NEAR(w.dot(I * w), two_t, kIdentityTolerance * 30.0);
  EXPECT_TRUE(I.isApprox(I.transpose()));
}

TEST(RigidBodyDynamics, QuaternionRateMatchesHamiltonProduct) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
  const Eigen::Vector3d w(0.4, -1.3, 2.2);
  const Eigen::Quaterniond p = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  const Eigen::Vector4d qdot = CalcQuaternionRate(q, w);
  constexpr double kTolerance = 8 * kEps;  // a handful of rounded products
  EXPECT_NEAR(qdot(0), 0.5 * p.w(), kTolerance);
  EXPECT_NEAR(qdot(1), 0.5 * p.x(), kTolerance);
  EXPECT_NEAR(qdot(2), 0.5 * p.y(), kTolerance);
  EXPECT_NEAR(qdot(3), 0.5 * p.z(), kTolerance);
  // R from the homogeneous form equals Eigen's for a unit q, and is invariant to scaling.
  EXPECT_TRUE(RotationMatrixFromQuaternion(q).isApprox(q.toRotationMatrix(), 1e-15));
  const Eigen::Quaterniond q2(2.0 * q.w(), 2.0 * q.x(), 2.0 * q.y(), 2.0 * q.z());
  EXPECT_TRUE(RotationMatrixFromQuaternion(q2).isApprox(q.toRotationMatrix(), 1e-15));
}

/// A constant force (0, 0, 4) N at O, body axes.
struct ForceAtO {
  template <typename T>
  void CalcLoads(double, const RigidBodyKinematics<T>&, const RigidBodyKinematics<T>*,
                 BodyLoad<T>* fb, BodyLoad<T>*) const {
    fb->f_B = Vector3<T>(T(0.0), T(0.0), T(4.0));
  }
};

TEST(RigidBodyDynamics, OffsetCgTurnsForceAtOIntoMoment) {
  // A force at O on a body whose c.g. is offset from O gives moment p_BcmBo × f.
  RigidBodyParameters p;
  p.mass = 2.0;
  p.I_Bcm_B = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  p.p_BoBcm_B = Eigen::Vector3d(-1.5, 0.0, 0.0);
  const SingleBodySystem<ForceAtO> system(p, Eigen::Vector3d::Zero());
  const RigidBodyStated x =
      MakeState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                Eigen::Vector3d::Zero());
  RigidBodyStated xdot;
  system(0.0, x, xdot);
  // p_BcmBo_B = (1.5, 0, 0); (1.5, 0, 0) × (0, 0, 4) = (0, −6, 0); ẇy = −6 / 2.
  EXPECT_DOUBLE_EQ(xdot(Idx::kWx + 1), -3.0);
  EXPECT_DOUBLE_EQ(xdot(Idx::kVx + 2), 2.0);
}

struct TorqueFreeResult {
  double max_rate_error;      ///< [rad/s] over all rows
  double max_attitude_error;  ///< [rad]
  double max_position_error;  ///< [m] (cylinder case only)
};

/// Runs the single body on the CSV's own time grid with DP5(4) at the given tolerances.
TorqueFreeResult RunAgainstReference(const CsvTable& ref, const std::vector<double>& inertia,
                                     const std::string& rate_prefix, const std::string& q_prefix,
                                     const Eigen::Vector3d& g_I, double rtol, bool with_position) {
  RigidBodyParameters body;
  body.mass = 1.0;
  body.I_Bcm_B = Eigen::Vector3d(inertia[0], inertia[1], inertia[2]).asDiagonal();
  const SingleBodySystem<> system(body, g_I);
  const auto rate = [&](std::size_t row, int i) {
    static const char* kSuffix[3] = {"x", "y", "z"};
    if (rate_prefix == "w") return ref(row, std::string("w") + kSuffix[i] + "_body_rad_s");
    static const char* kPqr[3] = {"p_rad_s", "q_rad_s", "r_rad_s"};
    return ref(row, kPqr[i]);
  };
  const auto quat = [&](std::size_t row) {
    return Eigen::Quaterniond(ref(row, q_prefix), ref(row, "quat1"), ref(row, "quat2"),
                              ref(row, "quat3"));
  };
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), v0 = Eigen::Vector3d::Zero();
  if (with_position) {
    p0 = {ref(0, "x_m"), ref(0, "y_m"), ref(0, "z_m")};
    v0 = {ref(0, "vx_m_s"), ref(0, "vy_m_s"), ref(0, "vz_m_s")};
  }
  RigidBodyStated x = MakeState(p0, v0, quat(0), {rate(0, 0), rate(0, 1), rate(0, 2)});
  std::vector<double> times;
  for (std::size_t i = 0; i < ref.rows(); ++i) times.push_back(ref(i, "time_s"));
  DormandPrinceOptions options;
  options.rtol = rtol;
  options.atol = rtol;
  DormandPrince54<SingleBodySystem<>, RigidBodyStated> dp(system, options);
  TorqueFreeResult result{0.0, 0.0, 0.0};
  std::size_t row = 0;
  dp.Integrate(times.front(), &x, times.back(), times, [&](double, const RigidBodyStated& y) {
    const Eigen::Vector3d w_ref(rate(row, 0), rate(row, 1), rate(row, 2));
    result.max_rate_error =
        std::max(result.max_rate_error, (y.segment<3>(Idx::kWx) - w_ref).cwiseAbs().maxCoeff());
    result.max_attitude_error =
        std::max(result.max_attitude_error, AttitudeErrorAngle(QuaternionOf(y), quat(row)));
    if (with_position) {
      const Eigen::Vector3d p_ref(ref(row, "x_m"), ref(row, "y_m"), ref(row, "z_m"));
      result.max_position_error =
          std::max(result.max_position_error, (y.segment<3>(Idx::kPx) - p_ref).norm());
    }
    ++row;
  });
  EXPECT_EQ(row, ref.rows());
  return result;
}

// The adaptive integrator's tolerance for the reference comparisons, and the bound the
// comparison is held to. The local error is held to rtol per step; over the run the global
// error grows with the number of steps (~1e3–1e4) and, for the near-separatrix top, with the
// exponential sensitivity of the flip times. Measured: brick 3e-11 rad/s and 2e-10 rad, top
// 2e-8 rad/s (rates ~15 rad/s) and 2e-9 rad, cylinder 2e-10 and 7e-10. 1e-7 (rad/s, rad,
// scaled by the rate magnitude for the top) keeps a margin of 50–1000 while any modelling
// error (a wrong sign, a transposed rotation) gives errors of order 1.
constexpr double kReferenceRtol = 1e-11;
constexpr double kReferenceTolerance = 1e-7;

TEST(RigidBodyDynamics, TorqueFreeBrickMatchesClosedForm) {
  const CsvTable ref(ReferencePath(
      "torque_free_rigid_body/brick_torque_free_reference_nesc_case2_inertia.csv"));
  // slug·ft² values of the README (only ratios matter; the 6-digit SI values carry 1e-6
  // relative rounding in the ratios, which alone would give 7e-6 rad/s errors).
  const auto r = RunAgainstReference(ref, {0.00189422, 0.006211019, 0.007194665}, "pqr",
                                     "quat0_body_to_inertial", Eigen::Vector3d::Zero(),
                                     kReferenceRtol, false);
  RecordProperty("max_rate_error", std::to_string(r.max_rate_error));
  std::printf("brick: max |dw| = %.3e rad/s, max attitude error = %.3e rad\n", r.max_rate_error,
              r.max_attitude_error);
  EXPECT_LT(r.max_rate_error, kReferenceTolerance);
  EXPECT_LT(r.max_attitude_error, kReferenceTolerance);
}

TEST(RigidBodyDynamics, TorqueFreeAsymmetricTopNearSeparatrixMatchesClosedForm) {
  const CsvTable ref(ReferencePath("torque_free_rigid_body/"
                                "asymmetric_top_near_intermediate_axis_reference_jsbsim_case.csv"));
  const auto r = RunAgainstReference(ref, {10.0, 20.0, 26.0}, "pqr", "quat0_body_to_inertial",
                                     Eigen::Vector3d::Zero(), kReferenceRtol, false);
  std::printf("asymmetric top: max |dw| = %.3e rad/s, max attitude error = %.3e rad\n",
              r.max_rate_error, r.max_attitude_error);
  // Rates of ~15 rad/s: the bound scales with the rate magnitude.
  EXPECT_LT(r.max_rate_error, 15.0 * kReferenceTolerance);
  EXPECT_LT(r.max_attitude_error, kReferenceTolerance);
}

TEST(RigidBodyDynamics, AxisymmetricCylinderInGravityMatchesClosedForm) {
  const CsvTable ref(ReferencePath(
      "torque_free_rigid_body/axisymmetric_cylinder_free_body_reference_drake_case.csv"));
  // Transverse I = 0.04 about x and y, axial J = 0.02 about z; world z up, g = −9.81.
  const auto r = RunAgainstReference(ref, {0.04, 0.04, 0.02}, "w", "quat0_body_to_world",
                                     Eigen::Vector3d(0.0, 0.0, -9.81), kReferenceRtol, true);
  std::printf("cylinder: max |dw| = %.3e, attitude %.3e rad, position %.3e m\n",
              r.max_rate_error, r.max_attitude_error, r.max_position_error);
  EXPECT_LT(r.max_rate_error, kReferenceTolerance);
  EXPECT_LT(r.max_attitude_error, kReferenceTolerance);
  // Position is a quadratic in t that RK integrates exactly up to roundoff of ~|p| ≈ 500 m.
  constexpr double kPositionTolerance = 1e-9;
  EXPECT_LT(r.max_position_error, kPositionTolerance);
}

TEST(RigidBodyDynamics, ConservesEnergyAndMomentumOver100s) {
  // Full inertia tensor with products (not principal axes), asymmetric, 100 s, practical
  // tolerance rtol = 1e-11 (28k evaluations per 100 s). Both invariants are held to 1e-9 relative (the brief's bound).
  RigidBodyParameters body;
  body.mass = 10.0;
  body.I_Bcm_B = InertiaTensorFrom1974(4.0, 9.0, 11.0, 0.8, -0.5, 1.2);
  const SingleBodySystem<> system(body, Eigen::Vector3d::Zero());
  RigidBodyStated x = MakeState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.6, 2.0, -0.9));
  const double e0 = system.CalcRotationalEnergy(x);
  const Eigen::Vector3d h0 = system.CalcAngularMomentumAboutCm(x);
  DormandPrinceOptions options;
  options.rtol = 1e-11;
  options.atol = 1e-12;
  DormandPrince54<SingleBodySystem<>, RigidBodyStated> dp(system, options);
  std::vector<double> out;
  for (int i = 0; i <= 1000; ++i) out.push_back(0.1 * i);
  double max_energy = 0.0, max_momentum = 0.0, max_norm = 0.0;
  const auto stats = dp.Integrate(0.0, &x, 100.0, out, [&](double, const RigidBodyStated& y) {
    max_energy = std::max(max_energy, std::abs(system.CalcRotationalEnergy(y) - e0) / e0);
    max_momentum =
        std::max(max_momentum, (system.CalcAngularMomentumAboutCm(y) - h0).norm() / h0.norm());
    max_norm = std::max(max_norm, std::abs(QuaternionOf(y).norm() - 1.0));
  });
  std::printf("100 s: %ld evaluations, energy drift %.2e, momentum drift %.2e, |q|-1 %.1e\n",
              stats.rhs_evaluations, max_energy, max_momentum, max_norm);
  constexpr double kConservationTolerance = 1e-9;  // the brief's requirement
  EXPECT_LT(max_energy, kConservationTolerance);
  EXPECT_LT(max_momentum, kConservationTolerance);
  // Renormalized after each step: |q| − 1 is the roundoff of one normalization.
  constexpr double kUnitNormTolerance = 4 * kEps;
  EXPECT_LT(max_norm, kUnitNormTolerance);
}

/// The 1974 pitch angle θ (nose up) of the body x axis: sin θ = (X_b)·Z.
double PitchAngle(const RigidBodyStated& x) {
  const Eigen::Matrix3d R = RotationMatrixFromQuaternion(QuaternionOf(x));
  return std::asin(std::clamp(R(2, 0), -1.0, 1.0));
}

/// Local error of one RK4 step of size h, measured against 64 substeps, along a trajectory
/// that tumbles end over end through θ = ±90°; returns the mean local error (attitude angle
/// plus h·|Δω|) inside |θ| > 80° and outside |θ| < 60°.
///
/// The body is the benchmark booster, axisymmetric about X_b, with a small spin: its torque-free
/// motion is symmetric under rotation about X_b, so |ω| and |ω̇| are constant along the orbit
/// and the exact local error of a step does not depend on where the body points. Any
/// dependence of the error on θ would be the formulation's.
std::pair<double, double> LocalErrorNearAndAwayFromVertical(const Eigen::Vector3d& w0, double h,
                                                            double duration) {
  RigidBodyParameters body;
  body.mass = 65000.0;
  body.I_Bcm_B = Eigen::Vector3d(232000.0, 11577000.0, 11577000.0).asDiagonal();
  const SingleBodySystem<> system(body, Eigen::Vector3d(0.0, 0.0, -9.81));
  RigidBodyStated x = MakeState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                Eigen::Quaterniond::Identity(), w0);
  double near_sum = 0.0, far_sum = 0.0;
  int near_n = 0, far_n = 0;
  const int steps = static_cast<int>(duration / h);
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    RigidBodyStated coarse = x;
    Rk4Step(system, t, h, &coarse);
    RigidBodyStated fine = x;
    for (int j = 0; j < 64; ++j) Rk4Step(system, t + j * h / 64, h / 64, &fine);
    const double e = AttitudeErrorAngle(QuaternionOf(coarse), QuaternionOf(fine)) +
                     (coarse.segment<3>(Idx::kWx) - fine.segment<3>(Idx::kWx)).norm() * h;
    const double theta = std::abs(PitchAngle(x));
    if (theta > 80.0 * M_PI / 180.0) {
      near_sum += e;
      ++near_n;
    } else if (theta < 60.0 * M_PI / 180.0) {
      far_sum += e;
      ++far_n;
    }
    x = fine;
  }
  EXPECT_GT(near_n, 0);
  EXPECT_GT(far_n, 0);
  return {near_sum / near_n, far_sum / far_n};
}

// The exact local error is the same everywhere on this orbit (see above); what remains is the
// roundoff of the error measure itself (errors ~1e-10 measured on numbers ~1, i.e. ~1e-6
// relative) and of the reference. 1 % is far above that and far below the Euler-angle
// formulation's 1/cos θ growth (factors ≫ 10 within a degree of vertical).
constexpr double kVerticalErrorRatioTolerance = 0.01;

TEST(RigidBodyDynamics, TumblingThroughVerticalFastPassage) {
  // 1 rad/s pitch: ~3 passages through vertical in 10 s, 9° per step.
  const auto [near, far] = LocalErrorNearAndAwayFromVertical({0.3, 1.0, 0.0}, 0.16, 20.0);
  std::printf("fast tumble: mean local error near vertical %.6e, elsewhere %.6e\n", near, far);
  EXPECT_NEAR(near / far, 1.0, kVerticalErrorRatioTolerance);
}

TEST(RigidBodyDynamics, TumblingThroughVerticalSlowPassage) {
  // 0.02 rad/s pitch: one passage through vertical every ~150 s, 2.3° of pitch per step
  // (a step long enough for the local error to stand well above roundoff).
  const auto [near, far] = LocalErrorNearAndAwayFromVertical({0.05, 0.02, 0.0}, 2.0, 800.0);
  std::printf("slow tumble: mean local error near vertical %.6e, elsewhere %.6e\n", near, far);
  EXPECT_NEAR(near / far, 1.0, kVerticalErrorRatioTolerance);
}

}  // namespace
}  // namespace drogue::core
