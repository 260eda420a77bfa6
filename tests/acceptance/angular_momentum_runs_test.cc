// Run-level checks of the gyroscopic and tether-moment terms of both formulations
// (legacy_euler/equations_of_motion.cc, core/models/rigid_body_dynamics.h,
// core/multibody/multibody_system.h): whole runs of a Case, measured from their output rows
// against what mechanics conserves.
//
// 1. A torque-free asymmetric forebody with a c.g. offset and products of inertia (the
//    general equations, OPOS = 1) in free fall, no aerodynamics: its angular momentum about
//    the c.g. in inertial axes, H_I = R_IB·I_cm·ω_B, and its rotational energy ½ωᵀI_cmω are
//    constant, and its c.g.'s horizontal velocity is constant. A wrong sign of ω × Iω keeps
//    the energy (ω·(ω × Iω) = 0) but turns H_I: dH_I/dt = 2·R_IB(ω × I_cm ω).
// 2. The sample's forebody and decelerator joined by their tether, no aerodynamics, no added
//    mass (OPAM = 0), constant drag area, in planar motion: gravity g(Z of O) acts alike on
//    both bodies and the tether pulls along the line between its ends, so the pair's angular
//    momentum about its combined c.m. (orbital part plus both bodies' spins) is constant. A
//    wrong sign of the tether's moment about either body's c.g. adds 2·p × f to it.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/models/units.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue {
namespace {

namespace c = core::output::col;
using core::models::Case;
using core::output::OutputRow;

constexpr double kDeg = core::models::units::kRadianPerDegree;

std::vector<OutputRow> RunLegacyRows(const Case& k) {
  legacy_euler::LegacyOptions o;
  o.single_precision_trig = false;  // conservation to double precision, not to SNGL's 1e-7
  std::vector<OutputRow> rows;
  const legacy_euler::RunSummary s =
      legacy_euler::RunLegacy(k, o, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, legacy_euler::EndReason::kTime) << s.error;
  return rows;
}

std::vector<OutputRow> RunQuaternionRows(const Case& k) {
  std::vector<OutputRow> rows;
  const core::quaternion::RunSummary s = core::quaternion::RunQuaternion(
      k, core::quaternion::QuaternionOptions{}, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, core::quaternion::EndReason::kTime) << s.error;
  return rows;
}

Eigen::Matrix3d RotationIB(const OutputRow& r) {  // body → inertial, from the 1974 angles
  return core::models::CalcC(core::models::SinesOf1974(r[c::PSIE], r[c::THEE], r[c::PHIE])).transpose();
}

// ------------------------------------------------------------------------------------------
// 1. Torque-free asymmetric body, OPOS = 1.

/// [s] duration: about 5 turns of the body and 10 of its nutation.
constexpr double kTumbleDuration = 10.0;
/// [s] RK4 step. The rates are ≤ 3.2 rad/s, so ωh ≤ 3.2e-3 and RK4's global error is
/// ~(ωh)⁴·ωT ≈ 3e-9 relative.
constexpr double kTumbleStep = 1e-3;
/// Relative drift allowed: the RK4 error above with a factor ~30 margin.
constexpr double kTumbleDrift = 1e-7;
/// [-] How far the body's x axis must move (a chord of the unit sphere) in a third of the run
/// for the tumble to be a test: it moves by O(1); a wrong gyroscopic sign turns H_I by O(1)
/// too, far past kTumbleDrift.
constexpr double kTumbleAxisMotion = 0.05;

Case TorqueFreeGeneralBody() {
  Case k;
  k.title = "TORQUE-FREE GENERAL BODY";
  k.forebody.weight = 32.17 * core::models::units::kNewtonPerPoundForce;  // 1 slug
  const double slug_ft2 = core::models::units::kKilogramPerSlug * core::models::units::kMetrePerFoot *
                          core::models::units::kMetrePerFoot;
  k.forebody.ixb = 10.0 * slug_ft2;
  k.forebody.iyb = 20.0 * slug_ft2;
  k.forebody.izb = 26.0 * slug_ft2;
  k.forebody.ixyb = 0.6 * slug_ft2;
  k.forebody.ixzb = -0.9 * slug_ft2;
  k.forebody.iyzb = 0.4 * slug_ft2;
  const double ft = core::models::units::kMetrePerFoot;
  k.forebody.p_BoBcm_B = {0.5 * ft, -0.3 * ft, 0.2 * ft};
  k.forebody.general = true;
  k.forebody.ref_area = 1.0;
  k.forebody.ref_length = 1.0;
  k.control.dt1 = kTumbleStep;
  k.control.dtp = 100;
  k.control.ttt = kTumbleDuration;
  k.control.hhh = 0.0;
  k.control.epsi = 6.1e-6;
  k.control.eta1 = 6.1e-4;
  k.initial.p_IBo_I = {0.0, 0.0, 9000.0};
  k.initial.v = 30.0;
  k.initial.gam = 10.0 * kDeg;
  k.initial.chi = 30.0 * kDeg;
  k.initial.theta = 5.0 * kDeg;
  k.initial.phi = 20.0 * kDeg;
  // Mostly about X_b (the least inertia: a stable spin), θ stays far from ±90°.
  k.initial.w_IB_B = {3.0, 0.5, -0.4};
  return k;
}

struct Rotation {
  Eigen::Vector3d h_I;       ///< [kg m²/s] about the c.g., inertial axes
  double energy = 0;         ///< [J] ½ ωᵀ I_cm ω
  Eigen::Vector2d v_cm_xy;   ///< [m/s] horizontal c.g. velocity
};

Rotation RotationOf(const OutputRow& r, const Eigen::Matrix3d& I_cm, const Eigen::Vector3d& p_cm_B) {
  const Eigen::Matrix3d R_IB = RotationIB(r);
  const Eigen::Vector3d w_B(r[c::OMXBE], r[c::OMYBE], r[c::OMZBE]);
  Rotation out;
  out.h_I = R_IB * (I_cm * w_B);
  out.energy = 0.5 * w_B.dot(I_cm * w_B);
  const Eigen::Vector3d v_cm_I = Eigen::Vector3d(r[c::XD], r[c::YD], r[c::ZD]) +
                                 R_IB * w_B.cross(p_cm_B);
  out.v_cm_xy = v_cm_I.head<2>();
  return out;
}

void ExpectTorqueFree(const std::vector<OutputRow>& rows, const char* formulation) {
  const Case k = TorqueFreeGeneralBody();
  // I about the c.g. as the quaternion model moves it there (one copy: the parallel-axis
  // transfer of the Case's I about O); the legacy formulation integrates about O itself.
  const core::multibody::QuaternionModel m = core::quaternion::MakeQuaternionModel(k, {});
  const Eigen::Vector3d p_cm_B = m.p_BoBcm_B;
  ASSERT_GE(rows.size(), 10u) << formulation;
  // The legacy run ends at the first row past TTT (the listing's T > TTT).
  ASSERT_GE(rows.back()[c::T], kTumbleDuration - 1e-9) << formulation;
  const Rotation r0 = RotationOf(rows.front(), m.I_Bcm_B, p_cm_B);
  double h_drift = 0, e_drift = 0, v_drift = 0, max_theta = 0;
  for (const OutputRow& row : rows) {
    const Rotation r = RotationOf(row, m.I_Bcm_B, p_cm_B);
    h_drift = std::max(h_drift, (r.h_I - r0.h_I).norm() / r0.h_I.norm());
    e_drift = std::max(e_drift, std::abs(r.energy - r0.energy) / r0.energy);
    v_drift = std::max(v_drift, (r.v_cm_xy - r0.v_cm_xy).norm() / r0.v_cm_xy.norm());
    max_theta = std::max(max_theta, std::abs(row[c::THEE]));
  }
  std::printf("%s: H_I drift %.1e, energy drift %.1e, c.g. horizontal velocity drift %.1e, "
              "|theta| <= %.1f deg\n",
              formulation, h_drift, e_drift, v_drift, max_theta / kDeg);
  ASSERT_LT(max_theta, 60.0 * kDeg) << "stays clear of the legacy freeze at ±90°";
  EXPECT_LT(h_drift, kTumbleDrift) << formulation;
  EXPECT_LT(e_drift, kTumbleDrift) << formulation;
  EXPECT_LT(v_drift, kTumbleDrift) << formulation;
  // Not trivial: the body axes turned by O(1) relative to H.
  const Eigen::Vector3d x0 = RotationIB(rows.front()).col(0);
  const Eigen::Vector3d x1 = RotationIB(rows[rows.size() / 3]).col(0);
  EXPECT_GT((x1 - x0).norm(), kTumbleAxisMotion) << formulation;
}

TEST(AngularMomentumRuns, TorqueFreeGeneralBodyLegacy) {
  ExpectTorqueFree(RunLegacyRows(TorqueFreeGeneralBody()), "legacy");
}

TEST(AngularMomentumRuns, TorqueFreeGeneralBodyQuaternion) {
  ExpectTorqueFree(RunQuaternionRows(TorqueFreeGeneralBody()), "quaternion");
}

// ------------------------------------------------------------------------------------------
// 2. The tethered pair in planar motion.

constexpr double kPairDuration = 1.0;  ///< [s] several taut–slack cycles of the tether
constexpr double kPairStep = 2e-4;     ///< [s] the tether's period is ≈ 0.05 s
/// Relative drift allowed: measured ≤ 6e-14 for both formulations (the tether forces are
/// equal and opposite in every stage; the RK4 error on this smooth 1 s run is tiny); 1e-10
/// keeps four orders of margin, and a flipped tether moment gives ≥ 1e-3.
constexpr double kPairDrift = 1e-10;

Case PlanarPair() {
  Case k = core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  k.forebody_aero.reset();
  Case::Decelerator& d = *k.decelerator;
  d.aero.reset();
  d.body.added_mass = false;  // OPAM = 0
  const double sp = d.inflation.spr[1];
  d.inflation = core::models::InflationData{};
  d.inflation.ttip = {0.0, 10.0};  // constant area: IXPB, IYPB constant
  d.inflation.ssp = {sp, sp};
  k.control.automatic_step = false;
  k.control.dt1 = kPairStep;
  k.control.dtp = 50;
  k.control.ttt = kPairDuration;
  k.control.hhh = 0.0;
  // Relative motion that works the tether and turns both bodies.
  k.initial.vp -= 4.0;                       // [m/s] the decelerator lags: a snatch
  k.initial.w_IB_B = {0.0, -15.0 * kDeg, 0.0};  // forebody pitch
  k.initial.theta_p_dot = 40.0 * kDeg;          // decelerator pitch
  return k;
}

/// The pair's angular momentum about its combined c.m., inertial axes.
Eigen::Vector3d PairMomentum(const OutputRow& r, const core::multibody::QuaternionModel& m) {
  const Eigen::Matrix3d R_IB = RotationIB(r);
  const Eigen::Vector3d w_B(r[c::OMXBE], r[c::OMYBE], r[c::OMZBE]);
  const Eigen::Vector3d p_O(r[c::X], r[c::Y], r[c::Z]);
  const Eigen::Vector3d v_O(r[c::XD], r[c::YD], r[c::ZD]);
  const Eigen::Vector3d p_B = p_O + R_IB * m.p_BoBcm_B;
  const Eigen::Vector3d v_B = v_O + R_IB * w_B.cross(m.p_BoBcm_B);
  const Eigen::Vector3d p_P(r[c::XP], r[c::YP], r[c::ZP]);
  const Eigen::Vector3d v_P(r[c::XPD], r[c::YPD], r[c::ZPD]);
  const core::models::EulerSinesP1974<double> sp = core::models::SinesOfP1974(r[c::PSIPE], r[c::THEPE]);
  const Eigen::Matrix3d R_IP = core::models::CalcCp(sp).transpose();
  // Planar motion: the decelerator's own roll stays 0 in both formulations.
  const Eigen::Vector3d w_P = core::models::DeceleratorBodyRates(sp, r[c::PSIPDE], r[c::THEPDE]);
  const Eigen::Vector3d J_P(r[c::IXPB], r[c::IYPB], r[c::IYPB]);
  const double mb = m.forebody_mass, mp = m.mass_model.real_mass;
  const Eigen::Vector3d p_c = (mb * p_B + mp * p_P) / (mb + mp);
  const Eigen::Vector3d v_c = (mb * v_B + mp * v_P) / (mb + mp);
  return mb * (p_B - p_c).cross(v_B - v_c) + mp * (p_P - p_c).cross(v_P - v_c) +
         R_IB * (m.I_Bcm_B * w_B) + R_IP * J_P.cwiseProduct(w_P);
}

void ExpectPairMomentum(const std::vector<OutputRow>& rows, const char* formulation) {
  const core::multibody::QuaternionModel m = core::quaternion::MakeQuaternionModel(PlanarPair(), {});
  ASSERT_GE(rows.size(), 10u) << formulation;
  const Eigen::Vector3d h0 = PairMomentum(rows.front(), m);
  double drift = 0, peak_tens = 0, min_tens = 1e300, max_orbital_turn = 0;
  for (const OutputRow& r : rows) {
    drift = std::max(drift, (PairMomentum(r, m) - h0).norm() / h0.norm());
    peak_tens = std::max(peak_tens, r[c::TENS]);
    min_tens = std::min(min_tens, r[c::TENS]);
    max_orbital_turn = std::max(max_orbital_turn, std::abs(r[c::THEE] - rows.front()[c::THEE]));
  }
  std::printf("%s: pair H drift %.1e of |H| = %.3e kg m²/s, TENS %.0f … %.0f N, "
              "forebody pitch turned %.2f deg\n",
              formulation, drift, h0.norm(), min_tens, peak_tens, max_orbital_turn / kDeg);
  ASSERT_GT(peak_tens, 1e4) << "the tether works [N]";
  EXPECT_LT(drift, kPairDrift) << formulation;
}

TEST(AngularMomentumRuns, PlanarTetheredPairLegacy) {
  ExpectPairMomentum(RunLegacyRows(PlanarPair()), "legacy");
}

TEST(AngularMomentumRuns, PlanarTetheredPairQuaternion) {
  ExpectPairMomentum(RunQuaternionRows(PlanarPair()), "quaternion");
}

}  // namespace
}  // namespace drogue
