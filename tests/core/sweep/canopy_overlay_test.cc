// Tests the canopy inflation keys of a sequence sweep (core/sweep/sequence_overlay.h, issue 22
// item 3): bodies.NAME.<field> of a canopy's full-open stage and bodies.NAME.reefingK.<field>
// of its reefed stage K set their item in SI from the case's units, a key the canopy lacks or
// a value out of range is refused naming key and value, and a sweep over the fill constant
// reaches the run (a faster opening, a higher peak tension).
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/models/units.h"
#include "core/sweep/sequence_overlay.h"
#include "core/sweep/sequence_sweep.h"

using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;

const char* kCase = R"(
title = "CANOPY OVERLAY TEST"
units = "english"
[environment]
gravity = "constant"
g = 32.174
[sequence]
t_end = 3.0
output_interval = 0.01
[[bodies]]
name = "vehicle"
kind = "point"
mass = 50.0
[bodies.initial]
position = [0.0, 0.0, 5000.0]
velocity = [250.0, 0.0, 0.0]
[[events]]
name = "deploy"
trigger = { time = 0.0 }
[[events.actions]]
type = "add_body"
body = { name = "drogue", kind = "point", mass = 0.3, drag_area = 60.0, canopy = { diameter = 10.0, fill_constant = 6.0, reefing = [ { drag_area = 5.0, cutter_time = 1.0, fill_constant = 4.0 } ] } }
at = { body = "vehicle" }
[[events.actions]]
type = "add_link"
link = { name = "line", a = { body = "vehicle" }, b = { body = "drogue" }, rest_length = 10.0, stiffness = 2000.0, damping = 5.0 }
[[events.actions]]
type = "start_inflation"
body = "drogue"
)";

constexpr double kFt = units::kMetrePerFoot;
constexpr double kRelRoundTrip = 8 * std::numeric_limits<double>::epsilon();

const io::SequenceCaseFile& Base() {
  static const io::SequenceCaseFile file = io::ParseSequenceCase(kCase, "", "canopy.toml");
  return file;
}

sequence::SequenceCase Applied(const std::string& key, double value) {
  sequence::SequenceCase c = Base().sequence;
  SequenceOverlayTarget::Resolve(key, c, Base().units).Apply(c, value);
  return c;
}

const mb::Node& Drogue(const sequence::SequenceCase& c) { return c.events[0].actions[0].node; }
const mb::CanopyStage& Stage(const sequence::SequenceCase& c, std::size_t k) { return Drogue(c).aero.canopy.stages[k]; }

std::string Error(const std::string& key, double value) {
  try {
    Applied(key, value);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CanopyOverlay, EveryKeyIsAParameterKey) {
  for (const char* key : {"bodies.drogue.diameter", "bodies.drogue.initial_drag_area", "bodies.drogue.fill_constant",
                          "bodies.drogue.opening_exponent", "bodies.drogue.overinflation",
                          "bodies.drogue.overinflation_time", "bodies.drogue.reefing1.cutter_time",
                          "bodies.drogue.reefing1.drag_area", "bodies.drogue.apparent_mass_coefficient"}) {
    EXPECT_EQ(io::CheckParameterKey(key), "") << key;
  }
}

TEST(CanopyOverlay, SetsEachStageFieldInSi) {
  const double ft2 = kFt * kFt;
  EXPECT_NEAR(Drogue(Applied("bodies.drogue.diameter", 12.0)).aero.canopy.diameter_m, 12 * kFt, 12 * kFt * kRelRoundTrip);
  EXPECT_NEAR(Drogue(Applied("bodies.drogue.initial_drag_area", 2.0)).aero.drag_area.At(0.0), 2 * ft2, 2 * ft2 * kRelRoundTrip);
  EXPECT_NEAR(Stage(Applied("bodies.drogue.drag_area", 70.0), 1).drag_area_m2, 70 * ft2, 70 * ft2 * kRelRoundTrip);
  EXPECT_EQ(Stage(Applied("bodies.drogue.fill_constant", 7.5), 1).fill_constant, 7.5);
  EXPECT_EQ(Stage(Applied("bodies.drogue.opening_exponent", 2.5), 1).exponent, 2.5);
  EXPECT_EQ(Stage(Applied("bodies.drogue.overinflation", 1.3), 1).overinflation, 1.3);
  EXPECT_EQ(Stage(Applied("bodies.drogue.overinflation_time", 0.4), 1).overinflation_fraction, 0.4);
  EXPECT_NEAR(Stage(Applied("bodies.drogue.reefing1.drag_area", 25.0), 0).drag_area_m2, 25 * ft2, 25 * ft2 * kRelRoundTrip);
  EXPECT_EQ(Stage(Applied("bodies.drogue.reefing1.cutter_time", 1.7), 0).cutter_time_s, 1.7);
  EXPECT_EQ(Stage(Applied("bodies.drogue.reefing1.fill_constant", 3.0), 0).fill_constant, 3.0);
  EXPECT_EQ(Drogue(Applied("bodies.drogue.apparent_mass_coefficient", 0.6)).aero.canopy.apparent_mass_coefficient, 0.6);
  // Each key moves its own item only.
  EXPECT_EQ(Stage(Applied("bodies.drogue.reefing1.fill_constant", 3.0), 1).fill_constant, 6.0);
  const auto base = [](const std::string& key) {
    return SequenceOverlayTarget::Resolve(key, Base().sequence, Base().units).BaseValue(Base().sequence);
  };
  EXPECT_NEAR(base("bodies.drogue.drag_area"), 60.0, 60 * kRelRoundTrip);  // the full-open CdS
  EXPECT_NEAR(base("bodies.drogue.reefing1.drag_area"), 5.0, 5 * kRelRoundTrip);
  EXPECT_NEAR(base("bodies.drogue.diameter"), 10.0, 10 * kRelRoundTrip);
  EXPECT_EQ(base("bodies.drogue.reefing1.cutter_time"), 1.0);
  EXPECT_EQ(base("bodies.drogue.fill_constant"), 6.0);
}

TEST(CanopyOverlay, RefusesWhatTheCanopyLacksAndValuesOutOfRange) {
  const auto base_value = [](const std::string& key) {
    return SequenceOverlayTarget::Resolve(key, Base().sequence, Base().units).BaseValue(Base().sequence);
  };
  const auto resolve_error = [](const std::string& key) {
    try {
      SequenceOverlayTarget::Resolve(key, Base().sequence, Base().units);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bodies.drogue.reefing2.cutter_time", "bodies.drogue.reefing2.cutter_time: body \"drogue\" has no reefed stage \"reefing2\" (it has 1"},
      {"bodies.drogue.stage1.cutter_time", "has no reefed stage \"stage1\""},
      {"bodies.drogue.cutter_time", "the full-open stage has no cutter"},
      {"bodies.drogue.reefing1.diameter", "a reefed stage has no diameter"},
      {"bodies.drogue.reefing1.apparent_mass_coefficient", "a reefed stage has no apparent_mass_coefficient"},
      {"bodies.vehicle.apparent_mass_coefficient", "body \"vehicle\" has no canopy table"},
      {"bodies.vehicle.fill_constant", "bodies.vehicle.fill_constant: body \"vehicle\" has no canopy table"},
      {"bodies.main.fill_constant", "the base case has no body \"main\""},
  };
  for (const auto& [key, message] : cases) {
    EXPECT_NE(resolve_error(key).find(message), std::string::npos) << key << ": " << resolve_error(key);
  }
  EXPECT_EQ(Error("bodies.drogue.overinflation", 0.8),
            "bodies.drogue.overinflation = 0.8: must not be less than 1 (the peak CdS is overinflation × the stage's)");
  EXPECT_EQ(Error("bodies.drogue.overinflation_time", 1.0),
            "bodies.drogue.overinflation_time = 1: must be less than 1 (a fraction of the fill time)");
  EXPECT_EQ(Error("bodies.drogue.opening_exponent", 0.0), "bodies.drogue.opening_exponent = 0: must be positive");
  EXPECT_EQ(Error("bodies.drogue.reefing1.cutter_time", -1.0), "bodies.drogue.reefing1.cutter_time = -1: must not be negative");
  EXPECT_EQ(Error("bodies.drogue.diameter", 0.0), "bodies.drogue.diameter = 0: must be positive");
  EXPECT_EQ(Error("bodies.drogue.apparent_mass_coefficient", -0.5),
            "bodies.drogue.apparent_mass_coefficient = -0.5: must not be negative");
  EXPECT_EQ(Error("bodies.drogue.apparent_mass_coefficient", 0.0), "");
  EXPECT_EQ(base_value("bodies.drogue.apparent_mass_coefficient"), 0.0);
}

// The fill constant reaches the run: the full stage's opening 1 s after line stretch over
// n·D0/v (0.1 s at n = 2, 0.4 s at n = 8 at about 200 ft/s) loads the line harder when it is
// faster (measured: peak 16 240 against 15 106 lbf; the reefed stage, 5 ft², loads it far
// less). Equal peaks (the key not reaching the run) fail.
TEST(CanopyOverlay, ASweepOfTheFillConstantReachesTheRun) {
  const io::SweepSpec spec = io::ParseSweepSpec(
      "[sweep]\nbase = \"unused.toml\"\nmethod = \"full-factorial\"\n[[sweep.parameters]]\n"
      "key = \"bodies.drogue.fill_constant\"\nvalues = [2.0, 8.0]\n",
      "", "spec.toml");
  const PreparedSequenceSweep p = PrepareSequenceSweep(spec, Base());
  const std::vector<SequenceSampleResult> r = RunSequenceSweep(p, {});
  ASSERT_EQ(r.size(), 2u);
  ASSERT_TRUE(r[0].ok && r[1].ok) << r[0].error << r[1].error;
  std::size_t peak = 0;
  const std::vector<SequenceMetricInfo>& m = p.metrics.metrics();
  while (peak + 1 < m.size() && m[peak].name != "peak_tension.line") ++peak;
  ASSERT_EQ(m[peak].name, "peak_tension.line");
  EXPECT_GT((*r[0].metrics)[peak], (*r[1].metrics)[peak] * 1.05);
}

// A reefed stage drawn above the full-open one is a rejected sample, as the case reader
// refuses such a file; the other samples run.
TEST(CanopyOverlay, AReefedStageDrawnAboveTheFullOneIsARejectedSample) {
  const io::SweepSpec spec = io::ParseSweepSpec(
      "[sweep]\nbase = \"unused.toml\"\nmethod = \"full-factorial\"\n[[sweep.parameters]]\n"
      "key = \"bodies.drogue.reefing1.drag_area\"\nvalues = [30.0, 70.0]\n",
      "", "spec.toml");
  const std::vector<SequenceSampleResult> r = RunSequenceSweep(PrepareSequenceSweep(spec, Base()), {});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].ok) << r[0].error;
  ASSERT_FALSE(r[1].ok);
  EXPECT_EQ(r[1].error.rfind("rejected: bodies.drogue.reefing1.drag_area = 70 exceeds bodies.drogue.drag_area = 60, "
                             "the canopy's full-open drag area", 0), 0u) << r[1].error;
}

}  // namespace
}  // namespace drogue::core::sweep

namespace drogue::core::sweep {
namespace {

// A canopy on the 1974 law (canopy.law = "1974") follows its 1974 items, which are not sweep
// keys: a key of the other law's stage fields would change nothing the law reads, so it is
// refused (its mass is still a key).
TEST(CanopyOverlay, RefusesTheStageKeysOfA1974LawCanopy) {
  const io::SequenceCaseFile srb =
      io::ReadSequenceFile(std::string(DROGUE_DATA_DIR) + "/sequences/srb_recovery.toml");
  for (const char* key : {"bodies.drogue.drag_area", "bodies.drogue.fill_constant",
                          "bodies.drogue.apparent_mass_coefficient", "bodies.drogue.reefing1.drag_area"}) {
    std::string error;
    try {
      SequenceOverlayTarget::Resolve(key, srb.sequence, srb.units);
    } catch (const InputError& e) {
      error = e.what();
    }
    EXPECT_NE(error.find("is a canopy on the 1974 law"), std::string::npos) << key << ": " << error;
  }
  EXPECT_NO_THROW(SequenceOverlayTarget::Resolve("bodies.drogue.mass", srb.sequence, srb.units));
}

}  // namespace
}  // namespace drogue::core::sweep
