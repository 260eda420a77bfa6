#include "core/models/added_mass.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::CalcDeceleratorMassProperties;
using drogue::core::models::DeceleratorMassModel;
using drogue::core::models::DeceleratorMassParams;
using drogue::core::models::DeceleratorMassProperties;
using drogue::core::models::InputError;
using drogue::core::models::MakeDeceleratorMassModel;
using drogue::core::models::RunError;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

constexpr double kFt = units::kMetrePerFoot;
constexpr double kFt2 = kFt * kFt;
constexpr double kSlug = units::kKilogramPerSlug;
constexpr double kLbf = units::kNewtonPerPoundForce;
constexpr double kSlugFt2 = kSlug * kFt2;
constexpr double kSlugPerFt3 = kSlug / (kFt * kFt * kFt);
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The sample problem's input (seed lines 3872–3876): AMAX1/2 = 660/16.5 slug over
// DSX1/2 = 150/43 ft, AMAY1/2 = 720/11.5 slug over DSY1/2 = 210/52 ft, LS = 100 ft,
// DP = 54 ft, WTC = 219 lb, WTL = 651 lb, masses = weight/32.17 (the listing's WTCM, WTLM).
DeceleratorMassParams SampleParams() {
  DeceleratorMassParams p;
  p.added_mass = true;
  p.amax1 = 660.0 * kSlug;
  p.amax2 = 16.5 * kSlug;
  p.dsx1 = 150.0 * kFt;
  p.dsx2 = 43.0 * kFt;
  p.amay1 = 720.0 * kSlug;
  p.amay2 = 11.5 * kSlug;
  p.dsy1 = 210.0 * kFt;
  p.dsy2 = 52.0 * kFt;
  p.canopy_mass = 219.0 / 32.17 * kSlug;
  p.line_mass = 651.0 / 32.17 * kSlug;
  p.line_length = 100.0 * kFt;
  p.nominal_diameter = 54.0 * kFt;
  return p;
}

TEST(AddedMassTest, FitExponentsAreUnitFreeAndCoefficientsConvert) {
  const DeceleratorMassModel m = MakeDeceleratorMassModel(SampleParams());
  // Hand: AX = log(660/16.5)/log(150/43), BX = 660/150^AX (English), same for Y.
  const double ax = std::log(660.0 / 16.5) / std::log(150.0 / 43.0);
  const double ay = std::log(720.0 / 11.5) / std::log(210.0 / 52.0);
  // The ratio of SI values differs from the English ratio by rounding only.
  constexpr double kRatioTolerance = 64 * kEps;
  EXPECT_NEAR(m.ax, ax, kRatioTolerance);
  EXPECT_NEAR(m.ay, ay, kRatioTolerance);
  const double bx_english = 660.0 / std::pow(150.0, ax);  // slug/ft^AX
  const double by_english = 720.0 / std::pow(210.0, ay);
  EXPECT_NEAR(m.bx / (kSlug / std::pow(kFt, ax)) / bx_english, 1.0, 1e-12);
  EXPECT_NEAR(m.by / (kSlug / std::pow(kFt, ay)) / by_english, 1.0, 1e-12);
}

TEST(AddedMassTest, ConfluenceDistanceMatchesPrintedAp) {
  // Printed AP = 63.819 ft (F10.3, half unit 0.0005 ft).
  const DeceleratorMassModel m = MakeDeceleratorMassModel(SampleParams());
  EXPECT_NEAR(m.confluence_distance / kFt, 63.819, 0.0005);
  EXPECT_NEAR(m.real_mass / kSlug, 870.0 / 32.17, 1e-12);
}

// Printed sample rows (seed lines 4212–4265). ρ is taken from the printed forebody dynamic
// pressure, ρ = 2·DYPR/V², which is the density the program used (SUBR computes RHO once at
// the forebody altitude Z for both bodies). XPBD = VP·cos α_p from the printed XPD, ZPD, ALPPE.
struct Row {
  double t, sp, spd, dypr, v, xpd, zpd, alppe_deg;
  double mpal, mpas, dmd, qmaxpb, ixpb, iypb;
};
// At T = 0.42 the printed SP "1147.66" is an OCR misread (see parachute_inflation_test): SP is
// taken as SPRL + SPD·t/2 = 8 + 5427.9·0.21 from the printed SPD.
constexpr Row kRows[] = {
    {0.42, 8.0 + 5427.9 * 0.21, 5427.9, 196.37, 545.28, 41.38, -487.00, 0.469,
     6.5, 2.6, 45.21, 22097.3, 1768.5, 37907.0},
    {0.43, 1202.78, 5557.1, 196.16, 544.94, 41.31, -486.56, 0.469,
     6.9, 2.8, 47.34, 23116.0, 1853.1, 38360.0},
    {0.44, 1259.00, 5686.4, 195.93, 544.58, 41.34, -487.37, 0.469,
     7.4, 2.9, 49.51, 24217.8, 1939.7, 38832.1},
    {0.45, 1316.51, 5815.6, 195.69, 544.20, 41.44, -488.93, 0.471,
     7.9, 3.1, 51.74, 25386.3, 2028.3, 39323.8},
    {0.46, 1375.31, 5944.8, 195.44, 543.80, 41.55, -490.78, 0.473,
     8.5, 3.4, 54.01, 26601.1, 2118.9, 39835.8},
    {0.47, 1435.41, 6074.1, 195.18, 543.39, 41.65, -492.51, 0.474,
     9.0, 3.6, 56.33, 27841.4, 2211.8, 40368.4},
};

// Tolerances: half a unit of each printed value's last digit, plus what the rounding of the
// inputs (SP ±0.005 ft², SPD ±0.05 ft²/s, DYPR ±0.005 psf, V ±0.005 ft/s → ρ ±4.4e-5
// relative) propagates: MPAL ±3e-4 slug, DMD ±0.003 slug/s (relative 6e-5), IXPB ±0.01,
// IYPB ±0.3 slug ft² (dominated by MPAS·arm², 3.6 slug × 1770 ft² × 4.4e-5), QMAXPB ±2 lbf
// (DMD's ±0.003 × XPBD ≈ 490 ft/s, plus VP ±0.007 ft/s × DMD).
constexpr double kMassTolerance = 0.05 + 3e-4;    // [slug], printed to 0.1
constexpr double kDmdTolerance = 0.005 + 0.003;   // [slug/s], printed to 0.01
constexpr double kQmaxTolerance = 0.05 + 2.0;     // [lbf], printed to 0.1
constexpr double kIxpbTolerance = 0.05 + 0.01;    // [slug ft²], printed to 0.1
constexpr double kIypbTolerance = 0.05 + 0.3;     // [slug ft²], printed to 0.1

TEST(AddedMassTest, SampleRowsMatchPrintedMassProperties) {
  const DeceleratorMassModel m = MakeDeceleratorMassModel(SampleParams());
  for (const Row& r : kRows) {
    const double rho = 2.0 * r.dypr / (r.v * r.v) * kSlugPerFt3;
    const double xpbd = std::hypot(r.xpd, r.zpd) * std::cos(r.alppe_deg * units::kRadianPerDegree);
    const DeceleratorMassProperties<double> out =
        CalcDeceleratorMassProperties(m, r.sp * kFt2, r.spd * kFt2, rho, xpbd * kFt);
    EXPECT_NEAR(out.mpal / kSlug, r.mpal, kMassTolerance) << "T = " << r.t;
    EXPECT_NEAR(out.mpas / kSlug, r.mpas, kMassTolerance) << "T = " << r.t;
    EXPECT_NEAR(out.dmd / kSlug, r.dmd, kDmdTolerance) << "T = " << r.t;
    EXPECT_NEAR(out.qmaxpb / kLbf, r.qmaxpb, kQmaxTolerance) << "T = " << r.t;
    EXPECT_NEAR(out.iypb / kSlugFt2, r.iypb, kIypbTolerance) << "T = " << r.t;
    // IXPB at T = 0.47 is printed 2211.8; every other row gives IXPB/SP = 1.54067 ± 0.00005
    // (IXPB is proportional to SP), so 1435.41 ft² needs 2211.5: an OCR misread (5 → 8).
    if (r.t != 0.47) {
      EXPECT_NEAR(out.ixpb / kSlugFt2, r.ixpb, kIxpbTolerance) << "T = " << r.t;
    } else {
      EXPECT_NEAR(out.ixpb / kSlugFt2, 2211.5, kIxpbTolerance);
    }
    EXPECT_NEAR(out.mpl, m.real_mass + out.mpal, 4 * kEps * out.mpl);
    EXPECT_NEAR(out.mps, m.real_mass + out.mpas, 4 * kEps * out.mps);
  }
}

TEST(AddedMassTest, PrintedIxpbAtT042ConfirmsSpOf114786) {
  // IXPB ∝ DSP² ∝ SP. The 0.43 row fixes the ratio (1853.1/1202.78); the printed
  // IXPB(0.42) = 1768.5 then needs SP = 1147.9 ± 0.05, not the printed 1147.66.
  const double ratio = 1853.1 / 1202.78;
  const double sp_from_ixpb = 1768.5 / ratio;
  const double tol = 0.05 / ratio + 1147.9 * (0.05 / 1853.1 + 0.005 / 1202.78);
  EXPECT_NEAR(sp_from_ixpb, 8.0 + 5427.9 * 0.21, tol);
  EXPECT_GT(std::abs(sp_from_ixpb - 1147.66), 2 * tol);
}

TEST(AddedMassTest, EmptyCanopyLimitByHand) {
  // SP = 0: DS = DSP = 0, LSCL = LS, CSIGP = 1, no added mass, and only the lines' rod term
  // and the two transfer terms remain: IYPB = WTLM·LS²·0.08333 + WTLM(AP − LS/2)² +
  // WTCM(LS − AP)², IXPB = 0.
  const DeceleratorMassModel m = MakeDeceleratorMassModel(SampleParams());
  const DeceleratorMassProperties<double> out = CalcDeceleratorMassProperties(m, 0.0, 0.0, 1.0, 100.0);
  const double ls = m.params.line_length, ap = m.confluence_distance;
  const double wtlm = m.params.line_mass, wtcm = m.params.canopy_mass;
  const double iypb = wtlm * 0.08333 * ls * ls + wtlm * (ap - 0.5 * ls) * (ap - 0.5 * ls) +
                      wtcm * (ls - ap) * (ls - ap);
  EXPECT_EQ(out.ds, 0.0);
  EXPECT_EQ(out.csigp, 1.0);
  EXPECT_EQ(out.mpal, 0.0);
  EXPECT_EQ(out.dmd, 0.0);
  EXPECT_EQ(out.ixpb, 0.0);
  EXPECT_NEAR(out.iypb, iypb, 16 * kEps * iypb);
}

TEST(AddedMassTest, OpamZeroRemovesAddedMassAndMassFlux) {
  DeceleratorMassParams p = SampleParams();
  p.added_mass = false;
  const DeceleratorMassModel m = MakeDeceleratorMassModel(p);
  const DeceleratorMassProperties<double> out =
      CalcDeceleratorMassProperties(m, 1200.0 * kFt2, 5500.0 * kFt2, 0.68, 150.0);
  EXPECT_EQ(out.mpal, 0.0);
  EXPECT_EQ(out.mpas, 0.0);
  EXPECT_EQ(out.dmd, 0.0);
  EXPECT_EQ(out.qmaxpb, 0.0);
  EXPECT_EQ(out.mpl, m.real_mass);
  EXPECT_GT(out.iypb, 0.0);
}

TEST(AddedMassTest, MalformedInputNamesTheField) {
  DeceleratorMassParams p = SampleParams();
  p.dsx2 = p.dsx1;
  try {
    MakeDeceleratorMassModel(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("DSX"), std::string::npos) << e.what();
  }
  DeceleratorMassParams q = SampleParams();
  q.amay2 = -1.0;
  EXPECT_THROW(MakeDeceleratorMassModel(q), InputError);
  const DeceleratorMassModel m = MakeDeceleratorMassModel(SampleParams());
  EXPECT_THROW(CalcDeceleratorMassProperties(m, -1.0, 0.0, 1.0, 1.0), RunError);
}

// Jets: with SP as the variable and SPD = 1, dMPAL/dSP·SPD must equal DMD (an identity of
// the model, to rounding), and the Jet derivative of IYPB must match a central difference.
using Jet2 = ceres::Jet<double, 2>;

TEST(AddedMassTest, JetDerivativesMatchDmdAndCentralDifferences) {
  const DeceleratorMassModel m = MakeDeceleratorMassModel(SampleParams());
  const double sp = 1200.0 * kFt2, spd = 500.0 * kFt2, rho = 0.68, xpbdr = 150.0;
  const Jet2 spj(sp, 0), rhoj(rho, 1);
  const DeceleratorMassProperties<Jet2> out =
      CalcDeceleratorMassProperties(m, spj, Jet2(spd), rhoj, Jet2(xpbdr));
  EXPECT_NEAR(out.mpal.v[0] * spd, out.dmd.a, 64 * kEps * out.dmd.a);
  EXPECT_NEAR(out.mpal.v[1], out.mpal.a / rho, 16 * kEps * out.mpal.a / rho);  // linear in ρ
  // Central difference in SP, h = 1e-4 m² (relative 1e-6): truncation ≈ h²·|f'''| is far
  // below the rounding ε·IYPB/h ≈ 1e-8; allow 1e-6 relative.
  const double h = 1e-4;
  const double fd = (CalcDeceleratorMassProperties(m, sp + h, spd, rho, xpbdr).iypb -
                     CalcDeceleratorMassProperties(m, sp - h, spd, rho, xpbdr).iypb) / (2 * h);
  EXPECT_NEAR(out.iypb.v[0], fd, 1e-6 * std::abs(fd));
  EXPECT_GT(std::abs(out.iypb.v[0]), 0.0);
}

}  // namespace
}  // namespace drogue::core
