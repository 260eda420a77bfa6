#include "core/models/parachute_inflation.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::EvaluateInflation;
using drogue::core::models::InflationMode;
using drogue::core::models::InflationOutput;
using drogue::core::models::InflationParams;
using drogue::core::models::InflationPhase;
using drogue::core::models::InflationState;
using drogue::core::models::InflationStepControl;
using drogue::core::models::InputError;
using drogue::core::models::LatchInflationState;
using drogue::core::models::RunError;
using drogue::core::models::ValidateInflationParams;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

constexpr double kFt = units::kMetrePerFoot;
constexpr double kFt2 = kFt * kFt;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// ---------------------------------------------------------------------------------------
// The report's sample problem "54-FT. DROGUE DEPLOYMENT" (seed lines 3872–3876): T0 = 0,
// TR0..TR3 = 0, 13, 100, 100 s; SPR0..SPR3 = 8, 1879.1, 2290.203, 0 ft²; PCT01 = 0.1;
// POROS = 0.1. XPBDI printed 552.30 ft/s.
InflationParams SampleParams() {
  InflationParams p;
  p.mode = InflationMode::kAutomatic;
  p.start_time = 0.0;
  p.stage_offset = {0.0, 13.0, 100.0, 100.0};
  p.stage_area = {8.0 * kFt2, 1879.1 * kFt2, 2290.203 * kFt2, 0.0};
  p.overinflation = {0.1, 0.0, 0.0};
  p.porosity = 0.1;
  return p;
}

constexpr double kSampleXpbdiFtPerS = 552.30;

InflationState SampleState(const InflationParams& p) {
  InflationState s;
  LatchInflationState(p, 0.0, 0.01, kSampleXpbdiFtPerS * kFt, &s);  // T = T0 = TOTR0
  return s;
}

// The printed rows T = 0.42 … 0.47 (seed lines 4212–4265, line 7 of each block).
struct PrintedRow {
  double t, sp_ft2, spd_ft2_s;
};
constexpr PrintedRow kRows[] = {
    {0.43, 1202.78, 5557.1}, {0.44, 1259.00, 5686.4}, {0.45, 1316.51, 5815.6},
    {0.46, 1375.31, 5944.8}, {0.47, 1435.41, 6074.1},
};

// Tolerances. The fill time's reconstructed constant was fitted to the printed TFI = 0.53811
// and XPBDI = 552.30, each printed to half a unit of the last digit (5e-6 s, 0.005 ft/s);
// together they leave TFI uncertain by kTfiTolerance. SP and SPD are printed to 0.01 ft² and
// 0.1 ft²/s; on top of the half unit we allow the TFI uncertainty propagated through
// dSP/dTFI = −2ΔS·τ²/TFI³ and dSPD/dTFI = −4ΔS·τ/TFI³.
constexpr double kTfiTolerance = 1.5e-5;  // [s]
constexpr double kSpPrintHalfUnit = 0.005;   // [ft²]
constexpr double kSpdPrintHalfUnit = 0.05;   // [ft²/s]

TEST(ParachuteInflationTest, SampleFillTimeAndStageBookkeeping) {
  const InflationParams p = SampleParams();
  ValidateInflationParams(p);
  const InflationState s = SampleState(p);
  const InflationOutput<double> out = EvaluateInflation(p, s, 0.42, 488.74 * kFt);
  // Round trip of the constant's fit (its definition), printed TFI = .53811.
  EXPECT_NEAR(out.fill_time, 0.53811, kTfiTolerance);
  // Printed SPRU = 1879.10, SPRL = 8.00, TINT = .00000, XPBDI = 552.30.
  EXPECT_NEAR(out.upper_area / kFt2, 1879.10, 1e-9);
  EXPECT_NEAR(out.lower_area / kFt2, 8.00, 1e-9);
  EXPECT_EQ(out.stage_start_time, 0.0);
  EXPECT_NEAR(out.stage_start_velocity / kFt, 552.30, 1e-9);
  EXPECT_EQ(out.stage, 1);
  EXPECT_EQ(out.phase, InflationPhase::kGrowth);
  // XPBDR = XPBD while the area grows.
  EXPECT_DOUBLE_EQ(out.inflow_velocity, 488.74 * kFt);
}

TEST(ParachuteInflationTest, SampleAreaHistoryMatchesPrintedRows) {
  const InflationParams p = SampleParams();
  const InflationState s = SampleState(p);
  const double dspread = 1871.1;  // SPRU − SPRL [ft²]
  for (const PrintedRow& row : kRows) {
    const InflationOutput<double> out = EvaluateInflation(p, s, row.t, 500.0 * kFt);
    const double tfi = out.fill_time;
    const double tol_sp =
        kSpPrintHalfUnit + 2 * dspread * row.t * row.t / (tfi * tfi * tfi) * kTfiTolerance;
    const double tol_spd = kSpdPrintHalfUnit + 4 * dspread * row.t / (tfi * tfi * tfi) * kTfiTolerance;
    EXPECT_NEAR(out.area / kFt2, row.sp_ft2, tol_sp) << "T = " << row.t;
    EXPECT_NEAR(out.area_rate / kFt2, row.spd_ft2_s, tol_spd) << "T = " << row.t;
  }
}

TEST(ParachuteInflationTest, PrintedSpAtT042IsAnOcrMisreadOf114786) {
  // For quadratic growth from TINT = 0, SP − SPRL = SPD·t/2 exactly. The printed SPD at
  // T = 0.42 (5427.9) therefore gives SP = 8 + 5427.9·0.21 = 1147.86 ± 0.011, not the
  // printed "1147.66"; the printed IXPB = 1768.5 independently needs SP ≈ 1147.9 (see
  // added_mass_test). The model must agree with the SPD-derived value.
  const InflationParams p = SampleParams();
  const InflationState s = SampleState(p);
  const InflationOutput<double> out = EvaluateInflation(p, s, 0.42, 500.0 * kFt);
  const double sp_from_printed_spd = 8.0 + 5427.9 * 0.42 / 2.0;
  const double tol = kSpdPrintHalfUnit * 0.21 + kSpPrintHalfUnit +
                     2 * 1871.1 * 0.42 * 0.42 / std::pow(out.fill_time, 3) * kTfiTolerance;
  EXPECT_NEAR(out.area / kFt2, sp_from_printed_spd, tol);
  EXPECT_GT(std::abs(out.area / kFt2 - 1147.66), 0.15);
  EXPECT_NEAR(out.area_rate / kFt2, 5427.9, kSpdPrintHalfUnit + 0.3);
}

TEST(ParachuteInflationTest, SampleBeforeInflationAndAfterLastStage) {
  const InflationParams p = SampleParams();
  const InflationState s = SampleState(p);
  const InflationOutput<double> at0 = EvaluateInflation(p, s, 0.0, 552.3 * kFt);
  EXPECT_EQ(at0.stage, 0);
  EXPECT_EQ(at0.phase, InflationPhase::kBeforeInflation);
  EXPECT_DOUBLE_EQ(at0.area, 8.0 * kFt2);
  EXPECT_EQ(at0.area_rate, 0.0);
  // Stage 2 has no latched XPBDI until the simulation reaches TOTR1 = 13 s.
  EXPECT_THROW(EvaluateInflation(p, s, 13.5, 300.0 * kFt), RunError);
  InflationState s2 = s;
  LatchInflationState(p, 12.995, 0.01, 300.0 * kFt, &s2);
  ASSERT_TRUE(s2.latched[1]);
  // Past TR3 (the report requires TR3 > TTT) the last non-empty stage (2) continues.
  const InflationOutput<double> late = EvaluateInflation(p, s2, 150.0, 100.0 * kFt);
  EXPECT_EQ(late.stage, 2);
  EXPECT_EQ(late.phase, InflationPhase::kConstant);
  EXPECT_DOUBLE_EQ(late.area, 2290.203 * kFt2);
}

// ---------------------------------------------------------------------------------------
// A hand-built stage: SPR0 = 1, SPR1 = 101 m² (ΔS = 100), K = 1, POROS = 0.1, XPBDI = 1 m/s
// → TFI = 1·√100·0.1/1 = 1 s. TR0 = 0.5 s, PCT01 = 0.2 → TOIF = 0.1 s, TOI = 1.6 s,
// TOIR = 1.7 s, SPOI = 20 m², SPDINF = 2ΔS/TFI = 200 m²/s.
InflationParams HandParams() {
  InflationParams p;
  p.mode = InflationMode::kAutomatic;
  p.stage_offset = {0.5, 5.0, 5.0, 5.0};
  p.stage_area = {1.0, 101.0, 0.0, 0.0};
  p.overinflation = {0.2, 0.0, 0.0};
  p.porosity = 0.1;
  p.fill_time_constant = 1.0;
  return p;
}

InflationState HandState(const InflationParams& p) {
  InflationState s;
  LatchInflationState(p, 0.5, 0.01, 1.0, &s);
  return s;
}

// Exact arithmetic up to a few roundings of O(100) values.
constexpr double kHandTolerance = 64 * kEps * 100;

TEST(ParachuteInflationTest, HandStageWalksThroughEveryPhase) {
  const InflationParams p = HandParams();
  ValidateInflationParams(p);
  const InflationState s = HandState(p);
  const double v = 7.0;
  struct Expect {
    double t, sp, spd, xpbdr;
    InflationPhase phase;
  };
  const Expect cases[] = {
      {0.25, 1.0, 0.0, 0.0, InflationPhase::kBeforeInflation},
      {1.0, 26.0, 100.0, v, InflationPhase::kGrowth},          // τ = 0.5: 1 + 100·0.25
      {1.5, 101.0, 200.0, v, InflationPhase::kGrowth},         // τ = TFI
      {1.55, 111.0, 200.0, v, InflationPhase::kOverinflationUp},
      {1.6, 121.0, 200.0, v, InflationPhase::kOverinflationUp},  // peak SPRU + SPOI
      {1.65, 111.0, -200.0, 0.0, InflationPhase::kOverinflationDown},
      {2.0, 101.0, 0.0, 0.0, InflationPhase::kConstant},
  };
  for (const Expect& e : cases) {
    const InflationOutput<double> out = EvaluateInflation(p, s, e.t, v);
    EXPECT_NEAR(out.area, e.sp, kHandTolerance) << "t = " << e.t;
    EXPECT_NEAR(out.area_rate, e.spd, kHandTolerance) << "t = " << e.t;
    EXPECT_EQ(out.inflow_velocity, e.xpbdr) << "t = " << e.t;
    EXPECT_EQ(out.phase, e.phase) << "t = " << e.t;
  }
  const InflationOutput<double> out = EvaluateInflation(p, s, 1.0, v);
  EXPECT_NEAR(out.fill_time, 1.0, kHandTolerance);
  EXPECT_NEAR(out.overinflation_half_time, 0.1, kHandTolerance);
  EXPECT_NEAR(out.overinflation_end, 1.7, kHandTolerance);
}

TEST(ParachuteInflationTest, StageEndingBeforeItsOverinflationIsARunError) {
  InflationParams p = HandParams();
  p.stage_offset = {0.5, 1.65, 5.0, 5.0};  // TRU = 1.65 s < TOIR = 1.7 s
  const InflationState s = HandState(p);
  try {
    EvaluateInflation(p, s, 1.0, 1.0);
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("negative time on reefed stage 1"), std::string::npos)
        << e.what();
  }
}

TEST(ParachuteInflationTest, NonPositiveStageVelocityIsARunError) {
  const InflationParams p = HandParams();
  InflationState s;
  LatchInflationState(p, 0.5, 0.01, -3.0, &s);
  EXPECT_THROW(EvaluateInflation(p, s, 1.0, 1.0), RunError);
}

TEST(ParachuteInflationTest, StepControlFollowsTheListing) {
  const InflationParams p = HandParams();
  const InflationState s = HandState(p);
  const InflationOutput<double> growth = EvaluateInflation(p, s, 1.0, 1.0);
  // TFI/DT = 1/0.6 ≤ 2 → halve; 1/0.4 > 2 → keep.
  EXPECT_TRUE(InflationStepControl(p, 1.0, 0.6, growth).halve);
  EXPECT_FALSE(InflationStepControl(p, 1.0, 0.4, growth).halve);
  EXPECT_DOUBLE_EQ(InflationStepControl(p, 1.0, 0.4, growth).max_step, 0.5);
  // In the overinflation window TINF ≤ t < TOIR the test is on TOIF = 0.1 s.
  const InflationOutput<double> over = EvaluateInflation(p, s, 1.55, 1.0);
  EXPECT_TRUE(InflationStepControl(p, 1.55, 0.06, over).halve);
  EXPECT_FALSE(InflationStepControl(p, 1.55, 0.04, over).halve);
  // Before TOTR0 nothing; just after it the previous (pre-inflation) output has TFI = 0 and
  // the listing halves DT once.
  const InflationOutput<double> before = EvaluateInflation(p, s, 0.4, 1.0);
  EXPECT_FALSE(InflationStepControl(p, 0.45, 0.01, before).halve);
  EXPECT_TRUE(InflationStepControl(p, 0.505, 0.01, before).halve);
  EXPECT_EQ(InflationStepControl(p, 0.505, 0.01, before).max_step,
            std::numeric_limits<double>::infinity());
}

// ---------------------------------------------------------------------------------------
TEST(ParachuteInflationTest, TableModeInterpolatesAndZeroesInflowWhenShrinking) {
  InflationParams p;
  p.mode = InflationMode::kTable;
  p.table_time = {0.0, 1.0, 3.0};
  p.table_area = {2.0, 12.0, 8.0};
  ValidateInflationParams(p);
  const InflationState s;
  const InflationOutput<double> a = EvaluateInflation(p, s, 0.5, 9.0);
  EXPECT_NEAR(a.area, 7.0, 4 * kEps * 10);
  EXPECT_NEAR(a.area_rate, 10.0, 4 * kEps * 10);
  EXPECT_EQ(a.inflow_velocity, 9.0);
  const InflationOutput<double> b = EvaluateInflation(p, s, 2.0, 9.0);
  EXPECT_NEAR(b.area, 10.0, 4 * kEps * 10);
  EXPECT_NEAR(b.area_rate, -2.0, 4 * kEps * 10);
  EXPECT_EQ(b.inflow_velocity, 0.0);  // SPD < 0 → XPBDR = 0
  const InflationOutput<double> c = EvaluateInflation(p, s, 4.0, 9.0);
  EXPECT_TRUE(c.beyond_table);
  EXPECT_EQ(c.area, 8.0);
  EXPECT_EQ(c.area_rate, 0.0);
}

TEST(ParachuteInflationTest, MalformedInputNamesTheField) {
  InflationParams p;
  p.mode = InflationMode::kTable;
  p.table_time = {0.0, 1.0, 1.0};
  p.table_area = {0.0, 1.0, 2.0};
  try {
    ValidateInflationParams(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("TTIP[2]"), std::string::npos) << e.what();
  }
  InflationParams q = HandParams();
  q.stage_area = {10.0, 5.0, 0.0, 0.0};  // stage 1 shrinks
  EXPECT_THROW(ValidateInflationParams(q), InputError);
  InflationParams r = HandParams();
  r.stage_offset = {0.5, 0.4, 5.0, 5.0};
  EXPECT_THROW(ValidateInflationParams(r), InputError);
}

// ---------------------------------------------------------------------------------------
// Jets: dSP/dt from automatic differentiation is SPD (an identity, to rounding), and it is
// checked against a central difference so the two are not trivially the same code.
using Jet1 = ceres::Jet<double, 1>;

TEST(ParachuteInflationTest, JetTimeDerivativeIsSpd) {
  const InflationParams p = HandParams();
  const InflationState s = HandState(p);
  for (double t : {1.0, 1.55, 1.65}) {
    const Jet1 tj(t, 0);
    const InflationOutput<Jet1> out = EvaluateInflation(p, s, tj, Jet1(3.0));
    const InflationOutput<double> ref = EvaluateInflation(p, s, t, 3.0);
    EXPECT_NEAR(out.area.a, ref.area, 4 * kEps * 100);
    EXPECT_NEAR(out.area.v[0], ref.area_rate, 16 * kEps * 200) << "t = " << t;
    // Central difference, h = 1e-6 s: SP is at most quadratic within a phase, so the
    // truncation error is zero and the rounding error is ≈ ε·SP/h ≈ 3e-8.
    const double h = 1e-6;
    const double fd = (EvaluateInflation(p, s, t + h, 3.0).area -
                       EvaluateInflation(p, s, t - h, 3.0).area) / (2 * h);
    EXPECT_NEAR(out.area.v[0], fd, 1e-6 * 200) << "t = " << t;
    EXPECT_NE(out.area.v[0], 0.0);
  }
}

}  // namespace
}  // namespace drogue::core
