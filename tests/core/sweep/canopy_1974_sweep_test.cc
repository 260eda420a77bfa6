// The 1974 canopy law's items as sequence sweep keys (issue 22 item 3; core/sweep/
// sequence_overlay.h): a sweep of bodies.drogue.SPR1 gives, sample by sample, exactly the rows
// of the case file with that value written in (bit-identical: the perturbed TOML is written,
// read and run here), and a value the reader refuses fails that sample only, with the
// reader's reason after the key and the value.
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/models/units.h"
#include "core/sequence/sequence_runner.h"
#include "core/sweep/sequence_overlay.h"
#include "core/sweep/sequence_sweep.h"
#include "tests/core/io/replaced_text.h"

using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;

// A vehicle and the 1974 sample's drogue (its items; data/sample/sample_54ft_drogue.toml),
// TR1 shortened to 1 s so that both stages open in the 2 s run; SPR1 is written as the
// placeholder @SPR1@.
const std::string kCase = R"(title = "1974 CANOPY SWEEP TEST"
units = "english"
[sequence]
t_end = 2.0
output_interval = 0.05
[[bodies]]
name = "vehicle"
kind = "point"
mass = 5000.0
[bodies.initial]
position = [0.0, 0.0, 19000.0]
velocity = [0.0, 0.0, -553.0]
[[events]]
name = "deploy"
trigger = { time = 0.0 }
[[events.actions]]
type = "add_body"
body = { name = "drogue", kind = "point", mass = 27.0438297, drag_area = 1259.61165, canopy = { law = "1974", CCAP0 = 0.55, TR0 = 0.0, TR1 = 1.0, TR2 = 100.0, TR3 = 100.0, SPR0 = 8.0, SPR1 = @SPR1@, SPR2 = 2290.203, SPR3 = 0.0, PCT01 = 0.1, PCT02 = 0.05, PCT03 = 0.0, POROS = 0.1, OPAM = true, LS = 100.0, DP = 54.0, AMAX1 = 660.0, AMAX2 = 16.5, DSX1 = 150.0, DSX2 = 43.0, AMAY1 = 720.0, AMAY2 = 11.5, DSY1 = 210.0, DSY2 = 52.0, WTC = 219.0, WTL = 651.0 } }
at = { body = "vehicle" }
[[events.actions]]
type = "add_link"
link = { name = "riser", a = { body = "vehicle" }, b = { body = "drogue" }, rest_length = 100.0, stiffness = 20000.0, damping = 50.0 }
[[events.actions]]
type = "start_inflation"
body = "drogue"
)";

std::string CaseWith(const std::string& spr1) { return test::Replaced("@SPR1@", spr1, kCase); }

const io::SequenceCaseFile& Base() {
  static const io::SequenceCaseFile file = io::ParseSequenceCase(CaseWith("1879.1"), "", "canopy1974.toml");
  return file;
}

/// Every row of a run, flattened: kind, t, the whole state, each link's tension.
std::vector<double> Rows(const sequence::SequenceCase& c) {
  std::vector<double> rows;
  sequence::RunSequence(c, {}, [&](const sequence::SequenceRow& row) {
    rows.push_back(static_cast<double>(row.kind));
    rows.push_back(row.t_s);
    rows.insert(rows.end(), row.x->data(), row.x->data() + row.x->size());
    for (const mb::LinkState& link : row.links) rows.push_back(link.tension_N);
  });
  return rows;
}

io::SweepSpec Spec(const std::string& key, const std::string& values) {
  return io::ParseSweepSpec("[sweep]\nbase = \"unused.toml\"\nmethod = \"full-factorial\"\n[[sweep.parameters]]\n"
                            "key = \"" + key + "\"\nvalues = [" + values + "]\n",
                            "", "spec.toml");
}

TEST(Canopy1974Sweep, EachItemIsAParameterKey) {
  for (const char* item : {"CCAP0", "TR0", "TR1", "TR2", "TR3", "SPR0", "SPR1", "SPR2", "SPR3", "PCT01", "PCT02",
                           "PCT03", "POROS", "AMAX1", "AMAX2", "DSX1", "DSX2", "AMAY1", "AMAY2", "DSY1", "DSY2",
                           "WTC", "WTL", "LS", "DP", "initial_drag_area"}) {
    const std::string key = std::string("bodies.drogue.") + item;
    EXPECT_EQ(io::CheckParameterKey(key), "") << key;
    EXPECT_NO_THROW(SequenceOverlayTarget::Resolve(key, Base().sequence, Base().units)) << key;
  }
}

// Sample by sample, the sweep's case runs to the rows of the file with the value written in:
// every row's time, state and tension equal (EXPECT_EQ on doubles, no tolerance: the same
// case reached two ways must be the same case). Two values both sides of the base 1879.1 move
// the reefed stage's CdS (0.55·SPR1) and so the rows: a key applied to another item (SPR2,
// SPR0) or not at all fails.
TEST(Canopy1974Sweep, ASweptSpr1GivesTheRowsOfTheFileWithThatValue) {
  const std::vector<std::string> values = {"1500.25", "2100.5"};
  const PreparedSequenceSweep p = PrepareSequenceSweep(Spec("bodies.drogue.SPR1", values[0] + ", " + values[1]), Base());
  const std::vector<SequenceSampleResult> r = RunSequenceSweep(p, {});
  ASSERT_EQ(r.size(), values.size());
  const std::vector<double> base_rows = Rows(Base().sequence);
  for (std::size_t i = 0; i < values.size(); ++i) {
    ASSERT_TRUE(r[i].ok) << r[i].error;
    const std::vector<double> swept = Rows(SampleSequence(p, static_cast<std::int64_t>(i)));
    const std::vector<double> file = Rows(io::ParseSequenceCase(CaseWith(values[i]), "", "perturbed.toml").sequence);
    ASSERT_EQ(swept.size(), file.size()) << values[i];
    std::size_t differ = 0;
    for (std::size_t j = 0; j < file.size(); ++j) differ += swept[j] != file[j];
    EXPECT_EQ(differ, 0u) << "SPR1 = " << values[i] << ": " << differ << " of " << file.size() << " row values differ";
    ASSERT_EQ(base_rows.size(), file.size());
    std::size_t moved = 0;
    for (std::size_t j = 0; j < file.size(); ++j) moved += base_rows[j] != file[j];
    EXPECT_GT(moved, file.size() / 10) << "SPR1 = " << values[i] << " hardly moves the rows";  // measured: 171, 169 of 631
  }
}

std::string FileError(const std::string& spr1) {
  try {
    io::ParseSequenceCase(CaseWith(spr1), "", "perturbed.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// SPR1 above SPR2 is a stage whose area shrinks: the reader refuses the file, the sweep that
// sample, with the same reason after "bodies.drogue.SPR1 = 2500: "; the other sample runs.
TEST(Canopy1974Sweep, AValueTheReaderRefusesFailsThatSampleWithTheReadersReason) {
  const PreparedSequenceSweep p = PrepareSequenceSweep(Spec("bodies.drogue.SPR1", "2000.0, 2500.0"), Base());
  const std::vector<SequenceSampleResult> r = RunSequenceSweep(p, {});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].ok) << r[0].error;
  ASSERT_FALSE(r[1].ok);
  const std::string file = FileError("2500.0");
  const std::string law = "law = \"1974\": ";
  ASSERT_NE(file.find(law), std::string::npos) << file;
  std::string why = file.substr(file.find(law) + law.size());
  why = why.substr(0, why.rfind(" (line "));  // the file's place, which a sweep has not
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(r[1].error, "rejected: bodies.drogue.SPR1 = 2500: " + why);
  // A sign the reader's Quantity check refuses: the key, the value, the reason.
  const PreparedSequenceSweep neg = PrepareSequenceSweep(Spec("bodies.drogue.POROS", "0.0"), Base());
  const std::vector<SequenceSampleResult> n = RunSequenceSweep(neg, {});
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].error, "rejected: bodies.drogue.POROS = 0: must be positive");
}

// Two items of one canopy drawn together are checked as a pair: SPR1 = 2500 alone is above
// SPR2 = 2290.203 (refused above), with SPR2 = 2600 drawn in the same sample it is not. The
// full-open CdS follows CCAP0·SPR2 (the file's drag_area must equal it; a sweep derives it).
TEST(Canopy1974Sweep, ItemsDrawnTogetherAreCheckedTogether) {
  const auto resolve = [](const std::string& key) { return SequenceOverlayTarget::Resolve(key, Base().sequence, Base().units); };
  const std::vector<SequenceOverlayTarget> t = {resolve("bodies.drogue.SPR1"), resolve("bodies.drogue.SPR2")};
  const sequence::SequenceCase c = ApplySequenceTargets(Base().sequence, t, {2500.0, 2600.0});
  const mb::CanopyInflation& canopy = c.events[0].actions[0].node.aero.canopy;
  ASSERT_EQ(canopy.stages.size(), 2u);  // TR0 = 0: stage 1 until TR1, then stage 2
  constexpr double kFt2 = units::kMetrePerFoot * units::kMetrePerFoot;
  // 1e-15 relative: a product and a unit conversion, a few roundings.
  EXPECT_NEAR(canopy.stages[0].drag_area_m2, 0.55 * 2500 * kFt2, 1e-15 * 0.55 * 2500 * kFt2 * 4);
  EXPECT_NEAR(canopy.stages[1].drag_area_m2, 0.55 * 2600 * kFt2, 1e-15 * 0.55 * 2600 * kFt2 * 4);
  EXPECT_EQ(canopy.stages[0].cutter_time_s, 1.0);
  EXPECT_EQ(t[0].BaseValue(c), 2500.0);
  EXPECT_EQ(t[1].BaseValue(Base().sequence), 2290.203);
  // TR2 = TR1 empties stage 2 and TR3 = 1.5 (with SPR3 = 2400, growing) opens stage 3 after
  // it: the reader's refusal blames TR3, which is drawn (second here), so the sweep names it.
  const std::vector<SequenceOverlayTarget> tr = {resolve("bodies.drogue.TR2"), resolve("bodies.drogue.TR3"),
                                                 resolve("bodies.drogue.SPR3")};
  std::string error;
  try {
    ApplySequenceTargets(Base().sequence, tr, {1.0, 1.5, 2400.0});
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "bodies.drogue.TR3 = 1.5: stage 3 follows an empty stage (its SPRL would be an area the canopy "
                   "never reached)");
}

TEST(Canopy1974Sweep, RefusesTheKeysOfTheOtherLawAndOfNoCanopy) {
  const auto error = [](const std::string& key) {
    try {
      SequenceOverlayTarget::Resolve(key, Base().sequence, Base().units);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("bodies.vehicle.SPR1").find("bodies.vehicle.SPR1: body \"vehicle\" is not a canopy on the 1974 law"),
            std::string::npos) << error("bodies.vehicle.SPR1");
  EXPECT_NE(error("bodies.drogue.fill_constant").find("\"fill_constant\" is the other law's"), std::string::npos)
      << error("bodies.drogue.fill_constant");
  EXPECT_NE(error("bodies.drogue.reefing1.SPR1").find("has no reefed-stage keys"), std::string::npos)
      << error("bodies.drogue.reefing1.SPR1");
}

// The SRB example's drogue is a 1974 canopy: a sweep of it prepares (the sweep's check of
// reefed stages against the full-open CdS is the other law's; the 1974 items' order is
// BuildStages1974's), and its sample keeps the file's stages at the base value.
TEST(Canopy1974Sweep, TheSrbExampleSweepsItsDrogue) {
  const io::SequenceCaseFile srb = io::ReadSequenceFile(std::string(DROGUE_DATA_DIR) + "/sequences/srb_recovery.toml");
  const PreparedSequenceSweep p = PrepareSequenceSweep(Spec("bodies.drogue.SPR1", "1879.1"), srb);
  const sequence::SequenceCase sample = SampleSequence(p, 0);
  ASSERT_EQ(p.targets.size(), 1u);
  EXPECT_EQ(p.targets[0].BaseValue(sample), p.targets[0].BaseValue(srb.sequence));
}

}  // namespace
}  // namespace drogue::core::sweep
