/// Tests of core/quaternion/quaternion_simulation.h: the sample case through both integrators, the
/// 1974 Euler extraction, RK4's order on a smooth (torque-free, single-body) case, and energy
/// conservation of a single body with no aerodynamics.

#include "core/models/euler_kinematics_1974.h"
#include "core/quaternion/quaternion_simulation.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/models/atmosphere.h"
#include "core/io/read_case.h"

using drogue::core::models::ApparentMassRates;
using drogue::core::models::Case;
using drogue::core::quaternion::FillsColumn;
using drogue::core::models::ForebodyData;
using drogue::core::output::OutputColumns;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionIntegrator;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RowColumns;
using drogue::core::quaternion::RunQuaternion;
namespace col = drogue::core::output::col;
using drogue::core::models::kListingEarthRadius;
using drogue::core::models::kListingG0;
using drogue::core::models::kListingGravity;
using drogue::core::output::kNumColumns;

namespace drogue::core {
namespace {

const std::string kSampleDeck =
    std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";

std::vector<OutputRow> RunRows(const Case& c, const QuaternionOptions& o,
                           quaternion::RunSummary* summary = nullptr) {
  std::vector<OutputRow> rows;
  const quaternion::RunSummary s = RunQuaternion(c, o, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  if (summary != nullptr) *summary = s;
  return rows;
}

TEST(QuaternionSimulation, SampleRunsWithRk4AndDormandPrince) {
  const Case c = io::ReadCases(kSampleDeck).at(0);
  QuaternionOptions o;
  o.t_end = 0.5;
  const std::vector<OutputRow> rk4 = RunRows(c, o);
  o.integrator = QuaternionIntegrator::kDormandPrince54;
  quaternion::RunSummary s;
  const std::vector<OutputRow> dp5 = RunRows(c, o, &s);
  // Rows every DT1·DTP = 0.01 s from T0 = 0 through 0.5 s.
  ASSERT_EQ(rk4.size(), 51u);
  ASSERT_EQ(dp5.size(), 51u);
  EXPECT_GT(s.rejected_steps + s.steps, 0);
  for (std::size_t i = 0; i < rk4.size(); ++i) {
    // Output times exact to the rounding of t0 + k·interval.
    EXPECT_NEAR(dp5[i][col::T], 0.01 * static_cast<double>(i), 1e-12);
    EXPECT_EQ(rk4[i][col::FROZEN], 0.0);
    const double qn = std::hypot(std::hypot(rk4[i][col::Q0], rk4[i][col::Q1]),
                                 std::hypot(rk4[i][col::Q2], rk4[i][col::Q3]));
    EXPECT_NEAR(qn, 1.0, 1e-14);  // projected after every step: unit to rounding
  }
  // RK4 at DT1 = 0.01 s against DP5(4) at rtol 1e-8: the tether loads in the 0.4–0.5 s
  // snatch are RK4's worst (observed ≤ 1e-4 relative; 1e-3 keeps a 10× margin) and the
  // trajectory is held to 1 mm, 1e-5 rad.
  const OutputRow& a = rk4.back();
  const OutputRow& b = dp5.back();
  EXPECT_NEAR(a[col::Z], b[col::Z], 1e-3);
  EXPECT_NEAR(a[col::ZP], b[col::ZP], 1e-3);
  EXPECT_NEAR(a[col::THEE], b[col::THEE], 1e-5);
  EXPECT_NEAR(a[col::TENS], b[col::TENS], 1e-3 * std::abs(b[col::TENS]));
  EXPECT_GT(b[col::TENS], 0.0);
}

// Rows without the derivative's columns (what a sweep's metrics read) are the full rows bit
// for bit in every column they fill, and NaN in exactly those FillsColumn excludes; both
// integrators, through the sample's snatch and inflation.
TEST(QuaternionSimulation, StateAndLoadsRowsAreTheFullRowsWithoutTheDerivativeColumns) {
  const Case c = io::ReadCases(kSampleDeck).at(0);
  for (const QuaternionIntegrator integrator :
       {QuaternionIntegrator::kRk4, QuaternionIntegrator::kDormandPrince54}) {
    QuaternionOptions o;
    o.t_end = 1.0;
    o.integrator = integrator;
    const std::vector<OutputRow> full = RunRows(c, o);
    o.row_columns = RowColumns::kStateAndLoads;
    const std::vector<OutputRow> lean = RunRows(c, o);
    ASSERT_EQ(full.size(), lean.size());
    int skipped = 0;
    for (std::size_t k = 0; k < kNumColumns; ++k) {
      if (!FillsColumn(RowColumns::kStateAndLoads, k)) ++skipped;
      EXPECT_TRUE(FillsColumn(RowColumns::kAll, k));
    }
    EXPECT_EQ(skipped, 19);  // accelerations (6), Euler rates/accelerations (6), path
                             // angles (3), decelerator angles and rates (4)
    for (std::size_t i = 0; i < full.size(); ++i) {
      for (std::size_t k = 0; k < kNumColumns; ++k) {
        if (FillsColumn(RowColumns::kStateAndLoads, k)) {
          // Bit for bit (NaN columns of the quaternion rows compare equal as bits too).
          EXPECT_EQ(std::memcmp(&full[i][k], &lean[i][k], sizeof(double)), 0)
              << "row " << i << " column " << k;
        } else {
          EXPECT_TRUE(std::isnan(lean[i][k])) << "row " << i << " column " << k;
          EXPECT_FALSE(std::isnan(full[i][k])) << "row " << i << " column " << k;
        }
      }
    }
  }
}

TEST(QuaternionSimulation, DormandPrinceRowsCostNoRestarts) {
  // Rows every 1 ms against one row at the end: the rows come from the dense output, so the
  // derivative evaluations stay nearly the same (the restarts the physics needs — reefing
  // boundaries, inflation kinks, slack/taut events, the last row — are common to both).
  Case c = io::ReadCases(kSampleDeck).at(0);
  c.control.automatic_step = false;
  c.control.dt1 = 0.001;
  QuaternionOptions o;
  o.integrator = QuaternionIntegrator::kDormandPrince54;
  o.rtol = o.atol = 1e-6;
  c.control.dtp = 1;
  quaternion::RunSummary every_ms;
  const std::vector<OutputRow> rows = RunRows(c, o, &every_ms);
  c.control.dtp = std::round(c.control.ttt / c.control.dt1);
  quaternion::RunSummary at_end;
  const std::vector<OutputRow> end_rows = RunRows(c, o, &at_end);
  ASSERT_EQ(end_rows.size(), 2u);
  ASSERT_EQ(rows.size(), every_ms.rows);
  EXPECT_EQ(every_ms.rows, 5001u);
  // The acceptance of issue 7: ≤ 1.2× (restarting at every row cost ~10×).
  constexpr double kMaxEvaluationRatio = 1.2;
  EXPECT_LE(static_cast<double>(every_ms.rhs_evaluations),
            kMaxEvaluationRatio * static_cast<double>(at_end.rhs_evaluations))
      << every_ms.rhs_evaluations << " vs " << at_end.rhs_evaluations;
  // Both end on the same integrated last row: the same state to the tolerance's scale
  // (relative 1e-6 on ~100 m/s velocities, amplified by the stiff tether over 5 s).
  constexpr double kVelocityAgreement = 1e-2;  // [m/s]
  EXPECT_NEAR(rows.back()[col::ZPD], end_rows.back()[col::ZPD], kVelocityAgreement);
  EXPECT_NEAR(rows.back()[col::ZD], end_rows.back()[col::ZD], kVelocityAgreement);
}

TEST(QuaternionSimulation, KirchhoffApparentMassRunsFromTheFirstStageBoundary) {
  // The sample's stage 1 starts at TOTR0 = T0: the İXPB difference at T0 must not reach into
  // the stage whose XPBDI is latched only at the next step start (it did, and the run stopped).
  const Case c = io::ReadCases(kSampleDeck).at(0);
  QuaternionOptions o;
  o.t_end = 1.0;
  quaternion::RunSummary legacy_flux, kirchhoff;
  RunRows(c, o, &legacy_flux);
  o.mass_rates = ApparentMassRates::kKirchhoff;
  RunRows(c, o, &kirchhoff);
  // The two added-mass models are physically different: the snatch peak moves by 0.85 % (as
  // measured when written), 60× the RK4 step error of TENS at h = 0.01 s (5e-5 relative,
  // docs/cross-formulation.md) — a physics difference, not a numerical one.
  constexpr double kPhysicsDifference = 3e-3;
  EXPECT_GT(std::abs(kirchhoff.peak_tens - legacy_flux.peak_tens),
            kPhysicsDifference * legacy_flux.peak_tens);
}

/// A single-body case (no decelerator, no aero) tumbling with products of inertia.
Case TumblingBodyCase(bool cg_offset) {
  Case c = io::ReadCases(kSampleDeck).at(0);
  c.decelerator.reset();
  c.forebody_aero.reset();
  c.forebody.ixyb = 0.1 * c.forebody.iyb;
  c.forebody.ixzb = -0.05 * c.forebody.iyb;
  c.forebody.iyzb = 0.02 * c.forebody.iyb;
  c.forebody.p_BoBcm_B = cg_offset ? std::array<double, 3>{-1.0, 0.2, 0.1}
                                   : std::array<double, 3>{0.0, 0.0, 0.0};
  c.forebody.general = true;
  c.initial.w_IB_B = {1.5, 0.8, -1.2};  // [rad/s]
  c.initial.theta = 0.3;
  c.control.dt1 = 0.04;
  c.control.dtp = 1;
  c.control.ttt = 2.0;
  c.control.hhh = -1e9;
  return c;
}

TEST(QuaternionSimulation, Rk4IsFourthOrderOnSmoothCase) {
  const Case c = TumblingBodyCase(/*cg_offset=*/true);
  std::vector<std::vector<OutputRow>> runs;
  for (double h : {0.04, 0.02, 0.01}) {
    QuaternionOptions o;
    o.dt = h;
    runs.push_back(RunRows(c, o));
  }
  ASSERT_EQ(runs[0].size(), runs[2].size());
  for (std::size_t k : {col::Q0, col::Q1, col::Q2, col::Q3, col::OMXBE, col::OMZBE, col::X,
                        col::Z}) {
    const double d1 = std::abs(runs[0].back()[k] - runs[1].back()[k]);
    const double d2 = std::abs(runs[1].back()[k] - runs[2].back()[k]);
    ASSERT_GT(d2, 0.0);
    // 2⁴ = 16 for a 4th-order method; [12, 20] admits the next term at these (hω ≤ 0.08).
    EXPECT_GT(d1 / d2, 12.0) << OutputColumns()[k].name;
    EXPECT_LT(d1 / d2, 20.0) << OutputColumns()[k].name;
    std::printf("RK4 h/(h/2) vs (h/2)/(h/4) at T = 2 s, %s: ratio %.2f (d = %.3g)\n",
                std::string(OutputColumns()[k].name).c_str(), d1 / d2, d2);
  }
}

TEST(QuaternionSimulation, SingleBodyWithoutAeroConservesEnergy) {
  // c.g. at O: the listing's gravity g(Z of O) then acts at the c.g.'s own altitude, so it
  // derives from U = M·G0·RE·Z/(RE + Z) exactly.
  const Case c = TumblingBodyCase(/*cg_offset=*/false);
  QuaternionOptions o;
  o.dt = 0.01;
  const std::vector<OutputRow> rows = RunRows(c, o);
  const double m = c.forebody.weight / kListingG0;
  const Eigen::Matrix3d I = [&] {
    Eigen::Matrix3d t;
    const ForebodyData& f = c.forebody;
    t << f.ixb, -f.ixyb, -f.ixzb, -f.ixyb, f.iyb, -f.iyzb, -f.ixzb, -f.iyzb, f.izb;
    return t;
  }();
  auto energy = [&](const OutputRow& r) {
    const Eigen::Vector3d v(r[col::XD], r[col::YD], r[col::ZD]);
    const Eigen::Vector3d w(r[col::OMXBE], r[col::OMYBE], r[col::OMZBE]);
    const double z = r[col::Z];
    return 0.5 * m * v.squaredNorm() + 0.5 * w.dot(I * w) +
           m * kListingGravity * kListingEarthRadius * z / (kListingEarthRadius + z);
  };
  const double e0 = energy(rows.front());
  double worst = 0;
  for (const OutputRow& r : rows) worst = std::max(worst, std::abs(energy(r) - e0) / e0);
  // RK4 at h = 0.01 s (hω ≈ 0.02) over 2 s: the energy error is O((hω)⁴) per unit time on
  // the rotational part, ~1e-9 of it, and the rotational part is ~1e-6 of the total; the
  // 1e-10 bound is reached only by a force or torque that does work it should not.
  EXPECT_LT(worst, 1e-10);
  std::printf("single body, no aero: max relative energy drift %.3g over %zu rows\n", worst,
              rows.size());
}

}  // namespace
}  // namespace drogue::core
