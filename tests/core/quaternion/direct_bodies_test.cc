// Tests cases with bodies given directly and a gravity choice, run by the quaternion
// formulation (core/quaternion/quaternion_model.h): the benchmark case equals the hand-built
// pair of tests/benchmarks/tethered_pair_case.h (so the benchmark is checked against the
// case), the initial state is placed as given, a rolled decelerator keeps its roll and roll
// rate, the general decelerator conserves momentum and energy, the constant drag area gives
// the analytic terminal velocity, constant and tabulated gravity give their closed forms in
// both formulations, and the legacy formulation and `drogue compare` refuse direct bodies.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "tests/core/io/tethered_pair_text.h"

#include "core/io/read_case.h"
#include "core/io/toml_case.h"
#include "core/models/atmosphere.h"
#include "core/models/error.h"
#include "core/numerics/integrators.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/multibody/multibody_system.h"
#include "legacy_euler/simulation.h"
#include "tests/benchmarks/tethered_pair_case.h"
#include "tests/tools/compare_test_util.h"

using drogue::core::models::CalcAtmosphere1962;
using drogue::core::models::Case;
using drogue::core::models::DirectBodies;
using drogue::core::models::GravityData;
using drogue::core::models::InputError;
using drogue::core::numerics::IntegrateRk4;
using drogue::core::quaternion::MakeCaseMultibodyModel;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionIntegrator;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::QuaternionRunState;
using drogue::core::models::RotationBIFrom1974;
using drogue::core::quaternion::RunQuaternion;
using drogue::core::models::UnpackRigidBody;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

using Idx = bench::PairStateIndex;
using test::kPairPath;
using test::PairText;
using test::With;
Case Parse(const std::string& text) { return io::ParseTomlCase(text, "."); }

quaternion::RunSummary RunCase(const Case& c, QuaternionIntegrator integrator = QuaternionIntegrator::kRk4) {
  QuaternionOptions o;
  o.integrator = integrator;
  return RunQuaternion(c, o, {});
}

TEST(DirectBodies, BenchmarkCaseIsTheHandBuiltPair) {
  const QuaternionModel m = MakeQuaternionModel(io::ReadCase(kPairPath), QuaternionOptions{});
  const bench::PairState x_hand = bench::TetheredPairInitialState();
  const bench::PairState x_case = m.initial_state;
  // The case's quaternions are normalized by the reader: one ulp at most.
  constexpr double kStateRounding = 1e-15;  // relative, of each element's magnitude
  for (int i = 0; i < Idx::kSize; ++i) {
    EXPECT_NEAR(x_case(i), x_hand(i), kStateRounding * std::max(1.0, std::abs(x_hand(i)))) << i;
  }
  QuaternionRunState run;
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(m, run));
  const multibody::MultibodySystem hand(
      bench::PairModel(bench::TetheredPairParameters(), bench::TetheredPairTether()));
  bench::PairState f_case, f_hand;
  system(0.0, x_hand, f_case);
  hand(0.0, x_hand, f_hand);
  // Gravity through CaseLoads (body axes) vs the system's inertial g, full tensor vs its
  // diagonal: the same sums in a different order.
  constexpr double kDerivativeRounding = 1e-13;  // relative to the largest |ẋ| (~424 m/s²)
  EXPECT_LE((f_case - f_hand).cwiseAbs().maxCoeff(), kDerivativeRounding * f_hand.cwiseAbs().maxCoeff());

  // The same trajectory: drogue run's RK4 (DT1 = 1 ms) against the hand-built pair's.
  bench::PairState x = x_hand;
  IntegrateRk4(hand, 0.0, 10.0, 1e-3, &x);
  const quaternion::RunSummary s = RunCase(io::ReadCase(kPairPath));
  ASSERT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  EXPECT_EQ(s.rhs_evaluations, 40000);
  // Rounding differences grow through the 10 s of snatches (the slack/taut switches
  // amplify them ~1e8: RK4's 1 ms truncation error of ~1e-12 per step ends at 4 mm).
  constexpr double kTrajectoryAgreement = 1e-6;  // [m]
  EXPECT_LE((s.final_state.segment<3>(Idx::kPpx) - x.segment<3>(Idx::kPpx)).norm(), kTrajectoryAgreement);
  EXPECT_LE((s.final_state.segment<3>(Idx::kPx) - x.segment<3>(Idx::kPx)).norm(), kTrajectoryAgreement);
}

/// A decelerator off the tether line, rolled by φ about its axis, spinning at `roll_rate`.
std::string RolledDecelerator(double roll_deg, double roll_rate_deg, double rest_length) {
  std::string t = With("quaternion = [0.70710678118654757, 0.0, 0.70710678118654757, 0.0]  # body +x down",
                       "euler = [20.0, -60.0, " + std::to_string(roll_deg) + "]");
  t = With("rates = [11.459155902616464, 0.0, 5.729577951308232]",
           "rates = [" + std::to_string(roll_rate_deg) + ", 0.0, 0.0]", t);
  t = With("position = [0.5, 0.2, 3047.5]", "position = [7.0, -3.0, 3040.0]", t);
  return With("LTO = 2.0", "LTO = " + std::to_string(rest_length), t);
}

TEST(DirectBodies, InitialStateIsPlacedAsGiven) {
  const Case c = Parse(RolledDecelerator(30.0, 45.0, 2.0));
  const QuaternionModel m = MakeQuaternionModel(c, QuaternionOptions{});
  const Eigen::VectorXd& x = m.initial_state;
  EXPECT_EQ(x.segment<3>(Idx::kPpx), Eigen::Vector3d(7.0, -3.0, 3040.0));
  EXPECT_EQ(x.segment<3>(Idx::kVpx), Eigen::Vector3d(4.0, -1.5, -165.0));
  constexpr double kDegreeRounding = 1e-16;  // [rad/s] 45 deg/s · π/180
  EXPECT_NEAR(x(Idx::kWpx), 45.0 * units::kRadianPerDegree, kDegreeRounding);
  // The attitude is the 1974 sequence's (ψ, θ, φ) = (20°, −60°, 30°).
  const Eigen::Matrix3d R_IP = UnpackRigidBody<double>(x, Idx::kDecelerator).R_IB;
  const Eigen::Matrix3d expected =
      RotationBIFrom1974({20.0 * units::kRadianPerDegree, -60.0 * units::kRadianPerDegree,
                          30.0 * units::kRadianPerDegree}).transpose();
  constexpr double kRotationRounding = 1e-15;
  EXPECT_LE((R_IP - expected).cwiseAbs().maxCoeff(), kRotationRounding);
  EXPECT_EQ(x.segment<3>(Idx::kPx), Eigen::Vector3d(0.0, 0.0, 3000.0));
}

TEST(DirectBodies, RolledDeceleratorKeepsItsRollAndRollRate) {
  // Slack tether (rest length 100 m): the decelerator falls freely, spinning about its
  // symmetry axis; its attitude after T is the initial one turned by p·T about that axis.
  constexpr double kRollRate = 45.0;  // [deg/s]
  Case c = Parse(RolledDecelerator(30.0, kRollRate, 100.0));
  c.control.ttt = 2.0;
  const QuaternionModel m = MakeQuaternionModel(c, QuaternionOptions{});
  const quaternion::RunSummary s = RunQuaternion(m, QuaternionOptions{}, {});
  ASSERT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  const double p = kRollRate * units::kRadianPerDegree;
  const Eigen::Matrix3d R0 = UnpackRigidBody<double>(m.initial_state, Idx::kDecelerator).R_IB;
  const Eigen::Matrix3d R1 = UnpackRigidBody<double>(s.final_state, Idx::kDecelerator).R_IB;
  const Eigen::Matrix3d expected = R0 * Eigen::AngleAxisd(p * 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  constexpr double kRk4AttitudeError = 1e-12;  // RK4 at 1 ms of a uniform rotation: ~(ph)^4/120 per step
  EXPECT_LE((R1 - expected).cwiseAbs().maxCoeff(), kRk4AttitudeError);
  constexpr double kRateRounding = 1e-15;  // [rad/s] torque-free spin: ω̇ = 0 exactly
  EXPECT_NEAR(s.final_state(Idx::kWpx), p, kRateRounding);
  // Taut tether attached on the axis: its force has no moment about the axis, and the
  // symmetric inertia no gyroscopic roll torque: the roll rate stays (the 1974 decelerator
  // has none to keep).
  Case taut = Parse(RolledDecelerator(30.0, kRollRate, 2.0));
  taut.bodies.decelerator->initial.p_IBcm_I = {0.5, 0.2, 3047.5};
  taut.bodies.decelerator->initial.q_IB = {std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0};
  taut.control.ttt = 2.0;
  const quaternion::RunSummary st = RunCase(taut);
  ASSERT_EQ(st.reason, quaternion::EndReason::kTime) << st.error;
  EXPECT_GT(st.peak_tens, 1e5);  // it was loaded
  constexpr double kLoadedRateRounding = 1e-12;  // [rad/s] 2000 steps of rounding
  EXPECT_NEAR(st.final_state(Idx::kWpx), p, kLoadedRateRounding);
}

TEST(DirectBodies, GeneralDeceleratorConservesMomentumAndEnergy) {
  // No gravity, no damping, a full inertia tensor and an attachment off the axis: the
  // general Euler equations and the tether's moment on the decelerator. A wrong sign of
  // ω × Iω or of the tether moment breaks the angular momentum.
  bench::PairParameters p = bench::TetheredPairParameters();
  p.g_I.setZero();
  p.decelerator.general = bench::GeneralDecelerator{};
  p.decelerator.general->I_Po_P << 2400.0, 300.0, -200.0, 300.0, 51000.0, 500.0, -200.0, 500.0, 48000.0;
  p.decelerator.general->p_PoPc_P = Eigen::Vector3d(19.5, 1.5, -0.8);
  const multibody::MultibodySystem system(bench::PairModel(p, bench::LinearTether{1.5e6, 0.0, 2.0}));
  const auto total_energy = [&](const Eigen::VectorXd& y) {
    return system.CalcKineticEnergy(y) + system.CalcGravityPotential(y) +
           system.CalcElasticEnergy(y);
  };
  bench::PairState x = bench::TetheredPairInitialState();
  x.segment<3>(Idx::kPpx) += Eigen::Vector3d(0.3, -1.4, 0.0);  // taut, off the line
  const double e0 = total_energy(x);
  const Eigen::Vector3d h0 = system.CalcAngularMomentum(x);
  const Eigen::Vector3d l0 = system.CalcLinearMomentum(x);
  IntegrateRk4(system, 0.0, 1.0, 1e-4, &x);
  constexpr double kRk4Drift = 1e-9;  // relative, RK4 at 0.1 ms over 1 s of snatches
  // The energy drifts more: the spring's kink at L0 (a C0 force) costs RK4 its order at each
  // snatch (2 J of 9.2e8 J); a wrong moment or gyroscopic sign costs ~1e3 J at once.
  constexpr double kRk4EnergyDrift = 1e-8;
  EXPECT_NEAR(total_energy(x), e0, kRk4EnergyDrift * std::abs(e0));
  EXPECT_LE((system.CalcAngularMomentum(x) - h0).norm(), kRk4Drift * h0.norm());
  EXPECT_LE((system.CalcLinearMomentum(x) - l0).norm(), kRk4Drift * l0.norm());
  EXPECT_GT(std::abs(x(Idx::kWpx) - 0.2), 1e-3);  // the off-axis attachment did roll it
}

TEST(DirectBodies, ConstantDragAreaReachesTheAnalyticTerminalVelocity) {
  // Tether slack throughout (rest length 5 km); 20 s ≈ 15 time constants v_t/g.
  constexpr double kDragArea = 50.0;  // [m²]
  constexpr double kMass = 400.0;     // [kg]
  std::string t = With("attachment = [19.5, 0.0, 0.0]  # [m] from its c.g.",
                       "attachment = [19.5, 0.0, 0.0]\ndrag_area = " + std::to_string(kDragArea));
  t = With("LTO = 2.0", "LTO = 5000.0", t);
  t = With("TTT = 10.0", "TTT = 20.0", t);
  t = With("velocity = [4.0, -1.5, -168.0]", "velocity = [0.0, 0.0, 0.0]", t);  // stays above HHH
  const quaternion::RunSummary s = RunCase(Parse(t));
  ASSERT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  const Eigen::Vector3d v = s.final_state.segment<3>(Idx::kVpx);
  const double z = s.final_state(Idx::kPpx + 2);
  const double rho = CalcAtmosphere1962(z).density;
  const double v_terminal = std::sqrt(2.0 * kMass * 9.81 / (rho * kDragArea));
  // The air thickens as it falls (d ln ρ/dz ≈ −1e-4 /m at 13 m/s): the speed lags the local
  // terminal speed by ≈ τ·dv_t/dt ≈ 1e-3 relative.
  constexpr double kQuasiSteadyLag = 2e-3;
  EXPECT_NEAR(v.norm(), v_terminal, kQuasiSteadyLag * v_terminal);
  EXPECT_LT(v.z(), 0.0);                                 // falling
  EXPECT_LT(std::hypot(v.x(), v.y()), 1e-3 * v.norm());  // the drag stopped the drift
}

/// A single body given directly (no decelerator), dropped from 3000 m at (4, −1.5, −168) m/s.
std::string SingleBody(const std::string& environment) {
  std::string t = PairText();
  t = t.substr(0, t.find("[decelerator]"));
  t = With("attachment = [25.5, 0.0, 0.0]  # [m]\n", "", t);
  t = With("[environment]\ngravity = \"constant\"\ng = 9.81  # [m/s2]", "[environment]\n" + environment, t);
  return t + "[control]\nOPDT = false\nDT1 = 0.01\nTO = 0.0\nDTP1 = 10.0\nTTT = 10.0\nHHH = 0.0\nEPSI = 0.0\nETA1 = 0.0\n";
}

TEST(DirectBodies, ConstantGravityIsTheParabola) {
  const quaternion::RunSummary s = RunCase(Parse(SingleBody("gravity = \"constant\"\ng = 9.5")));
  ASSERT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  constexpr double kT = 10.0;
  constexpr double kRk4Rounding = 1e-9;  // [m] RK4 integrates a parabola exactly; 1000 steps
  EXPECT_NEAR(s.final_state(Idx::kPx + 2), 3000.0 - 168.0 * kT - 0.5 * 9.5 * kT * kT, kRk4Rounding);
  EXPECT_NEAR(s.final_state(Idx::kPx), 4.0 * kT, kRk4Rounding);
}

TEST(DirectBodies, TabulatedGravityIsTheClosedForm) {
  // g(z) = a − b z between the nodes (0, 9.8) and (10 km, 9.77): z̈ = −a + b z, so
  // z − a/b = (z0 − a/b) cosh(√b t) + (v0/√b) sinh(√b t).
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "drogue_direct_bodies_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "g.csv") << "0, 9.8\n10000, 9.77\n";
  const Case c = io::ParseTomlCase(SingleBody("gravity = \"table\"\ngravity_table = \"g.csv\""), dir.string());
  const quaternion::RunSummary s = RunCase(c);
  ASSERT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  const double a = 9.8, b = 0.03 / 10000.0, k = std::sqrt(b), t = 10.0;
  const double z = a / b + (3000.0 - a / b) * std::cosh(k * t) + (-168.0 / k) * std::sinh(k * t);
  constexpr double kRk4Error = 1e-8;  // [m] (√b h)^4 ~ 1e-22 per step: rounding of a/b ~ 3e6 m
  EXPECT_NEAR(s.final_state(Idx::kPx + 2), z, kRk4Error);
  // Below the table: a run error naming the table.
  Case low = c;
  low.control.ttt = 30.0;
  const quaternion::RunSummary e = RunCase(low);
  ASSERT_EQ(e.reason, quaternion::EndReason::kError);
  EXPECT_NE(e.error.find("gravity table 'g.csv': altitude Z = -"), std::string::npos) << e.error;
}

TEST(DirectBodies, GravityChoiceAppliesToBothFormulations) {
  // The 1974 single-body drop (NESC case 1) with constant gravity: Z(T) on the parabola in
  // both formulations (no aerodynamics: the case has no tables).
  Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/validation/nesc_case01_dropped_sphere.toml");
  c.gravity.law = GravityData::Law::kConstant;
  c.gravity.g = 9.5;
  c.control.ttt = 5.0;
  const double z0 = c.initial.p_IBo_I[2];
  const double vz0 = c.initial.v * std::sin(c.initial.gam);
  const double t = c.control.ttt;
  const auto parabola = [&](double tt) { return z0 + vz0 * tt - 0.5 * 9.5 * tt * tt; };
  int legacy_rows = 0;
  double legacy_error = 0;
  const legacy_euler::RunSummary ls =
      legacy_euler::RunLegacy(c, legacy_euler::LegacyOptions{}, [&](const OutputRow& r) {
        ++legacy_rows;
        legacy_error = std::max(legacy_error, std::abs(r[col::Z] - parabola(r[col::T])));
      });
  ASSERT_EQ(ls.reason, legacy_euler::EndReason::kTime) << ls.error;
  ASSERT_GT(legacy_rows, 10);
  const quaternion::RunSummary qs = RunCase(c);
  ASSERT_EQ(qs.reason, quaternion::EndReason::kTime) << qs.error;
  const double expected = parabola(t);
  constexpr double kIntegratorRounding = 1e-6;  // [m] both integrate a parabola exactly
  EXPECT_LE(legacy_error, kIntegratorRounding);
  EXPECT_NEAR(qs.final_state(Idx::kPx + 2), expected, kIntegratorRounding);
}

TEST(DirectBodies, LegacyAndCompareRefuseNamingTheKey) {
  const Case c = io::ReadCase(kPairPath);
  try {
    legacy_euler::RunLegacy(c, legacy_euler::LegacyOptions{}, {});
    FAIL() << "the legacy formulation ran a direct forebody";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("forebody.mass: the forebody is given directly"), std::string::npos) << e.what();
  }
  Case decelerator_only = c;
  decelerator_only.bodies.forebody.reset();  // only the decelerator given directly
  try {
    legacy_euler::RunLegacy(decelerator_only, legacy_euler::LegacyOptions{}, {});
    FAIL() << "the legacy formulation ran a direct decelerator";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("decelerator.mass"), std::string::npos) << e.what();
  }
  ::testing::internal::CaptureStderr();
  const int rc = tools::test::Compare({kPairPath, "-o", tools::test::TempDir("direct_bodies_test", "cmp").string()});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("forebody.mass"), std::string::npos) << err;
}

}  // namespace
}  // namespace drogue::core
