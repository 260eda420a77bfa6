// A sequence canopy on the 1974 inflation law (canopy.law = "1974", issue 22 item 7;
// docs/inflation.md "The 1974 law"): read from the pair's keys (the 1974 sample's drogue, in
// English units), its drag-area history equals CCAP0 times the pair's own SP(t)
// (EvaluateInflation, core/models/parachute_inflation.h, the implementation the sample
// problem's printed SP, SPD and TFI pin down) with the same latched XPBDI — growth,
// overinflation up and down, the second stage from the cutter —, its rate the pair's SPD, and
// its apparent mass the pair's MPAL and DMD (CalcDeceleratorMassProperties). Malformed keys
// are refused naming the key and the value.
//
// Tolerance 1e-12 relative: the same formulas, written once for the pair (SP) and once as a
// DragAreaOpening (CdS), differ in the order of their few operations only.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tests/core/io/sequence_case_text.h"

#include "core/models/added_mass.h"
#include "core/models/parachute_inflation.h"
#include "core/models/units.h"
#include "core/multibody/canopy_apparent_mass.h"
#include "core/multibody/canopy_inflation.h"

using drogue::core::models::CalcDeceleratorMassProperties;
using drogue::core::multibody::Canopy1974;
using drogue::core::models::DeceleratorMassProperties;
using drogue::core::models::EvaluateInflation;
using drogue::core::models::InflationMode;
using drogue::core::models::InflationOutput;
using drogue::core::models::InflationParams;
using drogue::core::models::InflationState;
namespace inflation_internal = drogue::core::models::inflation_internal;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace mb = multibody;

constexpr double kFt = units::kMetrePerFoot;
constexpr double kFt2 = kFt * kFt;

// The sample's drogue (data/sample/sample_54ft_drogue.toml), TR1 shortened to 3 s so that the
// second stage is reached in a short run.
const std::string kCase = R"(title = "1974 CANOPY TEST"
units = "english"
[sequence]
t_end = 1.0
output_interval = 0.01

[[bodies]]
name = "vehicle"
kind = "point"
mass = 5000.0
[bodies.initial]
position = [0.0, 0.0, 19000.0]
velocity = [0.0, 0.0, -553.0]

[[bodies]]
name = "drogue"
kind = "point"
mass = 27.0438297
drag_area = 1259.61165
[bodies.canopy]
law = "1974"
CCAP0 = 0.55
TR0 = 0.0
TR1 = 3.0
TR2 = 100.0
TR3 = 100.0
SPR0 = 8.0
SPR1 = 1879.1
SPR2 = 2290.203
SPR3 = 0.0
PCT01 = 0.1
PCT02 = 0.05
PCT03 = 0.0
POROS = 0.1
OPAM = true
LS = 100.0
DP = 54.0
AMAX1 = 660.0
AMAX2 = 16.5
DSX1 = 150.0
DSX2 = 43.0
AMAY1 = 720.0
AMAY2 = 11.5
DSY1 = 210.0
DSY2 = 52.0
WTC = 219.0
WTL = 651.0
[bodies.initial]
position = [0.0, 0.0, 18900.0]
velocity = [0.0, 0.0, -553.0]
)";

const mb::Node& Drogue(const SequenceCaseFile& f) { return f.sequence.initial.nodes.at(1); }

// The pair's inflation model of the same items (SI), line stretch at t_ls.
InflationParams PairParams(double t_ls) {
  InflationParams p;
  p.mode = InflationMode::kAutomatic;
  p.start_time = t_ls;
  p.stage_offset = {0.0, 3.0, 100.0, 100.0};
  p.stage_area = {8.0 * kFt2, 1879.1 * kFt2, 2290.203 * kFt2, 0.0};
  p.overinflation = {0.1, 0.05, 0.0};
  p.porosity = 0.1;
  return p;
}

TEST(Canopy1974, ReadsThePairsItemsAsStagesFromLineStretch) {
  const SequenceCaseFile f = test::ReadSequenceText(kCase);
  const mb::CanopyInflation& c = Drogue(f).aero.canopy;
  ASSERT_EQ(c.law, mb::CanopyInflation::Law::k1974);
  ASSERT_TRUE(c.law_1974 && c.law_1974->mass_model);
  ASSERT_EQ(c.stages.size(), 2u);  // TR0 = 0: no SPR0 stage; stage 3 empty
  EXPECT_NEAR(c.stages[0].drag_area_m2, 0.55 * 1879.1 * kFt2, 1e-12);
  EXPECT_EQ(c.stages[0].cutter_time_s, 3.0);
  EXPECT_EQ(c.stages[0].overinflation_1974, 0.1);
  EXPECT_NEAR(c.stages[1].drag_area_m2, 0.55 * 2290.203 * kFt2, 1e-12);
  EXPECT_TRUE(std::isinf(c.stages[1].cutter_time_s));
  EXPECT_NEAR(c.law_1974->line_stretch_drag_area_m2, 0.55 * 8.0 * kFt2, 1e-15);
  EXPECT_EQ(Drogue(f).aero.drag_area.At(0.0), 0.0) << "in its bag: initial_drag_area 0";
  EXPECT_TRUE(c.has_apparent_mass());
}

TEST(Canopy1974, DragAreaIsCcap0TimesThePairsSpWithTheSameLatchedSpeed) {
  const SequenceCaseFile f = test::ReadSequenceText(kCase);
  const mb::CanopyInflation& c = Drogue(f).aero.canopy;
  const double t_ls = 0.25, v1 = 552.303 * kFt, v2 = 480.0 * kFt;
  InflationState latch;
  latch.stage_start_velocity = {v1, v2, 0.0};
  latch.latched = {true, true, false};
  const InflationParams p = PairParams(t_ls);
  const mb::DragAreaOpening stage1 =
      mb::BeginStageOpening(c, c.stages[0], mb::LowerDragArea1974(c, 0), t_ls, v1);
  const mb::DragAreaOpening stage2 =
      mb::BeginStageOpening(c, c.stages[1], mb::LowerDragArea1974(c, 1), t_ls + 3.0, v2);
  // The sample's printed TFI = 0.53811 s at XPBDI = 552.30 ft/s.
  EXPECT_NEAR(stage1.fill_s, 0.53811, 5e-5);
  int checked = 0;
  for (double tau = 0.0005; tau < 5.0; tau += 0.0123) {
    const double t = t_ls + tau;
    const InflationOutput<double> pair = EvaluateInflation<double>(p, latch, t, 0.0);
    const mb::DragAreaOpening& o = tau <= 3.0 ? stage1 : stage2;
    const double sp_scale = 0.55;
    EXPECT_NEAR(o.At(t), sp_scale * pair.area, 1e-12 * sp_scale * p.stage_area[2]) << "t = " << t;
    EXPECT_NEAR(o.Rate(t), sp_scale * pair.area_rate,
                1e-12 * sp_scale * p.stage_area[2] / stage1.fill_s) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 300);
  // The overinflation's peak SPR1 + PCT01·(SPR1 − SPR0), where the pair has it.
  const inflation_internal::StageTiming s1 = inflation_internal::CalcStageTiming(p, latch, 1);
  EXPECT_NEAR(stage1.At(s1.toi), 0.55 * (p.stage_area[1] + 0.1 * s1.spdel), 1e-9);
}

TEST(Canopy1974, ApparentMassIsThePairsMpalAndDmd) {
  const SequenceCaseFile f = test::ReadSequenceText(kCase);
  mb::NodeAero aero = Drogue(f).aero;
  const mb::CanopyInflation& c = aero.canopy;
  aero.drag_area = mb::BeginStageOpening(c, c.stages[0], mb::LowerDragArea1974(c, 0), 0.0, 168.0);
  const double rho = 0.8;
  for (double t : {0.1, 0.3, 0.5}) {
    const double sp = aero.drag_area.At(t) / 0.55, spd = aero.drag_area.Rate(t) / 0.55;
    const DeceleratorMassProperties<double> want =
        CalcDeceleratorMassProperties(*c.law_1974->mass_model, sp, spd, rho, 0.0);
    const mb::CanopyAirMass<double> got = mb::CalcCanopyAirMass(aero, t, rho, 0.0);
    EXPECT_GT(want.mpal, 0.0);
    EXPECT_NEAR(got.mass, want.mpal, 1e-12 * want.mpal) << t;
    EXPECT_NEAR(got.rate, want.dmd, 1e-12 * want.dmd) << t;
  }
}

TEST(Canopy1974, RefusesMalformedItemsNamingTheKey) {
  const auto error = [](const std::string& from, const std::string& to) {
    return test::SequenceTextError(test::Replaced(from, to, kCase));
  };
  EXPECT_NE(error("law = \"1974\"", "law = \"1975\"").find("bodies[2].canopy.law = \"1975\""),
            std::string::npos);
  EXPECT_NE(error("CCAP0 = 0.55", "CCAP0 = 0.0").find("CCAP0 = 0 must be greater than 0"),
            std::string::npos);
  EXPECT_NE(error("CCAP0 = 0.55", "CCAP0 = 0.5").find("CCAP0"), std::string::npos)
      << "the full-open CdS no longer the body's drag_area";
  EXPECT_NE(error("POROS = 0.1", "POROS = 0.0").find("POROS = 0"), std::string::npos);
  EXPECT_NE(error("SPR1 = 1879.1", "SPR1 = 3000.0").find("SPR"), std::string::npos)
      << "a stage whose area shrinks";
  EXPECT_NE(error("TR1 = 3.0", "TR1 = 0.0").find("TR2"), std::string::npos)
      << "a stage after an empty one";
  EXPECT_NE(error("AMAX1 = 660.0", "AMAX1 = 0.0").find("AMAX1 = 0"), std::string::npos);
  EXPECT_NE(error("LS = 100.0", "LS = 10.0").find("LS"), std::string::npos)
      << "lines shorter than the open canopy's skirt radius";
}

}  // namespace
}  // namespace drogue::core::io
