#include "core/models/tether_spring.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/models/added_mass.h"
#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::BuildCompositeSpringTable;
using drogue::core::models::CalcDeceleratorMassProperties;
using drogue::core::models::CalcLinearTetherLoad;
using drogue::core::models::CalcQuasilinearTetherLoad;
using drogue::core::models::CompositeKnots;
using drogue::core::models::CompositeSpringTable;
using drogue::core::models::DeceleratorMassModel;
using drogue::core::models::DeceleratorMassParams;
using drogue::core::models::DeceleratorMassProperties;
using drogue::core::models::InputError;
using drogue::core::models::LinearTetherParams;
using drogue::core::models::MakeDeceleratorMassModel;
using drogue::core::models::QuasilinearTetherParams;
using drogue::core::models::ReportedStiffness;
using drogue::core::models::RunError;
using drogue::core::models::TableOverrun;
using drogue::core::models::TetherLoad;
using drogue::core::models::ValidateLinearTetherParams;
using drogue::core::models::ValidateQuasilinearTetherParams;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

constexpr double kFt = units::kMetrePerFoot;
constexpr double kFt2 = kFt * kFt;
constexpr double kLbf = units::kNewtonPerPoundForce;
constexpr double kSlug = units::kKilogramPerSlug;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The sample's arrays (seed lines 3878–3884) and ee) card: NS = 56, NT = 3, LS = 100 ft,
// LTO = 6.5 ft.
QuasilinearTetherParams SampleParams() {
  QuasilinearTetherParams p;
  for (double ps : {0.0, 1000.0, 2000.0, 4000.0, 6000.0, 10000.0, 12000.0, 12900.0}) {
    p.line_load.push_back(ps * kLbf);
  }
  p.line_strain = {0.0, 0.023, 0.056, 0.089, 0.109, 0.137, 0.160, 0.180};
  for (double pt : {0.0, 20000.0, 35000.0, 60000.0, 80000.0, 120000.0, 160000.0, 200000.0}) {
    p.tether_load.push_back(pt * kLbf);
  }
  p.tether_strain = {0.0, 0.025, 0.050, 0.075, 0.090, 0.110, 0.120, 0.137};
  p.suspension_line_count = 56;
  p.tether_line_count = 3;
  p.line_length = 100.0 * kFt;
  p.tether_rest_length = 6.5 * kFt;
  p.damping_ratio = 0.06;
  return p;
}

// CSIGP for a drag area SP [ft²], by the report's geometry: DS = √(4SP/π), DSP = 0.638·DS,
// LSCL = √(LS² − DSP²/4), CSIGP = LSCL/LS.
double HandCsigp(double sp_ft2) {
  const double ds = std::sqrt(4.0 * sp_ft2 / units::kPi);
  const double dsp = 0.638 * ds;
  return std::sqrt(100.0 * 100.0 - 0.25 * dsp * dsp) / 100.0;
}

// Printed rows (seed lines 4212–4265): SP, LT, TENS, TPD, KS, MPAL. SP at 0.42 from the
// printed SPD (the printed "1147.66" is an OCR misread, see parachute_inflation_test).
struct Row {
  double t, sp, lt, tens, tpd, ks;
};
constexpr Row kRows[] = {
    {0.42, 8.0 + 5427.9 * 0.21, 12.471, 113529, 116745, 19014},
    {0.43, 1202.78, 12.803, 124111, 127302, 19692},
    {0.44, 1259.00, 13.116, 134125, 137143, 20272},
    {0.45, 1316.51, 13.401, 143220, 145961, 20752},
    {0.46, 1375.31, 13.651, 151200, 153608, 21143},
    {0.47, 1435.41, 13.865, 158017, 160081, 21456},
};

// LT is printed to 0.001 ft: DLT is uncertain by kLtHalfUnit, which moves TENS by the
// segment slope (at most ≈ 32,000 lbf/ft on the segments these rows use) and KS = TENS/DLT
// by |slope − KS|/DLT·δ ≤ 2,200 lbf/ft²·δ. TENS and KS are printed to 1 lbf (lbf/ft).
constexpr double kLtHalfUnit = 0.0005;            // [ft]
constexpr double kTensTolerance = 0.5 + 32000.0 * kLtHalfUnit;  // [lbf]
constexpr double kKsTolerance = 0.5 + 2200.0 * kLtHalfUnit;     // [lbf/ft]

TEST(TetherSpringTest, SampleTensionAndStiffnessMatchPrintedRows) {
  const QuasilinearTetherParams p = SampleParams();
  ValidateQuasilinearTetherParams(p);
  for (const Row& r : kRows) {
    const double csigp = HandCsigp(r.sp);
    const TetherLoad<double> load =
        CalcQuasilinearTetherLoad(p, csigp, r.lt * kFt, 0.0, 30.0 * kSlug);
    ASSERT_TRUE(load.taut);
    EXPECT_NEAR(load.tension / kLbf, r.tens, kTensTolerance) << "T = " << r.t;
    EXPECT_NEAR(load.stiffness / (kLbf / kFt), r.ks, kKsTolerance) << "T = " << r.t;
    EXPECT_FALSE(load.beyond_table);
  }
}

TEST(TetherSpringTest, SampleCompositeTableByHand) {
  // At CSIGP = 0.99254 (T = 0.42): PX(3) = 2000·56·c, DLX(3) = 0.056·100·c + tether
  // deflection at PX(3) (segment 35,000–60,000 lbf of PT·3 = 105,000–180,000).
  const QuasilinearTetherParams p = SampleParams();
  const double c = HandCsigp(8.0 + 5427.9 * 0.21);
  const CompositeSpringTable<double> table = BuildCompositeSpringTable(p, c);
  const double px3 = 2000.0 * 56 * c;
  const double dlx3 = 0.056 * 100 * c + (0.050 + 0.025 * (px3 - 105000.0) / 75000.0) * 6.5;
  ASSERT_GE(table.load.size(), 4u);
  EXPECT_NEAR(table.load[2] / kLbf, px3, 1e-9 * px3);
  EXPECT_NEAR(table.deflection[2] / kFt, dlx3, 1e-12 * 100);
  // PSX(7) = 12000·56·c > PTX(8) = 600,000 lbf: the legacy table ends with a knot at
  // 600,000 lbf, after PSX(6), i.e. 7 knots.
  ASSERT_EQ(table.load.size(), 7u);
  EXPECT_NEAR(table.load.back() / kLbf, 600000.0, 1e-9 * 600000.0);
}

TEST(TetherSpringTest, SampleDampingNeedsCcritOf006WithMpl) {
  // DAMP = TPD − TENS is printed; LTD is not, so take it from the degree-5 interpolant of
  // the six printed LT values, at the interior rows where that derivative is best (its error
  // from LT's rounding and truncation is ≲ 0.3 %, seen as the spread of the ratio below).
  // MPL = MP + MPAL with MPAL from the added-mass model at the printed density.
  const double ts[6] = {0.42, 0.43, 0.44, 0.45, 0.46, 0.47};
  double lt[6];
  for (int i = 0; i < 6; ++i) lt[i] = kRows[i].lt;
  auto lagrange_derivative = [&](double x) {
    double s = 0;
    for (int j = 0; j < 6; ++j) {
      double d = 0;
      for (int k = 0; k < 6; ++k) {
        if (k == j) continue;
        double prod = 1.0 / (ts[j] - ts[k]);
        for (int l = 0; l < 6; ++l) {
          if (l != j && l != k) prod *= (x - ts[l]) / (ts[j] - ts[l]);
        }
        d += prod;
      }
      s += lt[j] * d;
    }
    return s;
  };
  DeceleratorMassParams mp;
  mp.amax1 = 660.0 * kSlug; mp.amax2 = 16.5 * kSlug; mp.dsx1 = 150.0 * kFt; mp.dsx2 = 43.0 * kFt;
  mp.amay1 = 720.0 * kSlug; mp.amay2 = 11.5 * kSlug; mp.dsy1 = 210.0 * kFt; mp.dsy2 = 52.0 * kFt;
  mp.canopy_mass = 219.0 / 32.17 * kSlug; mp.line_mass = 651.0 / 32.17 * kSlug;
  mp.line_length = 100.0 * kFt; mp.nominal_diameter = 54.0 * kFt;
  const DeceleratorMassModel mass = MakeDeceleratorMassModel(mp);
  const double dypr[6] = {196.37, 196.16, 195.93, 195.69, 195.44, 195.18};
  const double v[6] = {545.28, 544.94, 544.58, 544.20, 543.80, 543.39};
  const QuasilinearTetherParams p = SampleParams();
  // 1 % covers the LTD estimate (≤ 0.3 %) and the printed damping's rounding (1 lbf in 2400).
  constexpr double kDampRelTolerance = 0.01;
  for (int i = 2; i <= 4; ++i) {
    const Row& r = kRows[i];
    const double ltd = lagrange_derivative(r.t) * kFt;
    const double rho = 2.0 * dypr[i] / (v[i] * v[i]) * kSlug / (kFt * kFt * kFt);
    const DeceleratorMassProperties<double> props =
        CalcDeceleratorMassProperties(mass, r.sp * kFt2, 0.0, rho, 0.0);
    const TetherLoad<double> load = CalcQuasilinearTetherLoad(p, props.csigp, r.lt * kFt, ltd, props.mpl);
    const double printed_damp = r.tpd - r.tens;
    EXPECT_NEAR(load.damping / kLbf / printed_damp, 1.0, kDampRelTolerance) << "T = " << r.t;
    // The printed header shows CCRIT = .000, but with a zero ratio there is no damping at all.
    QuasilinearTetherParams undamped = p;
    undamped.damping_ratio = 0.0;
    EXPECT_EQ(CalcQuasilinearTetherLoad(undamped, props.csigp, r.lt * kFt, ltd, props.mpl).damping, 0.0);
  }
}

// ---------------------------------------------------------------------------------------
// Hand-built springs. Lines: 1 line, 100 N at strain 0.1, LS = 10 m → 100 N/m; tether:
// 1 line, PT/EPT as given, LTO = 5 m. CSIGP = 1.
QuasilinearTetherParams HandParams() {
  QuasilinearTetherParams p;
  p.line_load = {0.0, 100.0};
  p.line_strain = {0.0, 0.1};
  p.tether_load = {0.0, 200.0};
  p.tether_strain = {0.0, 0.1};  // 200 N at 0.5 m → 400 N/m
  p.suspension_line_count = 1;
  p.tether_line_count = 1;
  p.line_length = 10.0;
  p.tether_rest_length = 5.0;
  p.damping_ratio = 0.06;
  return p;
}

constexpr double kHandTolerance = 64 * kEps * 1000;

TEST(TetherSpringTest, LinearSeriesSpringsByHand) {
  // 100 N/m and 400 N/m in series: 80 N/m. DLT = 0.5 m → 40 N; KS = 80 N/m;
  // CS = 2·0.06·√(80·2) = 1.51789…, DAMP = CS·LTD.
  const QuasilinearTetherParams p = HandParams();
  const TetherLoad<double> load = CalcQuasilinearTetherLoad(p, 1.0, 5.5, 2.0, 2.0);
  EXPECT_NEAR(load.tension, 40.0, kHandTolerance);
  EXPECT_NEAR(load.stiffness, 80.0, kHandTolerance);
  EXPECT_NEAR(load.damping_coefficient, 0.12 * std::sqrt(160.0), kHandTolerance);
  EXPECT_NEAR(load.damping, 2.0 * 0.12 * std::sqrt(160.0), kHandTolerance);
  EXPECT_NEAR(load.total, 40.0 + 0.24 * std::sqrt(160.0), kHandTolerance);
  // The cone projects the lines: at CSIGP = 0.5, PSX = 50 N at DELSX = 0.5 m (still 100 N/m)
  // and the table ends at 50 N: DLX = 0.5 + 50/400 = 0.625 m. DLT = 0.5 m → 40 N.
  const CompositeSpringTable<double> half = BuildCompositeSpringTable(p, 0.5);
  EXPECT_NEAR(half.deflection.back(), 0.625, kHandTolerance);
  EXPECT_NEAR(half.load.back(), 50.0, kHandTolerance);
}

TEST(TetherSpringTest, UnionKnotsKeepTheTethersKink) {
  // Tether 0–50 N over 0–0.25 m (200 N/m), then 50–200 N over 0.25–0.5 m (600 N/m). Legacy
  // knots (PSX 0, 100 N only): tether deflection at 100 N = 0.25 + 50/600 = 0.3333 m →
  // DLX = 1.3333 m, so DLT = 0.75 m gives 100·0.75/1.3333 = 56.25 N. Union knots add 50 N
  // at DLX = 0.5 + 0.25 = 0.75 m: exactly 50 N.
  QuasilinearTetherParams p = HandParams();
  p.tether_load = {0.0, 50.0, 200.0};
  p.tether_strain = {0.0, 0.05, 0.1};
  const TetherLoad<double> legacy = CalcQuasilinearTetherLoad(p, 1.0, 5.75, 0.0, 1.0);
  EXPECT_NEAR(legacy.tension, 56.25, kHandTolerance);
  p.knots = CompositeKnots::kUnion;
  const TetherLoad<double> exact = CalcQuasilinearTetherLoad(p, 1.0, 5.75, 0.0, 1.0);
  EXPECT_NEAR(exact.tension, 50.0, kHandTolerance);
}

TEST(TetherSpringTest, OverrunIsAnErrorOrAFlaggedExtrapolation) {
  // Lines to 300 N (100 N at 1 m, 300 N at 2 m), tether to 200 N at 0.5 m: the table ends
  // at 200 N with line deflection 1.5 m → knots (0,0), (1.25 m, 100 N), (2.0 m, 200 N).
  QuasilinearTetherParams p = HandParams();
  p.line_load = {0.0, 100.0, 300.0};
  p.line_strain = {0.0, 0.1, 0.2};
  try {
    CalcQuasilinearTetherLoad(p, 1.0, 7.5, 0.0, 1.0);  // DLT = 2.5 m > 2.0 m
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("DLT"), std::string::npos) << e.what();
  }
  p.overrun = TableOverrun::kExtrapolate;
  const TetherLoad<double> load = CalcQuasilinearTetherLoad(p, 1.0, 7.5, 0.0, 1.0);
  EXPECT_TRUE(load.beyond_table);
  EXPECT_NEAR(load.tension, 200.0 + 100.0 / 0.75 * 0.5, kHandTolerance);
}

TEST(TetherSpringTest, SlackTetherCarriesNothingAndKsIsHeldForOutput) {
  const QuasilinearTetherParams p = HandParams();
  const TetherLoad<double> taut = CalcQuasilinearTetherLoad(p, 1.0, 5.5, 0.0, 1.0);
  const TetherLoad<double> slack = CalcQuasilinearTetherLoad(p, 1.0, 5.0, -3.0, 1.0);
  EXPECT_FALSE(slack.taut);
  EXPECT_EQ(slack.tension, 0.0);
  EXPECT_EQ(slack.damping, 0.0);
  EXPECT_EQ(slack.total, 0.0);
  const double reported = ReportedStiffness(taut, 0.0);
  EXPECT_EQ(ReportedStiffness(slack, reported), reported);
}

TEST(TetherSpringTest, CompressionIsLegacyByDefaultAndCanBeClamped) {
  QuasilinearTetherParams p = HandParams();
  // DLT = 0.01 m: TENS = 0.8 N; LTD = −10 m/s: DAMP = −0.12·√80·10 ≈ −10.7 N.
  EXPECT_LT(CalcQuasilinearTetherLoad(p, 1.0, 5.01, -10.0, 1.0).total, 0.0);
  p.allow_compression = false;
  EXPECT_EQ(CalcQuasilinearTetherLoad(p, 1.0, 5.01, -10.0, 1.0).total, 0.0);
}

TEST(TetherSpringTest, MalformedInputNamesTheFieldAndValue) {
  QuasilinearTetherParams p = SampleParams();
  p.line_strain[2] = 0.02;  // below EPL(2) = 0.023
  try {
    ValidateQuasilinearTetherParams(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("EPL(3)"), std::string::npos) << what;
    EXPECT_NE(what.find("0.02"), std::string::npos) << what;
  }
  QuasilinearTetherParams q = SampleParams();
  q.tether_load[0] = 5.0;
  EXPECT_THROW(ValidateQuasilinearTetherParams(q), InputError);
  QuasilinearTetherParams r = SampleParams();
  r.tether_line_count = 0;
  EXPECT_THROW(ValidateQuasilinearTetherParams(r), InputError);
  EXPECT_THROW(CalcQuasilinearTetherLoad(SampleParams(), 1.2, 4.0, 0.0, 1.0), RunError);
  EXPECT_THROW(CalcQuasilinearTetherLoad(SampleParams(), 0.99, 4.0, 0.0, -1.0), RunError);
}

TEST(TetherSpringTest, ConstantStiffnessLawByHand) {
  LinearTetherParams p;
  p.stiffness = 1000.0;
  p.damping = 10.0;
  p.rest_length = 2.0;
  ValidateLinearTetherParams(p);
  const TetherLoad<double> load = CalcLinearTetherLoad(p, 2.5, -1.0);
  EXPECT_NEAR(load.tension, 500.0, kHandTolerance);
  EXPECT_NEAR(load.damping, -10.0, kHandTolerance);
  EXPECT_NEAR(load.total, 490.0, kHandTolerance);
  EXPECT_FALSE(CalcLinearTetherLoad(p, 1.9, 5.0).taut);
  EXPECT_EQ(CalcLinearTetherLoad(p, 1.9, 5.0).total, 0.0);
  p.rest_length = 0.0;
  EXPECT_THROW(ValidateLinearTetherParams(p), InputError);
}

// ---------------------------------------------------------------------------------------
// Jets: ∂TPD/∂LT, ∂TPD/∂LTD and ∂TPD/∂CSIGP against central differences (and not zero).
using Jet3 = ceres::Jet<double, 3>;

TEST(TetherSpringTest, JetDerivativesMatchCentralDifferences) {
  const QuasilinearTetherParams p = SampleParams();
  const double c = HandCsigp(1300.0), lt = 13.2 * kFt, ltd = 8.0, mpl = 34.0 * kSlug;
  const TetherLoad<Jet3> j = CalcQuasilinearTetherLoad(p, Jet3(c, 2), Jet3(lt, 0), Jet3(ltd, 1), Jet3(mpl));
  auto total = [&](double cc, double l, double ld) {
    return CalcQuasilinearTetherLoad(p, cc, l, ld, mpl).total;
  };
  // Within one table segment TPD is smooth in (LT, LTD, CSIGP); with h relative 1e-7 the
  // central difference's truncation error (≈ h²·f''') and rounding (≈ ε·TPD/h) are both
  // below 1e-6 of the derivative.
  const double hl = 1e-7 * lt, hd = 1e-7 * ltd, hc = 1e-7 * c;
  const double d_lt = (total(c, lt + hl, ltd) - total(c, lt - hl, ltd)) / (2 * hl);
  const double d_ltd = (total(c, lt, ltd + hd) - total(c, lt, ltd - hd)) / (2 * hd);
  const double d_c = (total(c + hc, lt, ltd) - total(c - hc, lt, ltd)) / (2 * hc);
  EXPECT_NEAR(j.total.a, total(c, lt, ltd), 4 * kEps * j.total.a);
  EXPECT_NEAR(j.total.v[0], d_lt, 1e-6 * std::abs(d_lt));
  EXPECT_NEAR(j.total.v[1], d_ltd, 1e-6 * std::abs(d_ltd));
  EXPECT_NEAR(j.total.v[2], d_c, 1e-5 * std::abs(d_c));
  EXPECT_GT(std::abs(j.total.v[0]), 0.0);
  EXPECT_GT(std::abs(j.total.v[2]), 0.0);
  // The linear law too.
  LinearTetherParams lp;
  lp.stiffness = 1000.0;
  lp.damping = 10.0;
  lp.rest_length = 2.0;
  const TetherLoad<Jet3> lj = CalcLinearTetherLoad(lp, Jet3(2.5, 0), Jet3(-1.0, 1));
  EXPECT_EQ(lj.total.v[0], 1000.0);
  EXPECT_EQ(lj.total.v[1], 10.0);
}

}  // namespace
}  // namespace drogue::core
