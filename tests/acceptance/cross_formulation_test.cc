/// Issue 3 acceptance: on the sample case the quaternion formulation (core/) and the 1974
/// Euler-angle formulation (legacy_euler/) converge to the same solution. Over the smooth
/// interval T0–0.5 s (before the first passage near vertical at ≈ 1.75 s), with the legacy's
/// trigonometry in double precision throughout (single_precision_trig = false) unless said:
///
/// 1. with identical fixed RK4 steps h, the quaternion − legacy difference is far below the
///    runs' own step errors and shrinks as h⁴ once the one physics difference that acts here,
///    the legacy tether's pushing damper (TPD < 0), is switched off in the legacy
///    (LegacyOptions::tension_only_tether);
/// 2. with that difference in, it does not shrink with h, and its size is that of the
///    damper's push;
/// 3. DP5(4) at rtol 1e-10 agrees with the legacy at its finest step to 1e-6 relative in every
///    state variable.
///
/// The study, its tables and the named differences: docs/cross-formulation.md.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/models/case.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/io/read_case.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue {
namespace {

namespace col = core::output::col;
using core::output::OutputRow;

constexpr double kEnd = 0.5;            ///< [s] end of the smooth interval
constexpr double kRowInterval = 0.01;   ///< [s] the sample's DT1·DTP: rows compared there
constexpr int kRowsCompared = 50;       ///< rows at 0.01 … 0.50 s

core::models::Case SampleCase() {
  core::models::Case c =
      core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck")
          .at(0);
  c.control.ttt = kEnd;
  return c;
}

/// Rows at k·kRowInterval, k = 0 … kRowsCompared.
using Rows = std::vector<OutputRow>;

/// Index of a row time on the 0.01 s grid, or −1 off it (legacy rows come every step).
int GridIndex(double t) {
  const double k = t / kRowInterval;
  const long ki = std::lround(k);
  constexpr double kOnGrid = 1e-6;  // t accumulates h by addition: a few ulps off k·0.01
  return std::abs(k - static_cast<double>(ki)) < kOnGrid && ki <= kRowsCompared
             ? static_cast<int>(ki)
             : -1;
}

struct LegacyRun {
  Rows rows;
  double most_negative_tpd = 0;  ///< [N] min over every step start of TPD
  double push_impulse = 0;       ///< [N s] ∫ min(TPD, 0) dt by the step starts
};

LegacyRun RunLegacy(double h, bool tension_only, bool single_trig = false) {
  core::models::Case c = SampleCase();
  c.control.dtp = 1;  // a row every step: the push impulse is summed at step resolution
  legacy_euler::LegacyOptions o;
  o.single_precision_trig = single_trig;
  o.dt1_override = h;
  o.tension_only_tether = tension_only;
  LegacyRun run;
  run.rows.assign(kRowsCompared + 1, OutputRow{});
  std::vector<bool> seen(kRowsCompared + 1, false);
  const legacy_euler::RunSummary s = legacy_euler::RunLegacy(c, o, [&](const OutputRow& r) {
    if (r[col::T] < kEnd) {
      run.most_negative_tpd = std::min(run.most_negative_tpd, r[col::TPD]);
      run.push_impulse += std::min(r[col::TPD], 0.0) * h;
    }
    const int k = GridIndex(r[col::T]);
    if (k >= 0) {
      run.rows[static_cast<std::size_t>(k)] = r;
      seen[static_cast<std::size_t>(k)] = true;
    }
  });
  EXPECT_NE(s.reason, legacy_euler::EndReason::kError) << s.error;
  for (int k = 0; k <= kRowsCompared; ++k) {
    EXPECT_TRUE(seen[static_cast<std::size_t>(k)]) << "legacy h = " << h << ": no row at "
                                                   << k * kRowInterval << " s";
  }
  return run;
}

Rows RunQuaternion(const core::quaternion::QuaternionOptions& base) {
  core::quaternion::QuaternionOptions o = base;
  o.t_end = kEnd;
  // Like for like: the 1974 program has only the listing's decelerator damping law (the
  // roll-invariant default is a named physics difference, docs/quaternion-formulation.md).
  o.decelerator_damping = core::models::DeceleratorDamping::kListing;
  Rows rows;
  const core::quaternion::RunSummary s =
      core::quaternion::RunQuaternion(SampleCase(), o, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, core::quaternion::EndReason::kTime) << s.error;
  EXPECT_EQ(rows.size(), static_cast<std::size_t>(kRowsCompared + 1));
  return rows;
}

Rows RunQuaternionRk4(double h) {
  core::quaternion::QuaternionOptions o;
  o.dt = h;
  return RunQuaternion(o);
}

/// The compared state: forebody O position and velocity, attitude, body rates; decelerator
/// c.g. position and velocity, its X axis; tether tension.
enum Quantity { kPos, kVel, kAtt, kRate, kPPos, kPVel, kPAxis, kTens, kQuantities };
const char* const kQuantityName[kQuantities] = {"p_Bo", "v_Bo",  "attitude", "w_B",
                                                "p_Po", "v_Po", "x_P",      "TENS"};
using Diffs = std::array<double, kQuantities>;

Eigen::Vector3d Vec(const OutputRow& r, std::size_t x, std::size_t y, std::size_t z) {
  return {r[x], r[y], r[z]};
}
Eigen::Vector3d PosBo(const OutputRow& r) { return Vec(r, col::X, col::Y, col::Z); }
Eigen::Vector3d VelBo(const OutputRow& r) { return Vec(r, col::XD, col::YD, col::ZD); }
Eigen::Vector3d PosPo(const OutputRow& r) { return Vec(r, col::XP, col::YP, col::ZP); }
Eigen::Vector3d VelPo(const OutputRow& r) { return Vec(r, col::XPD, col::YPD, col::ZPD); }
Eigen::Vector3d Rates(const OutputRow& r) { return Vec(r, col::OMXBE, col::OMYBE, col::OMZBE); }

/// R_BI of either model: the legacy rows carry the 1974 angles (Q0 … are NaN).
Eigen::Matrix3d RotationBI(const OutputRow& r) {
  if (std::isnan(r[col::Q0])) {
    return core::models::RotationBIFrom1974({r[col::PSIE], r[col::THEE], r[col::PHIE]});
  }
  return Eigen::Quaterniond(r[col::Q0], r[col::Q1], r[col::Q2], r[col::Q3])
      .normalized()
      .toRotationMatrix()
      .transpose();
}

/// The decelerator's X axis in I: the legacy's first row of [Cp] (ψp, θp), or R_IP e_x.
Eigen::Vector3d DeceleratorAxis(const OutputRow& r) {
  if (std::isnan(r[col::QP0])) {
    const double psi = r[col::PSIPE], theta = r[col::THEPE];
    return {std::cos(psi) * std::cos(theta), -std::sin(psi) * std::cos(theta), std::sin(theta)};
  }
  return Eigen::Quaterniond(r[col::QP0], r[col::QP1], r[col::QP2], r[col::QP3])
      .normalized()
      .toRotationMatrix()
      .col(0);
}

Diffs Difference(const OutputRow& a, const OutputRow& b) {
  Diffs d;
  d[kPos] = (PosBo(a) - PosBo(b)).norm();
  d[kVel] = (VelBo(a) - VelBo(b)).norm();
  d[kAtt] = Eigen::AngleAxisd(Eigen::Matrix3d(RotationBI(a) * RotationBI(b).transpose())).angle();
  d[kRate] = (Rates(a) - Rates(b)).norm();
  d[kPPos] = (PosPo(a) - PosPo(b)).norm();
  d[kPVel] = (VelPo(a) - VelPo(b)).norm();
  const Eigen::Vector3d xa = DeceleratorAxis(a), xb = DeceleratorAxis(b);
  d[kPAxis] = std::atan2(xa.cross(xb).norm(), xa.dot(xb));
  d[kTens] = std::abs(a[col::TENS] - b[col::TENS]);
  return d;
}

/// Max over the rows 0.01 … 0.5 s of each difference.
Diffs MaxDifference(const Rows& a, const Rows& b) {
  Diffs m{};
  for (int k = 1; k <= kRowsCompared; ++k) {
    const Diffs d = Difference(a[static_cast<std::size_t>(k)], b[static_cast<std::size_t>(k)]);
    for (int i = 0; i < kQuantities; ++i) m[i] = std::max(m[i], d[i]);
  }
  return m;
}

/// Scale of each quantity over the interval, for relative differences: the path length from
/// T0 for positions, the peak speed for velocities, 1 rad for angles, the peak |ω_B| for the
/// body rates, the peak TENS for the tension.
Diffs Scales(const Rows& ref) {
  Diffs s{};
  s[kAtt] = s[kPAxis] = 1.0;
  for (const OutputRow& r : ref) {
    s[kPos] = std::max(s[kPos], (PosBo(r) - PosBo(ref.front())).norm());
    s[kVel] = std::max(s[kVel], VelBo(r).norm());
    s[kRate] = std::max(s[kRate], Rates(r).norm());
    s[kPPos] = std::max(s[kPPos], (PosPo(r) - PosPo(ref.front())).norm());
    s[kPVel] = std::max(s[kPVel], VelPo(r).norm());
    s[kTens] = std::max(s[kTens], r[col::TENS]);
  }
  return s;
}

// Steps of the study: h and h/2 (row interval 0.01 s = 1 and 2 steps), and each run's own
// reference at h/8 for its step error.
constexpr double kCoarse = 0.01;  // [s] the sample's DT1
constexpr double kFine = kCoarse / 2;
constexpr double kSelfReferenceFactor = 8;

// The legacy's finest step: 20 µs (RK4 is kink-limited here, so its error falls only
// ~linearly with h: ~4e-8 of the decelerator speed at 20 µs; 25 000 steps run in ~0.3 s).
constexpr double kFinestLegacyStep = 2e-5;

/// DP5(4) at rtol 1e-10. The state is SI: positions ~6e3 m and speeds ~170 m/s are held by
/// rtol; quaternion components (≤ 1) and rates (≤ 0.4 rad/s) get atol = rtol × their unit
/// scale.
Rows RunQuaternionDp5() {
  core::quaternion::QuaternionOptions o;
  o.integrator = core::quaternion::QuaternionIntegrator::kDormandPrince54;
  o.rtol = 1e-10;
  o.atol = 1e-10;
  return RunQuaternion(o);
}

TEST(CrossFormulation, EqualRk4StepsAgreeFarBelowTheStepErrorAndConvergeAsH4) {
  // The formulation difference (coordinates of the truncation error) against the step
  // error itself (the tether's taut/slack switch and the piecewise-linear tables limit RK4's
  // order on this case to ~0–1, identically in both formulations). Observed ≤ 2e-4 of the
  // step error at h = 0.01 s; 1e-2 keeps a 50× margin and still says "two orders below".
  constexpr double kDifferenceOverStepError = 1e-2;
  // Fourth order halves to 1/16; observed ratios 14–19 from h = 0.01 to 0.005 s. A ratio of
  // 8 still requires order ≥ 3, which no kink-limited error on this case reaches (each
  // run's own step error shrinks by 1.26 over the same halving).
  constexpr double kMinHalvingRatio = 8;
  Diffs d_coarse{};
  for (double h : {kCoarse, kFine}) {
    const Rows q = RunQuaternionRk4(h);
    const Rows l = RunLegacy(h, /*tension_only=*/true).rows;
    const Rows q_ref = RunQuaternionRk4(h / kSelfReferenceFactor);
    const Diffs d = MaxDifference(q, l);
    const Diffs step_error = MaxDifference(q, q_ref);
    for (int i = 0; i < kQuantities; ++i) {
      EXPECT_LT(d[i], kDifferenceOverStepError * step_error[i])
          << kQuantityName[i] << " at h = " << h << ": Q − L " << d[i] << ", Q's step error "
          << step_error[i];
      if (h == kFine) {
        EXPECT_GT(d_coarse[i], kMinHalvingRatio * d[i])
            << kQuantityName[i] << ": Q − L at h = " << kCoarse << " is " << d_coarse[i]
            << ", at h/2 " << d[i];
      }
    }
    d_coarse = d;
  }
}

TEST(CrossFormulation, LegacyPushingDamperIsAStepIndependentDifference) {
  // The listing lets TPD = TENS + DAMP go negative (the damper pushes while the stretched
  // tether shortens, just after T0); the quaternion pair is tension only. That difference
  // does not shrink with h: at h/8 = 1.25 ms it is as large as at h = 10 ms (observed ratio
  // 0.85 in v_Po; 0.5 is "not converging": a fourth-order difference would be 1/4096).
  constexpr double kNotShrinking = 0.5;
  const LegacyRun l = RunLegacy(kCoarse, /*tension_only=*/false);
  const LegacyRun l_fine = RunLegacy(kCoarse / kSelfReferenceFactor, false);
  const Diffs d = MaxDifference(RunQuaternionRk4(kCoarse), l.rows);
  const Diffs d_fine =
      MaxDifference(RunQuaternionRk4(kCoarse / kSelfReferenceFactor), l_fine.rows);
  ASSERT_LT(l_fine.most_negative_tpd, 0.0);  // the listing's damper does push here
  EXPECT_GT(d_fine[kPVel], kNotShrinking * d[kPVel]);
  // Size: the push lasts until ~0.02 s, then the tether is slack until ~0.09 s. At 0.05 s,
  // inside that free flight, the difference is the push's impulse J = ∫ min(TPD, 0) dt
  // (DP5 against the finest legacy, J summed at its step starts) acting on each body.
  // - Decelerator c.g.: |J| / (MP + MPAL); the apparent axial mass of the SPR0 canopy
  //   (8 ft²) is ~1% of MP.
  // - Forebody point O: the tether pulls at Bt perpendicular to the centerline (the sample's
  //   decelerator starts normal to it), so the impulse also spins the body about its c.g.
  //   and O, |XBAR| behind the c.g., gets J/M · (1 + M·|A − XBAR|·|XBAR| / IY_cm).
  // Both to 5%: MPAL, the tether's few-degree tilt from perpendicular, and the sum's
  // resolution (each ~1%). Later the tether's snatch redistributes and amplifies it.
  constexpr std::size_t kFreeFlightRow = 5;  // t = 0.05 s
  constexpr double kImpulseModel = 0.05;
  const LegacyRun l_finest = RunLegacy(kFinestLegacyStep, false);
  const Diffs d_free =
      Difference(RunQuaternionDp5()[kFreeFlightRow], l_finest.rows[kFreeFlightRow]);
  const core::models::Case c = SampleCase();
  const double m = c.forebody.weight / core::models::kListingG0;
  const double mp = (c.decelerator->body.wtc + c.decelerator->body.wtl) / core::models::kListingG0;
  const double x_cg = c.forebody.p_BoBcm_B[0];
  const double lever = std::abs(c.forebody.p_BoBt_B[0] - x_cg);
  const double iy_cg = c.forebody.iyb - m * x_cg * x_cg;
  const double j = std::abs(l_finest.push_impulse);
  const double dv_o = j / m * (1 + m * lever * std::abs(x_cg) / iy_cg);
  EXPECT_NEAR(d_free[kVel], dv_o, kImpulseModel * dv_o);
  EXPECT_NEAR(d_free[kPVel], j / mp, kImpulseModel * j / mp);
}

TEST(CrossFormulation, DormandPrinceAgreesWithFinestLegacyToOnePartInAMillion) {
  // The acceptance bound of issue 3, per quantity relative to its scale (Scales()).
  constexpr double kAcceptance = 1e-6;
  const Rows dp5 = RunQuaternionDp5();
  const Diffs scale = Scales(dp5);
  const Diffs d = MaxDifference(dp5, RunLegacy(kFinestLegacyStep, /*tension_only=*/true).rows);
  for (int i = 0; i < kQuantities; ++i) {
    EXPECT_LT(d[i], kAcceptance * scale[i])
        << kQuantityName[i] << ": DP5 − legacy " << d[i] << " of scale " << scale[i];
  }
  // The 1974 single-precision trigonometry adds ~5e-7 of the peak TENS and ~1e-7 of the
  // decelerator speed: the bound still holds with the listing's own precision.
  const Diffs d_single =
      MaxDifference(dp5, RunLegacy(kFinestLegacyStep, true, /*single_trig=*/true).rows);
  for (int i = 0; i < kQuantities; ++i) {
    EXPECT_LT(d_single[i], kAcceptance * scale[i])
        << kQuantityName[i] << " (single-precision trig): " << d_single[i];
  }
  // The listing's pushing damper is the one difference beyond the bound: the decelerator
  // speed differs by ~2.7e-5 of its scale. (A check that it is there, not its size: that
  // is bracketed by the push impulse in LegacyPushingDamperIsAStepIndependentDifference.)
  const Diffs d_as_listed = MaxDifference(dp5, RunLegacy(kFinestLegacyStep, false).rows);
  EXPECT_GT(d_as_listed[kPVel], 10 * kAcceptance * scale[kPVel]);
}

}  // namespace
}  // namespace drogue
