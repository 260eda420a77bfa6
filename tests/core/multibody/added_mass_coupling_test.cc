// The v–ω coupling block of the decelerator's lateral added mass (AddedMassTerms::coupling;
// core/models/coupled_added_mass.h) against the invariants of Kirchhoff's equations. A
// lone decelerator (tether never taut, no gravity, no loads) in an ideal fluid at rest, with
// MPAS riding at a distance d ahead of Po (c = MPAS·d), keeps
//   the inertial impulse P_I = R_IP·P_B,
//   its angular impulse about a fixed inertial point, L_I = p_IPo_I × P_I + R_IP·H_B,
//   and, with a constant mass matrix, the energy ½·νᵀMν = ½(v·P_B + ω·H_B),
// where P_B, H_B include the c terms. With the mass matrix growing in time (the Kirchhoff
// rates Ṁ, J̇, ċ) P_I and L_I are still constant. A wrong sign or factor of a c term in the
// equations breaks all three by O(c·ω·v/P); the momenta computed with −c (what a sign error
// in the impulse would give) are shown to drift well beyond the tolerance.

#include <cmath>

#include <Eigen/Geometry>
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "core/numerics/integrators.h"
#include "core/multibody/multibody_system.h"
#include "tests/core/multibody/lone_decelerator.h"

using drogue::core::multibody::ApparentMass;
using drogue::core::models::AsDecelerator;
using drogue::core::models::CalcDeceleratorImpulse;
using drogue::core::models::DeceleratorImpulse;
using drogue::core::models::DeceleratorKinematics;
using drogue::core::models::ForceTorqueAboutCm;
using drogue::core::numerics::IntegrateRk4;
using drogue::core::multibody::KirchhoffDecelerator;
using drogue::core::models::RigidBodyKinematics;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::UnpackRigidBody;
using drogue::core::multibody::WriteKirchhoffDeceleratorDerivative;

namespace drogue::core {
namespace {

using Idx = bench::PairStateIndex;

/// Apparent mass with the coupling block, each entry value0 + rate·t (t ≥ 0).
struct CoupledApparentMass {
  static constexpr bool kIsZero = false;
  double axial_mass = 0, transverse_mass = 0;        ///< [kg] at t = 0
  double axial_inertia = 0, transverse_inertia = 0;  ///< [kg m²] at t = 0
  double lateral_moment = 0;                         ///< [kg m] c = MPAS·d at t = 0
  double transverse_mass_rate = 0;                   ///< [kg/s]
  double transverse_inertia_rate = 0;                ///< [kg m²/s]
  double lateral_moment_rate = 0;                    ///< [kg m/s]

  template <typename T>
  ApparentMass<T> Calc(double t) const {
    ApparentMass<T> a;
    a.axial_mass = T(axial_mass);
    a.transverse_mass = T(transverse_mass + transverse_mass_rate * t);
    a.axial_inertia = T(axial_inertia);
    a.transverse_inertia = T(transverse_inertia + transverse_inertia_rate * t);
    a.transverse_mass_rate = T(transverse_mass_rate);
    a.transverse_inertia_rate = T(transverse_inertia_rate);
    a.lateral_moment = T(lateral_moment + lateral_moment_rate * t);
    a.lateral_moment_rate = T(lateral_moment_rate);
    a.coupled = true;
    return a;
  }
};

using CoupledSystem = test::LoneDeceleratorSystem<CoupledApparentMass>;

/// [s] duration: several turns at |ω| ~ 2 rad/s.
constexpr double kDuration = 3.0;
/// [s] RK4 step: the motion is smooth on the 0.3 s scale (1/|ω|, M/Ṁ), so the global error
/// ∝ h⁴ is ~1e-11 relative.
constexpr double kStep = 1e-3;

/// The sample-sized decelerator's mass and inertias (400 kg; IYPB 51 000 kg m²) with a lateral
/// added mass of 300 kg at d = 6 m (MPAS·d² = 10 800 kg m² is part of the transverse inertia).
CoupledApparentMass SampleLikeAddedMass() {
  CoupledApparentMass a;
  a.axial_mass = 500.0;
  a.transverse_mass = 300.0;
  a.axial_inertia = 0.0;
  a.transverse_inertia = 300.0 * 36.0;
  a.lateral_moment = 300.0 * 6.0;
  return a;
}

/// Relative drift allowed of P_I, L_I and the energy: the RK4 error (kStep) with margin.
constexpr double kConservationRelative = 1e-9;
/// The drift the momenta computed with −c must exceed: far beyond the tolerance, so that the
/// invariants do see the coupling (c·ω ~ 0.3 of M·v here).
constexpr double kWrongSignDriftAtLeast = 1e-3;

using test::ConstantApparentMass;
using test::LoneDecelerator;
constexpr auto StateWith = test::LoneDeceleratorState;

/// P_I, L_I (about the inertial origin) and ½νᵀMν of the decelerator at time t, with the
/// coupling taken as sign·c (sign = −1: a wrong-sign impulse).
struct Invariants {
  Eigen::Vector3d P_I, L_I;
  double energy = 0;
};

Invariants CalcInvariants(const CoupledSystem& system, const CoupledApparentMass& added,
                          const bench::PairState& x, double t, double sign = 1.0) {
  const auto dc = UnpackRigidBody<double>(x, Idx::kDecelerator);
  const DeceleratorKinematics<double> P = AsDecelerator(dc);
  const auto& d = system.parameters().decelerator;
  const ApparentMass<double> a = added.Calc<double>(t);
  const Eigen::Vector3d M(d.mass + a.axial_mass, d.mass + a.transverse_mass,
                          d.mass + a.transverse_mass);
  const Eigen::Vector3d J(d.axial_inertia + a.axial_inertia,
                          d.transverse_inertia + a.transverse_inertia,
                          d.transverse_inertia + a.transverse_inertia);
  const Eigen::Vector3d v_B = P.v_IPo_P();
  const DeceleratorImpulse<double> h =
      CalcDeceleratorImpulse<double>(M, J, sign * a.lateral_moment, v_B, P.w_IP_P);
  Invariants out;
  out.P_I = P.R_IP * h.P_B;
  out.L_I = P.p_IPo_I.cross(out.P_I) + P.R_IP * h.H_B;
  out.energy = 0.5 * (v_B.dot(h.P_B) + P.w_IP_P.dot(h.H_B));
  return out;
}

double Relative(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() / b.norm();
}

/// Integrates from x0 over kDuration and checks P_I and L_I; returns the final state.
bench::PairState ExpectImpulsesKept(const CoupledSystem& system, const CoupledApparentMass& added,
                                  const bench::PairState& x0) {
  bench::PairState x = x0;
  IntegrateRk4(system, 0.0, kDuration, kStep, &x);
  const Invariants i0 = CalcInvariants(system, added, x0, 0.0);
  const Invariants i1 = CalcInvariants(system, added, x, kDuration);
  EXPECT_LT(Relative(i1.P_I, i0.P_I), kConservationRelative);
  EXPECT_LT(Relative(i1.L_I, i0.L_I), kConservationRelative);
  return x;
}

TEST(AddedMassCoupling, ConstantMassKeepsImpulseAngularImpulseAndEnergy) {
  const CoupledApparentMass added = SampleLikeAddedMass();
  const CoupledSystem system = LoneDecelerator(added);
  // A "random" (fixed) state: all six components of ν nonzero, v and ω not aligned.
  const Eigen::Quaterniond q_IP(Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 0.8).normalized()));
  const bench::PairState x0 = StateWith(q_IP, Eigen::Vector3d(60.0, -25.0, 40.0),
                                      Eigen::Vector3d(0.7, -1.6, 2.1));
  const bench::PairState x = ExpectImpulsesKept(system, added, x0);
  const Invariants i0 = CalcInvariants(system, added, x0, 0.0);
  const Invariants i1 = CalcInvariants(system, added, x, kDuration);
  EXPECT_LT(std::abs(i1.energy - i0.energy) / i0.energy, kConservationRelative);
  // Not trivial: the velocity turned by O(1), and the momenta with −c are not conserved.
  EXPECT_GT((x.segment<3>(Idx::kVpx) - x0.segment<3>(Idx::kVpx)).norm(),
            0.1 * x0.segment<3>(Idx::kVpx).norm());
  const Invariants w0 = CalcInvariants(system, added, x0, 0.0, -1.0);
  const Invariants w1 = CalcInvariants(system, added, x, kDuration, -1.0);
  EXPECT_GT(Relative(w1.P_I, w0.P_I), kWrongSignDriftAtLeast);
  EXPECT_GT(Relative(w1.L_I, w0.L_I), kWrongSignDriftAtLeast);
}

TEST(AddedMassCoupling, GrowingMassKeepsImpulseAndAngularImpulse) {
  CoupledApparentMass added = SampleLikeAddedMass();
  // The lateral mass grows at 400 kg/s at d = 6 m: MPAS·d at 2400 kg m/s, MPAS·d² at
  // 14 400 kg m²/s (positive definite throughout: M_s·J_t − c² ≥ m·MPAS·d²).
  added.transverse_mass_rate = 400.0;
  added.lateral_moment_rate = 400.0 * 6.0;
  added.transverse_inertia_rate = 400.0 * 36.0;
  const CoupledSystem system = LoneDecelerator(added);
  const Eigen::Quaterniond q_IP(Eigen::AngleAxisd(-0.4, Eigen::Vector3d(1, 0.5, 0.2).normalized()));
  const bench::PairState x0 = StateWith(q_IP, Eigen::Vector3d(-30.0, 45.0, 20.0),
                                      Eigen::Vector3d(-0.9, 1.3, 1.8));
  const bench::PairState x = ExpectImpulsesKept(system, added, x0);
  // Not trivial: the apparent mass grew by O(1), so the velocity changed by O(1).
  EXPECT_GT((x.segment<3>(Idx::kVpx) - x0.segment<3>(Idx::kVpx)).norm(),
            0.3 * x0.segment<3>(Idx::kVpx).norm());
  const Invariants w0 = CalcInvariants(system, added, x0, 0.0, -1.0);
  const Invariants w1 = CalcInvariants(system, added, x, kDuration, -1.0);
  EXPECT_GT(Relative(w1.L_I, w0.L_I), kWrongSignDriftAtLeast);
}

/// The coupled equations with c = 0 are the diagonal ones (the listing's form): the same
/// derivative to rounding, for double and a ceres::Jet.
TEST(AddedMassCoupling, ZeroCouplingIsTheDiagonalForm) {
  CoupledApparentMass coupled = SampleLikeAddedMass();
  coupled.lateral_moment = 0.0;
  ConstantApparentMass diagonal;
  diagonal.axial_mass = coupled.axial_mass;
  diagonal.transverse_mass = coupled.transverse_mass;
  diagonal.transverse_inertia = coupled.transverse_inertia;
  const CoupledSystem a = LoneDecelerator(coupled);
  const auto b = LoneDecelerator(diagonal);
  const Eigen::Quaterniond q_IP(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()));
  const bench::PairState x = StateWith(q_IP, Eigen::Vector3d(50, 10, -20), Eigen::Vector3d(1, -2, 0.5));
  bench::PairState da, db;
  a.CalcDerivative(0.0, x, &da);
  b.CalcDerivative(0.0, x, &db);
  // Identities in rounding: (J·r − 0)/(M·J − 0) vs r/M, a few ulps of the largest entry.
  constexpr double kRoundingRelative = 1e-14;
  EXPECT_LT((da - db).norm(), kRoundingRelative * db.norm());
  using J6 = ceres::Jet<double, 6>;
  bench::PairStateOf<J6> xj = x.cast<J6>();
  for (int k = 0; k < 6; ++k) xj(k < 3 ? Idx::kVpx + k : Idx::kWpx + k - 3).v[k] = 1.0;
  bench::PairStateOf<J6> dj;
  a.CalcDerivative(0.0, xj, &dj);
  for (int i = 0; i < Idx::kSize; ++i) EXPECT_NEAR(dj(i).a, da(i), kRoundingRelative * da.norm());
}

/// [kg] the sample-sized decelerator's mass (1974: XMP) in the unsteady-wind tests.
constexpr double kWindBodyMass = 400.0;

/// The decelerator's 13 rates, no loads, in air moving at wind_I [m/s] with rate
/// wind_rate_I [m/s²] (an unsteady wind: ẇ ≠ 0), apparent mass `a` (its moving-air fields set
/// here from the state, as core/multibody/case_1974_laws.h does). Sample-sized body (400 kg,
/// IXPB 9 000, IYPB 51 000 kg m²).
Eigen::Matrix<double, 13, 1> RatesInWind(ApparentMass<double> a, const Eigen::Quaterniond& q_IP,
                                         const Eigen::Vector3d& v_IPo_I,
                                         const Eigen::Vector3d& w_IP_P,
                                         const Eigen::Vector3d& wind_I,
                                         const Eigen::Vector3d& wind_rate_I) {
  using RIdx = RigidBodyStateIndex;
  Eigen::Matrix<double, 13, 1> x = Eigen::Matrix<double, 13, 1>::Zero();
  x.segment<3>(RIdx::kVx) = v_IPo_I;
  x(RIdx::kQ0) = q_IP.w();
  x.segment<3>(RIdx::kQ0 + 1) = q_IP.vec();
  x.segment<3>(RIdx::kWx) = w_IP_P;
  const RigidBodyKinematics<double> k = UnpackRigidBody<double>(x, 0);
  const Eigen::Matrix3d R_PI = k.R_IB.transpose();
  a.moving_air = true;
  a.v_air_P = R_PI * (v_IPo_I - wind_I);
  a.wind_rate_P = R_PI * wind_rate_I;
  KirchhoffDecelerator d;
  d.mass = kWindBodyMass;
  d.axial_inertia = 9000.0;
  d.transverse_inertia = 51000.0;
  Eigen::Matrix<double, 13, 1> xdot;
  WriteKirchhoffDeceleratorDerivative(d, k, ForceTorqueAboutCm<double>(), a, &xdot, 0);
  return xdot;
}

/// A tumbling decelerator crossing a 12 m/s wind that changes at ~3 m/s² along its path (a
/// shear of 0.05 1/s crossed at 60 m/s).
const Eigen::Quaterniond kWindAttitude(Eigen::AngleAxisd(0.7,
                                                         Eigen::Vector3d(1, -2, 2).normalized()));
const Eigen::Vector3d kWindBodyVelocity_I(30.0, -8.0, 60.0);
const Eigen::Vector3d kWindRates_P(0.4, -1.1, 0.9);
const Eigen::Vector3d kWind_I(10.0, 6.0, 0.0);
const Eigen::Vector3d kWindRate_I(2.5, 1.5, -0.4);

/// The sample-like apparent mass as ApparentMass, with or without the coupling block.
ApparentMass<double> SampleLikeApparentMass(bool coupled, double lateral_moment) {
  ApparentMass<double> a = SampleLikeAddedMass().Calc<double>(0.0);
  a.coupled = coupled;
  a.lateral_moment = lateral_moment;
  return a;
}

/// In an unsteady wind the coupled equations with c = 0 are the diagonal ones: both carry the
/// moving-air terms (−m ẇ in the momentum balance, + ẇ from the air-relative frame), so the
/// momentum is m v + M_a (v − w) in both. Element by element to rounding.
TEST(AddedMassCoupling, ZeroCouplingIsTheDiagonalFormInAnUnsteadyWind) {
  const auto rates = [](bool coupled) {
    return RatesInWind(SampleLikeApparentMass(coupled, 0.0), kWindAttitude, kWindBodyVelocity_I,
                       kWindRates_P, kWind_I, kWindRate_I);
  };
  const Eigen::Matrix<double, 13, 1> coupled = rates(true);
  const Eigen::Matrix<double, 13, 1> diagonal = rates(false);
  // The same sums in both; the coupled solve's (J·r − 0·r')/(M·J − 0) vs r/M adds ≤ 3
  // roundings (~1e-15 relative) before R_IP's 3-term sums: ≲ 1e-15 of each rate vector's
  // norm. 1e-14 of the norm leaves a tenfold margin; a missing m ẇ term moves v̇ by
  // (M_a/M)·ẇ ~ 1 m/s² against a norm ~ 5 m/s².
  constexpr double kRoundingRelative = 1e-14;
  using RIdx = RigidBodyStateIndex;
  for (int start : {RIdx::kPx, RIdx::kVx, RIdx::kWx}) {
    const double tol = kRoundingRelative * diagonal.segment<3>(start).norm();
    for (int i = start; i < start + 3; ++i) EXPECT_NEAR(coupled(i), diagonal(i), tol) << i;
  }
  for (int i = RIdx::kQ0; i < RIdx::kQ0 + 4; ++i) EXPECT_EQ(coupled(i), diagonal(i)) << i;
}

/// Newton for body plus carried air with no loads: their inertial momentum R_IP·P_B(u, ω) +
/// m·w (P_B = M∘u + c·(ω × e_x), u = v − w in P axes, M including m) is constant, so
///   R_IP (Ṗ_B + ω × P_B) + m ẇ = 0,  Ṗ_B = M∘u̇ + c·(ω̇ × e_x),  u̇ = R_PI (v̇ − ẇ) − ω × u,
/// with v̇, ω̇ the computed rates. Checked for the diagonal form, the coupled one with c = 0,
/// and the coupled one with the sample-like c = MPAS·d = 1 800 kg m.
TEST(AddedMassCoupling, UnsteadyWindKeepsBodyPlusAirMomentum) {
  using RIdx = RigidBodyStateIndex;
  const CoupledApparentMass added = SampleLikeAddedMass();
  const Eigen::Vector3d M(kWindBodyMass + added.axial_mass, kWindBodyMass + added.transverse_mass,
                          kWindBodyMass + added.transverse_mass);
  const Eigen::Matrix3d R_IP = kWindAttitude.toRotationMatrix();
  const Eigen::Vector3d& w = kWindRates_P;
  const Eigen::Vector3d u = R_IP.transpose() * (kWindBodyVelocity_I - kWind_I);
  struct Form {
    bool coupled;
    double c;  // [kg m]
  };
  for (const Form f : {Form{false, 0.0}, Form{true, 0.0}, Form{true, added.lateral_moment}}) {
    const Eigen::Matrix<double, 13, 1> xdot =
        RatesInWind(SampleLikeApparentMass(f.coupled, f.c), kWindAttitude, kWindBodyVelocity_I,
                    w, kWind_I, kWindRate_I);
    const Eigen::Vector3d wdot = xdot.segment<3>(RIdx::kWx);
    const Eigen::Vector3d udot =
        R_IP.transpose() * (xdot.segment<3>(RIdx::kVx) - kWindRate_I) - w.cross(u);
    const Eigen::Vector3d P_B = M.cwiseProduct(u) + f.c * Eigen::Vector3d(0.0, w.z(), -w.y());
    const Eigen::Vector3d P_B_dot =
        M.cwiseProduct(udot) + f.c * Eigen::Vector3d(0.0, wdot.z(), -wdot.y());
    const Eigen::Vector3d residual = R_IP * (P_B_dot + w.cross(P_B)) + kWindBodyMass * kWindRate_I;
    // The terms that cancel are ≲ |ω|·|P_B| + m|ẇ| ~ 6e4 N; each carries a few roundings
    // (the solve, R_IP and its transpose): 1e-13 of that sum is a wide margin over ~1e-15,
    // while a missing m ẇ leaves m|ẇ| ~ 1.2e3 N, 2e-2 of it.
    const double scale = w.norm() * P_B.norm() + kWindBodyMass * kWindRate_I.norm();
    constexpr double kRoundingRelative = 1e-13;
    EXPECT_LT(residual.norm(), kRoundingRelative * scale)
        << "coupled " << f.coupled << ", c = " << f.c << ": residual " << residual.transpose();
  }
}

}  // namespace
}  // namespace drogue::core
