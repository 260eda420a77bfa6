#include "core/models/aero_table.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/models/atmosphere.h"
#include "core/models/error.h"
#include "tests/core/models/sample_aero_tables.h"

using drogue::core::models::AeroPoint3;
using drogue::core::models::AeroTable2;
using drogue::core::models::AeroTable3;
using drogue::core::models::CalcAtmosphere1962;
using drogue::core::models::ClampLog;
using drogue::core::models::ClampRecord;
using drogue::core::models::InputError;
using drogue::core::models::RunError;
using drogue::core::models::Table2;
using drogue::core::models::Table3;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

using testing::Deg;
constexpr double kDeg = units::kRadianPerDegree;
// Interpolating printed 3-decimal data: a few rounding errors of O(10) values.
constexpr double kInterpRoundoff = 64 * 2.2e-16 * 25.0;

TEST(AeroTableTest, SampleCnAtNodesIsTheNodeValue) {
  const AeroTable3 cn("CN", testing::SampleCn());
  EXPECT_NEAR(cn.Interpolate(0.0, 90 * kDeg, 0.9), 18.3, kInterpRoundoff);
  EXPECT_NEAR(cn.Interpolate(360 * kDeg, 60 * kDeg, 1.96), 16.1, kInterpRoundoff);
  EXPECT_NEAR(cn.Interpolate(0.0, 0.0, 0.0), 0.0, kInterpRoundoff);
  EXPECT_NEAR(cn.Interpolate(180 * kDeg, 120 * kDeg, 0.4), 9.2, kInterpRoundoff);
}

TEST(AeroTableTest, SampleCnBetweenNodesByHand) {
  const AeroTable3 cn("CN", testing::SampleCn());
  // α = 87.5°, M = 0.75: at M 0.6 (10.8 + 10.7)/2 = 10.75, at M 0.9 (18.1 + 18.3)/2 = 18.2,
  // halfway in Mach: 14.475.
  EXPECT_NEAR(cn.Interpolate(10 * kDeg, 87.5 * kDeg, 0.75), 14.475, kInterpRoundoff);
  // α = 70°, M = 1.5: at M 1.2 (16.5 + 20.4)/2 = 18.45; at M 1.96 (16.1 + 20.2)/2 = 18.15;
  // weight (1.5 − 1.2)/0.76: 18.45 − 0.3·(0.3/0.76) = 18.331578947…
  EXPECT_NEAR(cn.Interpolate(0.0, 70 * kDeg, 1.5), 18.45 - 0.3 * 0.3 / 0.76, kInterpRoundoff);
}

// The sample output at T = 0.42 s prints ALPE = 92.710°, CN = 8.749, CLM = 4.123 with
// V = 545.28 ft/s at Z = 18770 ft. Mach from V/a(Z) (our atmosphere): ±0.005 ft/s in V is
// ±5e-6 in M, i.e. ±1.2e-4 in CN and CLM (dC/dM ≈ 24); ±0.0005° in α gives < 3e-5; the
// printed coefficients carry ±0.0005. This also pins the Mach weight to the listing's
// (AM − AAM(K−1))/(AAM(K) − AAM(K−1)) (the OCR's AAM(K) would give CN ≈ 3.8).
TEST(AeroTableTest, ReproducesTheSampleOutputsCnAndClm) {
  const AeroTable3 cn("CN", testing::SampleCn());
  const AeroTable3 clm("CLM", testing::SampleClm());
  const double mach = 545.28 * units::kMetrePerFoot /
                      CalcAtmosphere1962(18770.0 * units::kMetrePerFoot).speed_of_sound;
  constexpr double kPrintedDigits = 0.0005 + 1.2e-4 + 3e-5;
  EXPECT_NEAR(cn.Interpolate(0.0, 92.710 * kDeg, mach), 8.749, kPrintedDigits);
  EXPECT_NEAR(clm.Interpolate(0.0, 92.710 * kDeg, mach), 4.123, kPrintedDigits);
}

TEST(AeroTableTest, ReproducesLinearFunctionsExactlyWithRollDependence) {
  // C = 1 + 2φ + 3α + 4M on an uneven 3 × 3 × 2 grid: multilinear interpolation is exact.
  Table3 t;
  t.roll = {0.0, 0.5, 2.0};
  t.alpha = {-0.2, 0.1, 1.0};
  t.mach = {0.3, 1.1};
  for (double m : t.mach)
    for (double a : t.alpha)
      for (double r : t.roll) t.values.push_back(1 + 2 * r + 3 * a + 4 * m);
  const AeroTable3 lin("LIN", t);
  for (double r : {0.0, 0.3, 0.5, 1.7})
    for (double a : {-0.2, 0.05, 0.6})
      for (double m : {0.3, 0.7, 1.1})
        EXPECT_NEAR(lin.Interpolate(r, a, m), 1 + 2 * r + 3 * a + 4 * m, 32 * 2.2e-16 * 10);
  // A bilinear cross term on one cell: C = φ·α at corners of [0,1]²; at (0.25, 0.5) → 0.125.
  Table3 c;
  c.roll = {0, 1};
  c.alpha = {0, 1};
  c.mach = {0, 1};
  c.values = {0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_NEAR(AeroTable3("XY", c).Interpolate(0.25, 0.5, 0.9), 0.125, 4 * 2.2e-16);
}

TEST(AeroTableTest, ClampsAtTheEdgesAndTalliesIt) {
  const AeroTable3 cn("CN", testing::SampleCn());
  ClampLog log;
  // α = 200° → 180° (CN = 0); Mach 2.5 → 1.96; α = −5° → 0°.
  EXPECT_NEAR(cn.Interpolate(0.0, 200 * kDeg, 0.9, &log), 0.0, kInterpRoundoff);
  EXPECT_NEAR(cn.Interpolate(0.0, 90 * kDeg, 2.5, &log), 20.8, kInterpRoundoff);
  EXPECT_NEAR(cn.Interpolate(0.0, 95 * kDeg, 3.0, &log), 20.5, kInterpRoundoff);
  EXPECT_NEAR(cn.Interpolate(0.0, -5 * kDeg, 0.9, &log), 0.0, kInterpRoundoff);
  ASSERT_EQ(log.records().size(), 2u);
  const ClampRecord& alpha = log.records()[0];
  EXPECT_EQ(alpha.table, "CN");
  EXPECT_EQ(alpha.axis, "alpha");
  EXPECT_EQ(alpha.count_above, 1);
  EXPECT_EQ(alpha.count_below, 1);
  EXPECT_DOUBLE_EQ(alpha.highest, 200 * kDeg);
  EXPECT_DOUBLE_EQ(alpha.lowest, -5 * kDeg);
  const ClampRecord& mach = log.records()[1];
  EXPECT_EQ(mach.axis, "mach");
  EXPECT_EQ(mach.count_above, 2);
  EXPECT_DOUBLE_EQ(mach.highest, 3.0);
  EXPECT_NE(log.Summary().find("CN mach"), std::string::npos) << log.Summary();
  // Inside the range nothing is recorded.
  ClampLog quiet;
  cn.Interpolate(0.0, 45 * kDeg, 1.0, &quiet);
  EXPECT_TRUE(quiet.empty());
}

TEST(AeroTableTest, AxisValidationNamesTableIndexAndValue) {
  Table3 t = testing::SampleCn();
  t.alpha[2] = t.alpha[1];  // node 3 equal to node 2
  try {
    AeroTable3 bad("CN", t);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("CN"), std::string::npos) << m;
    EXPECT_NE(m.find("alpha"), std::string::npos) << m;
    EXPECT_NE(m.find("node 3"), std::string::npos) << m;
    EXPECT_NE(m.find("0.5235987756"), std::string::npos) << m;
  }
  Table3 one = testing::SampleCn();
  one.mach = {0.0};
  EXPECT_THROW(AeroTable3("CN", one), InputError);
  Table3 short_values = testing::SampleCn();
  short_values.values.pop_back();
  EXPECT_THROW(AeroTable3("CN", short_values), InputError);
  Table2 p = testing::SampleCap();
  p.alpha[6] = 100 * kDeg;  // 180 → 100 after 170
  EXPECT_THROW(AeroTable2("CAP", p), InputError);
}

TEST(AeroTableTest, NanLookupNamesTheTable) {
  const AeroTable3 cn("CN", testing::SampleCn());
  try {
    cn.Interpolate(0.0, std::nan(""), 0.5);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("CN"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos);
  }
  const AeroTable2 cap("CAP", testing::SampleCap());
  EXPECT_THROW(cap.Interpolate(std::nan(""), 0.1), RunError);
}

TEST(AeroTableTest, DeceleratorBilinearByHand) {
  const AeroTable2 cap("CAP", testing::SampleCap());
  const AeroTable2 cnp("CNP", testing::SampleCnp());
  // α = 25°: CAP 0.5 + (0.3 − 0.5)·15/30 = 0.4; CNP 0.05 + 0.27·0.5 = 0.185.
  EXPECT_NEAR(cap.Interpolate(0.47, 25 * kDeg), 0.4, kInterpRoundoff);
  EXPECT_NEAR(cnp.Interpolate(3.0, 25 * kDeg), 0.185, kInterpRoundoff);
  EXPECT_NEAR(cnp.Interpolate(0.0, 90 * kDeg), 1.0, kInterpRoundoff);
  // Mach dependence with a table that has it: C(M, α) = M + 10α on the sample axes.
  Table2 t = testing::SampleCap();
  for (std::size_t j = 0; j < t.alpha.size(); ++j)
    for (std::size_t i = 0; i < t.mach.size(); ++i) t.values[j * 2 + i] = t.mach[i] + 10 * t.alpha[j];
  EXPECT_NEAR(AeroTable2("LIN", t).Interpolate(2.5, 0.3), 2.5 + 3.0, kInterpRoundoff);
}

template <typename T>
T CnAt(const AeroTable3& cn, const T& alpha, const T& mach) {
  return cn.Interpolate(T(0.1), alpha, mach);
}

TEST(AeroTableTest, JetDerivativeIsTheSegmentSlope) {
  using Jet = ceres::Jet<double, 2>;
  const AeroTable3 cn("CN", testing::SampleCn());
  const double a = 70 * kDeg, m = 0.75;
  const Jet c = CnAt(cn, Jet(a, 0), Jet(m, 1));
  // Exact slopes inside the cell α ∈ [60°, 80°], M ∈ [0.6, 0.9]:
  // dC/dM = (C(0.9) − C(0.6))/0.3 with C(0.9) = (14.2 + 17.4)/2, C(0.6) = (9.6 + 10.8)/2;
  // dC/dα = ½[(10.8 − 9.6) + (17.4 − 14.2)]/20°.
  const double dcdm = ((14.2 + 17.4) / 2 - (9.6 + 10.8) / 2) / 0.3;
  const double dcda = 0.5 * ((10.8 - 9.6) + (17.4 - 14.2)) / (20 * kDeg);
  constexpr double kSlopeRoundoff = 1e-12;  // exact arithmetic on 3-digit data, O(100) slopes
  EXPECT_NEAR(c.v[1], dcdm, kSlopeRoundoff);
  EXPECT_NEAR(c.v[0], dcda, kSlopeRoundoff);
  // Central differences agree (the function is bilinear in the cell: no truncation error
  // for the first derivative, so only rounding, ~ε·C/h).
  const double h = 1e-5;
  const double fd_m = (CnAt(cn, a, m + h) - CnAt(cn, a, m - h)) / (2 * h);
  const double fd_a = (CnAt(cn, a + h, m) - CnAt(cn, a - h, m)) / (2 * h);
  constexpr double kCentralDiff = 1e-8;  // ε·20/1e-5 ≈ 4e-10, with margin
  EXPECT_NEAR(c.v[1], fd_m, kCentralDiff);
  EXPECT_NEAR(c.v[0], fd_a, kCentralDiff);
  EXPECT_GT(std::abs(c.v[0]), 1.0);  // not trivially zero
  // Clamped: zero derivative along the clamped axis.
  const Jet clamped = CnAt(cn, Jet(a, 0), Jet(2.5, 1));
  EXPECT_EQ(clamped.v[1], 0.0);
}

// A lookup located on another table with the same axes (as the loads share CA's and CAP's
// positions) is the separate lookup bit for bit and logs the same clamps in the same order.
TEST(AeroTableTest, SharedLocationIsTheSeparateLookup) {
  const AeroTable3 cn("CN", testing::SampleCn());
  const AeroTable3 clm("CLM", testing::SampleClm());
  ASSERT_TRUE(clm.SameAxesAs(cn));
  const Table2 shifted = [] {
    Table2 t = testing::SampleCap();
    t.alpha.back() += 0.1;
    return t;
  }();
  EXPECT_FALSE(AeroTable2("CAP", testing::SampleCap()).SameAxesAs(AeroTable2("X", shifted)));
  using Jet = ceres::Jet<double, 2>;
  // Inside, and outside on the alpha (below) and Mach (above) axes.
  for (const double alpha : {70 * kDeg, -10 * kDeg}) {
    for (const double mach : {0.75, 2.5}) {
      ClampLog separate, shared;
      const double c_separate = cn.Interpolate(0.1, alpha, mach, &separate) +
                                clm.Interpolate(0.1, alpha, mach, &separate);
      const AeroPoint3<double> at = cn.Locate(0.1, alpha, mach, &shared);
      const double c_shared =
          cn.InterpolateAt(at) + clm.InterpolateShared(at, 0.1, alpha, mach, &shared);
      EXPECT_EQ(c_shared, c_separate);
      ASSERT_EQ(shared.records().size(), separate.records().size());
      for (std::size_t r = 0; r < shared.records().size(); ++r) {
        EXPECT_EQ(shared.records()[r].table, separate.records()[r].table);
        EXPECT_EQ(shared.records()[r].axis, separate.records()[r].axis);
      }
      const Jet a(alpha, 0), m(mach, 1), roll(0.1);
      const Jet j_separate = clm.Interpolate(roll, a, m);
      const Jet j_shared = clm.InterpolateShared(cn.Locate(roll, a, m, nullptr), roll, a, m,
                                                 nullptr);
      EXPECT_EQ(j_shared.a, j_separate.a);
      EXPECT_EQ(j_shared.v[0], j_separate.v[0]);
      EXPECT_EQ(j_shared.v[1], j_separate.v[1]);
    }
  }
  const AeroTable2 cap("CAP", testing::SampleCap());
  const AeroTable2 cnp("CNP", testing::SampleCnp());
  ASSERT_TRUE(cnp.SameAxesAs(cap));
  ClampLog separate, shared;
  const double c_separate = cnp.Interpolate(3.0, -5 * kDeg, &separate);
  const double c_shared =
      cnp.InterpolateShared(cap.Locate(3.0, -5 * kDeg, nullptr), 3.0, -5 * kDeg, &shared);
  EXPECT_EQ(c_shared, c_separate);
  ASSERT_EQ(shared.records().size(), 1u);
  EXPECT_EQ(shared.records()[0].table, "CNP");
  EXPECT_EQ(separate.records()[0].axis, shared.records()[0].axis);
}

}  // namespace
}  // namespace drogue::core
