#include "core/models/aero_loads.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/models/atmosphere.h"
#include "tests/core/models/sample_aero_tables.h"

using drogue::core::models::CalcAtmosphere1962;
using drogue::core::models::CalcDeceleratorAeroLoads;
using drogue::core::models::CalcForebodyAeroLoads;
using drogue::core::models::ClampLog;
using drogue::core::models::DeceleratorAeroData;
using drogue::core::models::DeceleratorAeroLoads;
using drogue::core::models::DeceleratorAeroParams;
using drogue::core::models::DeceleratorAeroTables;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::ForebodyAeroLoads;
using drogue::core::models::ForebodyAeroParams;
using drogue::core::models::ForebodyAeroTables;
using drogue::core::models::MakeDeceleratorAeroTables;
using drogue::core::models::MakeForebodyAeroParams;
using drogue::core::models::MakeForebodyAeroTables;
using drogue::core::models::Table3;
using drogue::core::models::Vector3;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

constexpr double kDeg = units::kRadianPerDegree;
constexpr double kFt = units::kMetrePerFoot;
constexpr double kLbf = units::kNewtonPerPoundForce;
constexpr double kEps = 2.2e-16;

// A Table3 equal to `c` everywhere (so the coefficient is known exactly).
Table3 Constant3(double c) {
  return testing::MakeTable3({0, 180}, {0, 180}, {0, 5}, {{c, c}, {c, c}});
}

ForebodyAeroData ConstantForebody() {
  ForebodyAeroData d;
  d.ca = Constant3(0.5);
  d.cn = Constant3(2.0);
  d.clm = Constant3(1.5);
  d.cy = Constant3(0.3);
  d.cll = Constant3(0.1);
  d.cln = Constant3(0.2);
  d.cllp = -1.0;
  d.clmq = -2.0;
  d.clnr = -3.0;
  return d;
}

// Eq. 130–132, 136–138 by hand for q = 1000 Pa, S = 2 m², d = 3 m, v_B = (100, −30, −40):
// φ_i = atan2(30, 40) (sin 0.6, cos 0.8), V = √12500, d/(2V) = 3/(2√12500).
TEST(ForebodyAeroLoadsTest, HandComputedGeneralCase) {
  const ForebodyAeroData data = ConstantForebody();
  const ForebodyAeroTables tables = MakeForebodyAeroTables(data);
  const ForebodyAeroParams params = MakeForebodyAeroParams(data, 2.0, 3.0);
  const Vector3<double> v_B(100, -30, -40), w_IB_B(0.1, 0.2, 0.3);
  const ForebodyAeroLoads<double> l = CalcForebodyAeroLoads(params, tables, v_B, w_IB_B, 1000.0, 0.5);
  constexpr double kTol = 64 * kEps * 1e4;  // a few roundings on O(1e4) N
  EXPECT_NEAR(l.alpha, std::atan2(50.0, 100.0), 4 * kEps);
  EXPECT_NEAR(l.roll, std::atan2(30.0, 40.0), 4 * kEps);
  EXPECT_EQ(l.roll_folded, l.roll);
  const double k = 3.0 / (2.0 * std::sqrt(12500.0));
  EXPECT_NEAR(l.f_Bo_B.x(), -1000.0, kTol);
  EXPECT_NEAR(l.f_Bo_B.y(), 2000.0 * (2.0 * 0.6 - 0.3 * 0.8), kTol);
  EXPECT_NEAR(l.f_Bo_B.z(), 2000.0 * (2.0 * 0.8 + 0.3 * 0.6), kTol);
  EXPECT_NEAR(l.t_Bo_B.x(), 6000.0 * (0.1 - 1.0 * 0.1 * k), kTol);
  EXPECT_NEAR(l.t_Bo_B.y(), 6000.0 * (-1.5 * 0.8 - 0.2 * 0.6 - 2.0 * 0.2 * k), kTol);
  EXPECT_NEAR(l.t_Bo_B.z(), 6000.0 * (1.5 * 0.6 - 0.2 * 0.8 - 3.0 * 0.3 * k), kTol);
  EXPECT_EQ(l.clmq, -2.0);
}

TEST(ForebodyAeroLoadsTest, RollIsFoldedForTablesButNotForForces) {
  const ForebodyAeroData data = ConstantForebody();
  const ForebodyAeroTables tables = MakeForebodyAeroTables(data);
  const ForebodyAeroParams params = MakeForebodyAeroParams(data, 2.0, 3.0);
  const ForebodyAeroLoads<double> l = CalcForebodyAeroLoads(
      params, tables, Vector3<double>(100, 30, -40), Vector3<double>::Zero().eval(), 1000.0, 0.5);
  EXPECT_NEAR(l.roll, -std::atan2(30.0, 40.0), 4 * kEps);
  EXPECT_EQ(l.roll_folded, -l.roll);
  EXPECT_NEAR(l.f_Bo_B.y(), 2000.0 * (-2.0 * 0.6 - 0.3 * 0.8), 64 * kEps * 1e4);
  // Without folding the table is looked up at φ < 0, which clamps to 0 and is recorded.
  ForebodyAeroParams unfolded = params;
  unfolded.fold_roll = false;
  ClampLog log;
  CalcForebodyAeroLoads(unfolded, tables, Vector3<double>(100, 30, -40),
                        Vector3<double>::Zero().eval(), 1000.0, 0.5, &log);
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.records()[0].axis, "roll");
}

TEST(ForebodyAeroLoadsTest, SymmetricZeroesSideCoefficientsAndTabulatedDampingIsUsed) {
  ForebodyAeroData data = ConstantForebody();
  data.symmetric = true;
  data.tabulated_damping = true;
  data.cllp_table = Constant3(-7.0);
  data.clmq_table = Constant3(-8.0);
  data.clnr_table = Constant3(-9.0);
  const ForebodyAeroTables tables = MakeForebodyAeroTables(data);
  EXPECT_FALSE(tables.cy.has_value());
  const ForebodyAeroParams params = MakeForebodyAeroParams(data, 2.0, 3.0);
  const ForebodyAeroLoads<double> l = CalcForebodyAeroLoads(
      params, tables, Vector3<double>(100, -30, -40), Vector3<double>(0.1, 0.2, 0.3), 1000.0, 0.5);
  EXPECT_EQ(l.cy, 0.0);
  EXPECT_EQ(l.cll, 0.0);
  EXPECT_EQ(l.cln, 0.0);
  EXPECT_NEAR(l.cllp, -7.0, 4 * kEps * 7);
  EXPECT_NEAR(l.clnr, -9.0, 4 * kEps * 9);
  const double k = 3.0 / (2.0 * std::sqrt(12500.0));
  EXPECT_NEAR(l.t_Bo_B.x(), 6000.0 * (-7.0 * 0.1 * k), 64 * kEps * 1e4);
}

TEST(ForebodyAeroLoadsTest, ZeroVelocityAndPureAxialFlowAreFinite) {
  const ForebodyAeroData data = ConstantForebody();
  const ForebodyAeroTables tables = MakeForebodyAeroTables(data);
  const ForebodyAeroParams params = MakeForebodyAeroParams(data, 2.0, 3.0);
  using Jet = ceres::Jet<double, 3>;
  const Vector3<Jet> v0(Jet(0, 0), Jet(0, 1), Jet(0, 2));
  const Vector3<Jet> w(Jet(0.1), Jet(0.2), Jet(0.3));
  const ForebodyAeroLoads<Jet> l = CalcForebodyAeroLoads(params, tables, v0, w, Jet(0.0), Jet(0.0));
  EXPECT_EQ(l.alpha.a, 0.0);
  EXPECT_EQ(l.roll.a, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(ceres::isfinite(l.f_Bo_B[i])) << i;
    EXPECT_TRUE(ceres::isfinite(l.t_Bo_B[i])) << i;
  }
  const Vector3<Jet> v_axial(Jet(100, 0), Jet(0, 1), Jet(0, 2));
  const ForebodyAeroLoads<Jet> a = CalcForebodyAeroLoads(params, tables, v_axial, w, Jet(1e3), Jet(0.3));
  EXPECT_EQ(a.roll.a, 0.0);  // VPXB = 0 → φ_i = 0, as the listing
  EXPECT_TRUE(ceres::isfinite(a.t_Bo_B.y()));
}

// Sample output T = 0.42 s (planar, φ_i = 0): ALPE = 92.710°, Z = 18770 ft, V = 545.28
// ft/s, DYPR = 196.37 lbf/ft², CLM = 4.123, TYB = −1145181 ft·lbf (QTHE prints +1145181;
// the TYB field reads "−1195181", a 4/9 OCR slip), S = 116.260 ft², D = 12.167 ft (the
// deck prints "12.1e7"). TYB = −q·S·D·CLM at φ_i = 0 (eq. 137). Tolerance: CLM from the
// table ±1.5e-4 (Mach, α digits: 3.6e-5 rel), DYPR 2.5e-5, D ±0.0005 (4.1e-5), TYB 4e-7.
TEST(ForebodyAeroLoadsTest, ReproducesTheSampleOutputsPitchTorque) {
  ForebodyAeroData data;
  data.symmetric = true;
  data.ca = testing::SampleCa();
  data.cn = testing::SampleCn();
  data.clm = testing::SampleClm();
  const ForebodyAeroTables tables = MakeForebodyAeroTables(data);
  const ForebodyAeroParams params =
      MakeForebodyAeroParams(data, 116.260 * kFt * kFt, 12.167 * kFt);
  const double v = 545.28 * kFt;
  const double alpha = 92.710 * kDeg;
  const Vector3<double> v_B(v * std::cos(alpha), 0.0, -v * std::sin(alpha));
  const double q = 196.37 * kLbf / (kFt * kFt);
  const double mach = v / CalcAtmosphere1962(18770.0 * kFt).speed_of_sound;
  const ForebodyAeroLoads<double> l =
      CalcForebodyAeroLoads(params, tables, v_B, Vector3<double>::Zero().eval(), q, mach);
  EXPECT_NEAR(l.alpha, alpha, 1e-12);
  EXPECT_EQ(l.roll, 0.0);
  constexpr double kPrintedRel = 3.6e-5 + 2.5e-5 + 4.1e-5 + 4e-7;
  const double tyb_printed = -1145181.0 * kLbf * kFt;
  EXPECT_NEAR(l.t_Bo_B.y() / tyb_printed, 1.0, kPrintedRel);
  EXPECT_NEAR(l.clm, 4.123, 0.0005 + 1.5e-4);
}

TEST(ForebodyAeroLoadsTest, JetMatchesCentralDifferences) {
  ForebodyAeroData data;
  data.symmetric = true;
  data.ca = testing::SampleCa();
  data.cn = testing::SampleCn();
  data.clm = testing::SampleClm();
  data.clmq = -50.0;
  const ForebodyAeroTables tables = MakeForebodyAeroTables(data);
  const ForebodyAeroParams params = MakeForebodyAeroParams(data, 10.0, 3.7);
  using Jet = ceres::Jet<double, 3>;
  const double vx = -8.0, vy = 20.0, vz = -160.0;  // α ≈ 93°, φ_i inside (0, 180°)
  auto torque_y = [&](double x, double y, double z) {
    return CalcForebodyAeroLoads(params, tables, Vector3<double>(x, y, z),
                                 Vector3<double>(0.0, 0.4, 0.0), 9000.0, 0.5).t_Bo_B.y();
  };
  const ForebodyAeroLoads<Jet> l = CalcForebodyAeroLoads(
      params, tables, Vector3<Jet>(Jet(vx, 0), Jet(vy, 1), Jet(vz, 2)),
      Vector3<Jet>(Jet(0.0), Jet(0.4), Jet(0.0)), Jet(9000.0), Jet(0.5));
  const double h = 1e-4;  // [m/s]; torque is piecewise smooth with curvature scale ~V
  const double fd[3] = {(torque_y(vx + h, vy, vz) - torque_y(vx - h, vy, vz)) / (2 * h),
                        (torque_y(vx, vy + h, vz) - torque_y(vx, vy - h, vz)) / (2 * h),
                        (torque_y(vx, vy, vz + h) - torque_y(vx, vy, vz - h)) / (2 * h)};
  for (int i = 0; i < 3; ++i) {
    // truncation ~ h²/V² relative (4e-13) + rounding ε·|T|/h ≈ 2e-16·3e5/1e-4 = 6e-7 N·m/(m/s)
    const double tol = 1e-6 * std::abs(fd[i]) + 1e-5;
    EXPECT_NEAR(l.t_Bo_B.y().v[i], fd[i], tol) << i;
    EXPECT_GT(std::abs(fd[i]), 1.0) << i;  // not trivially zero
  }
}

DeceleratorAeroTables SampleDecelerator() {
  DeceleratorAeroData d;
  d.cap = testing::SampleCap();
  d.cnp = testing::SampleCnp();
  d.cmp = testing::SampleCmp();
  return MakeDeceleratorAeroTables(d);
}

// Eq. 142–146 with the listing's CMP' = CMP + CNP·AP/DP, by hand: α_p = 25° (CAP 0.4,
// CNP 0.185, CMP −0.185), AP = 60, DP = 54, q = 100, SP = 1000, QMAXPB = 50, θ̇p = −0.02,
// VP = 200.
TEST(DeceleratorAeroLoadsTest, HandComputed) {
  const DeceleratorAeroTables tables = SampleDecelerator();
  DeceleratorAeroParams params;
  params.reference_length = 54.0;
  params.cg_to_confluence = 60.0;
  const double a = 25 * kDeg;
  const Vector3<double> v_P(200 * std::cos(a), 0.0, -200 * std::sin(a));
  const DeceleratorAeroLoads<double> l =
      CalcDeceleratorAeroLoads(params, tables, v_P, -0.02, 100.0, 0.4, 1000.0, 50.0);
  constexpr double kTol = 64 * kEps * 1e5;
  EXPECT_NEAR(l.alpha, a, 8 * kEps);
  EXPECT_EQ(l.roll, 0.0);
  EXPECT_NEAR(l.cap, 0.4, 16 * kEps);
  EXPECT_NEAR(l.cnp, 0.185, 16 * kEps);
  EXPECT_NEAR(l.cmp_table, -0.185, 16 * kEps);
  const double cmp = -0.185 + 0.185 * 60.0 / 54.0;
  EXPECT_NEAR(l.cmp, cmp, 16 * kEps);
  EXPECT_NEAR(l.f_Po_P.x(), -100.0 * 1000.0 * 0.4 - 50.0, kTol);
  EXPECT_NEAR(l.f_Po_P.y(), 0.0, kTol);
  EXPECT_NEAR(l.f_Po_P.z(), 100.0 * 1000.0 * 0.185, kTol);
  const double moment = 100.0 * 1000.0 * 54.0 * (cmp - 0.1 * -0.02 * 54.0 / 200.0);
  EXPECT_NEAR(l.t_Po_P.y(), -moment, kTol);
  EXPECT_NEAR(l.t_Po_P.z(), 0.0, kTol);
  EXPECT_EQ(l.t_Po_P.x(), 0.0);
}

// The listing's damping term is multiplied by cos φ_pi, so reversing the cross flow
// (φ_pi 0 → π) reverses TYPB including its damping part — the sign flip of TYPB in the
// sample output between T = 0.45 and 0.46 s while θ̇p stays negative.
TEST(DeceleratorAeroLoadsTest, CrossFlowReversalFlipsTheWholePitchTorque) {
  const DeceleratorAeroTables tables = SampleDecelerator();
  DeceleratorAeroParams params;
  params.reference_length = 54.0;
  params.cg_to_confluence = 60.0;
  const double a = 0.01 * kDeg;
  const Vector3<double> down(500 * std::cos(a), 0.0, -500 * std::sin(a));
  const Vector3<double> up(500 * std::cos(a), 0.0, 500 * std::sin(a));
  const auto l0 = CalcDeceleratorAeroLoads(params, tables, down, -0.02, 150.0, 0.47, 1300.0, 0.0);
  const auto l1 = CalcDeceleratorAeroLoads(params, tables, up, -0.02, 150.0, 0.47, 1300.0, 0.0);
  EXPECT_EQ(l0.roll, 0.0);
  EXPECT_NEAR(std::abs(l1.roll), units::kPi, 4 * kEps);  // atan2(−0, −z) = −π
  EXPECT_NEAR(l1.t_Po_P.y(), -l0.t_Po_P.y(), 1e-9 * std::abs(l0.t_Po_P.y()));
  EXPECT_GT(std::abs(l0.t_Po_P.y()), 1000.0);
  // With no cross flow at all: φ_pi = 0 (VPXPR ≤ 0 branch) and nothing is NaN.
  const auto l2 = CalcDeceleratorAeroLoads(params, tables, Vector3<double>(500, 0, 0), -0.02,
                                           150.0, 0.47, 1300.0, 0.0);
  EXPECT_EQ(l2.roll, 0.0);
  EXPECT_EQ(l2.alpha, 0.0);
  EXPECT_TRUE(std::isfinite(l2.t_Po_P.y()));
}

TEST(DeceleratorAeroLoadsTest, JetMatchesCentralDifferences) {
  const DeceleratorAeroTables tables = SampleDecelerator();
  DeceleratorAeroParams params;
  params.reference_length = 54.0;
  params.cg_to_confluence = 60.0;
  using Jet = ceres::Jet<double, 2>;
  const double vz = -150.0, rate = -0.03;
  auto typb = [&](double z, double r) {
    return CalcDeceleratorAeroLoads(params, tables, Vector3<double>(300, 0, z), r, 150.0, 0.5,
                                    1300.0, 0.0).t_Po_P.y();
  };
  const auto l = CalcDeceleratorAeroLoads(params, tables, Vector3<Jet>(Jet(300), Jet(0), Jet(vz, 0)),
                                          Jet(rate, 1), Jet(150.0), Jet(0.5), Jet(1300.0), Jet(0.0));
  const double h = 1e-4;
  const double fd_z = (typb(vz + h, rate) - typb(vz - h, rate)) / (2 * h);
  const double fd_r = (typb(vz, rate + h) - typb(vz, rate - h)) / (2 * h);
  // rounding ε·|TYPB|/h ≈ 2e-16·1e7/1e-4 = 2e-5; TYPB is linear in θ̇p (no truncation)
  EXPECT_NEAR(l.t_Po_P.y().v[0], fd_z, 1e-6 * std::abs(fd_z) + 1e-4);
  EXPECT_NEAR(l.t_Po_P.y().v[1], fd_r, 1e-6 * std::abs(fd_r) + 1e-4);
  EXPECT_GT(std::abs(fd_z), 1.0);
  EXPECT_GT(std::abs(fd_r), 1.0);
}

}  // namespace
}  // namespace drogue::core
