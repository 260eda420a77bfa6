// Tests core/compare/divergence.h: the relative-rotation angle of known rotations, the Euler
// and quaternion attitudes of one rotation agreeing, statistics and thresholds of a synthetic
// series, freeze windows against a synthetic FROZEN column, and the threshold overrides.

#include "core/compare/divergence.h"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/compare/compare_report.h"
#include "core/models/error.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/quaternion/quaternion_simulation.h"

using drogue::core::models::EulerAngles1974;
using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::models::RotationBIFrom1974;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

namespace drogue::core::compare {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A rotation matrix → quaternion → angle round trip loses a few ulps of the matrix entries:
// the angle carries an absolute error of that order (entries are O(1)).
constexpr double kAngleTolerance = 16 * kEps;

Eigen::Matrix3d Rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(RelativeRotationAngle, KnownRotations) {
  const Eigen::Matrix3d R_a = Rot(0.7, Eigen::Vector3d(1, -2, 0.5));
  EXPECT_NEAR(RelativeRotationAngle(R_a, R_a), 0.0, kAngleTolerance);
  for (double angle : {1e-9, 1e-4, 0.1, 1.0, 2.5, 3.1}) {
    for (const Eigen::Vector3d& axis :
         {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(-0.3, 0.2, 0.9)}) {
      const Eigen::Matrix3d R_b = R_a * Rot(angle, axis);
      EXPECT_NEAR(RelativeRotationAngle(R_a, R_b), angle, kAngleTolerance)
          << "angle " << angle;
      // Symmetric, and the same whichever side the extra rotation is applied.
      EXPECT_NEAR(RelativeRotationAngle(R_b, R_a), angle, kAngleTolerance);
      EXPECT_NEAR(RelativeRotationAngle(R_a, Rot(angle, axis) * R_a), angle, kAngleTolerance);
    }
  }
  // A half turn: q and −q fold together, the angle is π (not 0, not 2π).
  EXPECT_NEAR(RelativeRotationAngle(R_a, R_a * Rot(units::kPi, Eigen::Vector3d(0, 1, 0))),
              units::kPi, kAngleTolerance);
}

OutputRow NanRow(double t) {
  OutputRow r;
  r.fill(kNaN);
  r[col::T] = t;
  r[col::FROZEN] = 0;
  return r;
}

/// A legacy row (Euler angles) and a reference row (quaternion) of the same attitude.
void SetAttitude(const EulerAngles1974& e, OutputRow* legacy, OutputRow* reference) {
  (*legacy)[col::PSIE] = e.psi;
  (*legacy)[col::THEE] = e.theta;
  (*legacy)[col::PHIE] = e.phi;
  const Eigen::Quaterniond q(RotationBIFrom1974(e).transpose());
  (*reference)[col::Q0] = q.w();
  (*reference)[col::Q1] = q.x();
  (*reference)[col::Q2] = q.y();
  (*reference)[col::Q3] = q.z();
}

TEST(Difference, EulerAndQuaternionOfOneAttitudeAgree) {
  for (const EulerAngles1974& e : {EulerAngles1974{0.3, -1.2, 2.0}, EulerAngles1974{0, 1.5, 0},
                                   EulerAngles1974{-2.9, 0.1, -0.4}}) {
    OutputRow l = NanRow(0), r = NanRow(0);
    SetAttitude(e, &l, &r);
    EXPECT_NEAR(Difference(Quantity::kAttitude, l, r), 0.0, kAngleTolerance);
    // 0.01 rad more θ on the legacy side is a 0.01 rad relative rotation.
    l[col::THEE] += 0.01;
    EXPECT_NEAR(Difference(Quantity::kAttitude, l, r), 0.01, 1e-12);
  }
  // No decelerator in either row: the decelerator axis is not applicable.
  EXPECT_TRUE(std::isnan(Difference(Quantity::kDeceleratorAxis, NanRow(0), NanRow(0))));
}

TEST(Difference, DeceleratorAxisFromEulerMatchesQuaternion) {
  const double psi_p = 0.4, theta_p = 275.0 * units::kPi / 180.0;
  OutputRow l = NanRow(0), r = NanRow(0);
  l[col::PSIPE] = psi_p;
  l[col::THEPE] = theta_p;
  // [Cp] of eq. (6) is R_PI; its transpose maps decelerator to inertial axes.
  const double sp = std::sin(psi_p), cp = std::cos(psi_p), st = std::sin(theta_p),
               ct = std::cos(theta_p);
  Eigen::Matrix3d Cp;
  Cp << cp * ct, -sp * ct, st, sp, cp, 0.0, -cp * st, sp * st, ct;
  const Eigen::Quaterniond q(Cp.transpose());
  r[col::QP0] = q.w();
  r[col::QP1] = q.x();
  r[col::QP2] = q.y();
  r[col::QP3] = q.z();
  EXPECT_NEAR(Difference(Quantity::kDeceleratorAxis, l, r), 0.0, kAngleTolerance);
}

/// Legacy and reference rows every 0.01 s with a position difference of 0.001·t m and
/// FROZEN = 1 at T = 0.05, 0.06 (one window 0.045 .. 0.065 at SUBR resolution).
struct Synthetic {
  std::vector<OutputRow> legacy, reference;
};
Synthetic MakeSynthetic() {
  Synthetic s;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.01 * k;
    OutputRow l = NanRow(t), r = NanRow(t);
    l[col::X] = 0.001 * t;
    l[col::Y] = l[col::Z] = r[col::X] = r[col::Y] = r[col::Z] = 0;
    l[col::TENS] = 1000.0 + (k == 4 ? 30.0 : 0.0);
    r[col::TENS] = 1000.0;
    l[col::FROZEN] = (k == 5 || k == 6) ? 1.0 : 0.0;
    s.legacy.push_back(l);
    s.reference.push_back(r);
  }
  return s;
}

// Rows built as 0.01·k carry rounding of a few ulps of t; the statistics' times compare
// to that.
constexpr double kTimeTolerance = 1e-12;

TEST(CalcDivergence, StatisticsThresholdsAndVerdicts) {
  const Synthetic s = MakeSynthetic();
  Thresholds thr = DefaultThresholds();
  thr[static_cast<std::size_t>(Quantity::kPosition)] = 0.55e-4;  // exceeded from T = 0.06 on
  const Divergence d = CalcDivergence(s.legacy, s.reference, {}, thr, kTimeTolerance);
  ASSERT_EQ(d.t.size(), 11u);
  const QuantityStats& p = d.stats[static_cast<std::size_t>(Quantity::kPosition)];
  ASSERT_TRUE(p.applicable);
  EXPECT_NEAR(p.max, 1e-4, 1e-18);
  EXPECT_NEAR(p.t_max, 0.1, kTimeTolerance);
  // RMS of 0.001·t over t = 0, 0.01 … 0.1: 1e-5 · √(Σk²/11) = 1e-5 · √35.
  EXPECT_NEAR(p.rms, 1e-5 * std::sqrt(35.0), 1e-18);
  ASSERT_TRUE(p.t_exceed.has_value());
  EXPECT_NEAR(*p.t_exceed, 0.06, kTimeTolerance);
  EXPECT_EQ(Verdict(p), "DIVERGE");
  // Tension: 30 N of a 1000 N peak is 3 %, above the default 1 %; relative threshold = 10 N.
  const QuantityStats& tens = d.stats[static_cast<std::size_t>(Quantity::kTension)];
  EXPECT_NEAR(tens.threshold, 10.0, 1e-12);
  EXPECT_FALSE(tens.agrees());
  // No attitude columns: not applicable, and not counted against agreement.
  EXPECT_FALSE(d.stats[static_cast<std::size_t>(Quantity::kAttitude)].applicable);
  EXPECT_FALSE(d.agrees());
}

TEST(CalcDivergence, WindowsMatchTheFrozenColumn) {
  const Synthetic s = MakeSynthetic();
  FreezeWindowInput w;
  w.t_enter = 0.045;
  w.t_exit = 0.065;
  w.true_enter = 0.046;
  w.true_exit = 0.064;
  w.tniny = 0.04;
  const Divergence d = CalcDivergence(s.legacy, s.reference, {w}, DefaultThresholds(), kTimeTolerance);
  ASSERT_EQ(d.windows.size(), 1u);
  const WindowReport& r = d.windows[0];
  ASSERT_TRUE(r.row_enter && r.row_exit);
  EXPECT_NEAR(*r.row_enter, 0.05, kTimeTolerance);
  EXPECT_NEAR(*r.row_exit, 0.07, kTimeTolerance);
  EXPECT_NEAR(r.t_before, 0.04, kTimeTolerance);
  EXPECT_NEAR(r.t_after, 0.07, kTimeTolerance);
  const WindowErrors& e = r.errors[static_cast<std::size_t>(Quantity::kPosition)];
  EXPECT_NEAR(e.at_entry, 0.04e-3, 1e-18);
  EXPECT_NEAR(e.at_exit, 0.07e-3, 1e-18);
  EXPECT_NEAR(e.growth, 0.03e-3, 1e-18);
  EXPECT_DOUBLE_EQ(r.peak_tens_legacy, 1030.0);  // the T = 0.04 row is the window's "before"
  EXPECT_TRUE(d.unmatched_frozen_spans.empty());
  // Without the run summary's window the FROZEN rows are reported as unaccounted for.
  const Divergence none = CalcDivergence(s.legacy, s.reference, {}, DefaultThresholds(), kTimeTolerance);
  ASSERT_EQ(none.unmatched_frozen_spans.size(), 1u);
  EXPECT_NEAR(none.unmatched_frozen_spans[0].first, 0.05, kTimeTolerance);
  EXPECT_NEAR(none.unmatched_frozen_spans[0].second, 0.06, kTimeTolerance);
}

TEST(AlignRows, KeepsOnlyCommonTimes) {
  std::vector<OutputRow> legacy, reference;
  for (double t : {0.0, 0.01, 0.015, 0.02}) legacy.push_back(NanRow(t));
  for (double t : {0.0, 0.01, 0.02, 0.03}) reference.push_back(NanRow(t + 1e-14));
  const AlignedRows a = AlignRows(legacy, reference, 1e-9);
  ASSERT_EQ(a.legacy.size(), 3u);
  EXPECT_DOUBLE_EQ(a.legacy[2][col::T], 0.02);
}

TEST(SetThreshold, OverridesInReportUnitsAndNamesBadKeys) {
  Thresholds t = DefaultThresholds();
  SetThreshold("attitude=0.5", units::UnitSystem::kEnglish, &t);
  EXPECT_NEAR(t[static_cast<std::size_t>(Quantity::kAttitude)], 0.5 * units::kPi / 180.0, 1e-15);
  SetThreshold("position=2", units::UnitSystem::kEnglish, &t);
  EXPECT_NEAR(t[static_cast<std::size_t>(Quantity::kPosition)], 2 * units::kMetrePerFoot, 1e-15);
  SetThreshold("position=2", units::UnitSystem::kMetric, &t);
  EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(Quantity::kPosition)], 2.0);
  SetThreshold("tension=2.5", units::UnitSystem::kEnglish, &t);
  EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(Quantity::kTension)], 0.025);
  EXPECT_THROW(SetThreshold("altitude=1", units::UnitSystem::kEnglish, &t), InputError);
  EXPECT_THROW(SetThreshold("attitude", units::UnitSystem::kEnglish, &t), InputError);
  EXPECT_THROW(SetThreshold("attitude=-1", units::UnitSystem::kEnglish, &t), InputError);
  EXPECT_THROW(SetThreshold("attitude=1x", units::UnitSystem::kEnglish, &t), InputError);
  try {
    SetThreshold("altitude=1", units::UnitSystem::kEnglish, &t);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown quantity 'altitude'"), std::string::npos);
  }
}

TEST(ReferenceErrorTest, TakesTheLargerOfTheToleranceAndGridEstimates) {
  ReferenceError re;
  re.tolerance_ratio = 0.01;
  re.loose_difference[0] = 1e-6;  // tolerance estimate 1e-8
  re.grid_difference[0] = 0.0;
  re.loose_difference[1] = 0.0;   // grid-limited steps: the tolerance runs coincide
  re.grid_difference[1] = 3.1e-7; // Richardson: 3.1e-7 · 32/31 = 3.2e-7
  const auto e = re.Estimate();
  EXPECT_DOUBLE_EQ(e[0], 1e-8);
  EXPECT_NEAR(e[1], 3.2e-7, 1e-21);
}

}  // namespace
}  // namespace drogue::core::compare
