// Tests the canopy inflation keys of a sequence case (core/io/toml_sequence.h, issue 22 item
// 3): a [canopy] table read in SI from English units, its stages in order with their cutter
// times, each malformed key refused naming the key and the value, and the case run through
// the sequence engine: line stretch begins the first stage, a stage whose cutter fires no
// later than an earlier one's is skipped.
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "tests/core/io/sequence_case_text.h"

#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/sequence/sequence_runner.h"

namespace drogue::core::io {
namespace {

namespace mb = multibody;

constexpr double kFt = 0.3048;  ///< [m] the English case's length unit

const std::string kCase = R"(title = "CANOPY TEST"
units = "english"
[environment]
gravity = "constant"
g = 32.174
[sequence]
t_end = 4.0
output_interval = 0.01

[[bodies]]
name = "vehicle"
kind = "point"
mass = 100.0
[bodies.initial]
position = [0.0, 0.0, 10000.0]
velocity = [300.0, 0.0, 0.0]

[[events]]
name = "deploy"
trigger = { time = 0.5 }
[[events.actions]]
type = "add_body"
body = { name = "drogue", kind = "point", mass = 0.5, drag_area = 100.0, canopy = { diameter = 12.0, initial_drag_area = 1.0, fill_constant = 6.0, opening_exponent = 2.0, overinflation = 1.2, overinflation_time = 0.7, reefing = [ { drag_area = 30.0, cutter_time = 2.0, fill_constant = 3.0 }, { drag_area = 60.0, cutter_time = 1.5, fill_constant = 4.0, opening_exponent = 1.5 } ] } }
at = { body = "vehicle" }
offset = [-1.0, 0.0, 0.0]
[[events.actions]]
type = "add_link"
link = { name = "riser", a = { body = "vehicle" }, b = { body = "drogue" }, rest_length = 2.0, stiffness = 1000.0 }

[[events]]
name = "stretch"
trigger = { line_stretch = "riser" }
[[events.actions]]
type = "start_inflation"
body = "drogue"
)";

SequenceCaseFile Read(const std::string& text) { return test::ReadSequenceText(text); }

std::string Error(const std::string& text) { return test::SequenceTextError(text); }

/// kCase with `from` replaced by `to`; `from` must occur.
std::string With(const std::string& from, const std::string& to, std::string text = kCase) {
  return test::Replaced(from, to, std::move(text));
}

TEST(TomlCanopy, ReadsTheStagesInOrderInSi) {
  const sequence::SequenceCase s = Read(kCase).sequence;
  const mb::Node& drogue = s.events[0].actions[0].node;
  ASSERT_EQ(drogue.aero.kind, mb::NodeAero::Kind::kDragArea);
  const mb::CanopyInflation& c = drogue.aero.canopy;
  const double ft2 = kFt * kFt;
  EXPECT_DOUBLE_EQ(c.diameter_m, 12.0 * kFt);
  EXPECT_DOUBLE_EQ(drogue.aero.drag_area.At(1e9), 1.0 * ft2);  // constant until line stretch
  ASSERT_EQ(c.stages.size(), 3u);
  EXPECT_DOUBLE_EQ(c.stages[0].drag_area_m2, 30.0 * ft2);
  EXPECT_EQ(c.stages[0].cutter_time_s, 2.0);
  EXPECT_EQ(c.stages[0].fill_constant, 3.0);
  EXPECT_EQ(c.stages[0].exponent, 1.0);  // default
  EXPECT_EQ(c.stages[0].overinflation, 1.0);
  EXPECT_DOUBLE_EQ(c.stages[1].drag_area_m2, 60.0 * ft2);
  EXPECT_EQ(c.stages[1].cutter_time_s, 1.5);
  EXPECT_EQ(c.stages[1].exponent, 1.5);
  EXPECT_DOUBLE_EQ(c.stages[2].drag_area_m2, 100.0 * ft2);  // the full-open stage: drag_area
  EXPECT_TRUE(std::isinf(c.stages[2].cutter_time_s));
  EXPECT_EQ(c.stages[2].fill_constant, 6.0);
  EXPECT_EQ(c.stages[2].exponent, 2.0);
  EXPECT_EQ(c.stages[2].overinflation, 1.2);
  EXPECT_EQ(c.stages[2].overinflation_fraction, 0.7);
  EXPECT_TRUE(std::isnan(c.line_stretch_s));
  const sequence::Action& inflate = s.events[1].actions[0];
  EXPECT_EQ(inflate.kind, sequence::Action::Kind::kStartInflation);
  EXPECT_EQ(inflate.name, "drogue");
}

// The apparent-mass coefficient k_a (core/multibody/canopy_apparent_mass.h): 0 unless given.
TEST(TomlCanopy, ReadsTheApparentMassCoefficient) {
  EXPECT_EQ(Read(kCase).sequence.events[0].actions[0].node.aero.canopy.apparent_mass_coefficient, 0.0);
  const sequence::SequenceCase s =
      Read(With("diameter = 12.0", "diameter = 12.0, apparent_mass_coefficient = 0.75")).sequence;
  EXPECT_EQ(s.events[0].actions[0].node.aero.canopy.apparent_mass_coefficient, 0.75);
}

// The engine: the first stage at line stretch, the second skipped (its cutter, 1.5 s, fires
// before the first's, 2 s: both reefing lines are cut at 2 s), the full one 2 s after line
// stretch; the drag area at every row the opening's (from its stage's start on).
TEST(TomlCanopy, RunsWithTheSkippedStageSkipped) {
  const sequence::SequenceCase s = Read(kCase).sequence;
  std::set<int> stages;
  double t_full = -1.0;
  const sequence::SequenceResult r = sequence::RunSequence(s, sequence::SequenceOptions{}, [&](const sequence::SequenceRow& row) {
    const int i = [&] {
      for (std::size_t n = 0; n < row.system->model().nodes.size(); ++n) {
        if (row.system->model().nodes[n].name == "drogue") return static_cast<int>(n);
      }
      return -1;
    }();
    if (i < 0) return;
    const mb::Node& d = row.system->model().nodes[static_cast<std::size_t>(i)];
    stages.insert(d.aero.canopy.stage);
    if (d.aero.canopy.stage == 2 && t_full < 0) t_full = d.aero.drag_area.start_s;
  });
  ASSERT_EQ(r.end, sequence::SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[1].name, "stretch");
  EXPECT_EQ(stages, (std::set<int>{-1, 0, 2}));
  EXPECT_EQ(t_full, r.events[1].time_s + 2.0);
}

// data/sequences/reefed_main_inflation.toml reads and runs to t_end: line stretch when its
// riser is taut, both reefed stages and the full one begun, the full one at the second cutter
// (8 s from line stretch). The law itself is checked in tests/core/sequence/canopy_stages_test.cc.
TEST(TomlCanopy, TheDataCaseRunsThroughEveryStage) {
  const sequence::SequenceCase s =
      ReadSequenceFile(std::string(DROGUE_DATA_DIR) + "/sequences/reefed_main_inflation.toml").sequence;
  std::set<int> stages;
  double full_start = -1.0;
  const sequence::SequenceResult r = sequence::RunSequence(s, sequence::SequenceOptions{}, [&](const sequence::SequenceRow& row) {
    for (const mb::Node& n : row.system->model().nodes) {
      if (n.name != "main") continue;
      stages.insert(n.aero.canopy.stage);
      if (n.aero.canopy.stage == 2) full_start = n.aero.drag_area.start_s;
    }
  });
  ASSERT_EQ(r.end, sequence::SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[1].name, "main_line_stretch");
  EXPECT_EQ(stages, (std::set<int>{-1, 0, 1, 2}));
  EXPECT_EQ(full_start, r.events[1].time_s + 8.0);
}

struct Refusal {
  const char* from;
  const char* to;
  const char* message;
};

const Refusal kRefusals[] = {
    {"overinflation = 1.2, overinflation_time = 0.7", "overinflation = 1.2",
     "events[1].actions[1].body.canopy.overinflation = 1.2 needs events[1].actions[1].body.canopy.overinflation_time"},
    {"overinflation_time = 0.7", "overinflation_time = 1.5",
     "body.canopy.overinflation_time = 1.5 must lie between 0 and 1"},
    {"overinflation = 1.2, overinflation_time = 0.7", "overinflation_time = 0.7",
     "body.canopy.overinflation_time is not used without overinflation > 1"},
    {"overinflation = 1.2", "overinflation = 0.9", "body.canopy.overinflation = 0.9 must not be less than 1"},
    {"opening_exponent = 2.0", "opening_exponent = 0.0", "body.canopy.opening_exponent = 0 must be greater than 0"},
    {"diameter = 12.0", "diameter = 0.0", "body.canopy.diameter = 0 must be greater than 0"},
    {"diameter = 12.0", "diameter = 12.0, apparent_mass_coefficient = -1.0",
     "body.canopy.apparent_mass_coefficient = -1 must not be less than 0"},
    {"diameter = 12.0", "diameter = 12.0, apparent_mass_coefficient = \"big\"",
     "body.canopy.apparent_mass_coefficient = \"big\" is not a number"},
    {"diameter = 12.0, initial_drag_area = 1.0, fill_constant = 6.0, opening_exponent = 2.0",
     "diameter = 12.0, initial_drag_area = 1.0, fill_constant = 6.0, opening_exponent = 0.5, apparent_mass_coefficient = 1.5",
     "body.canopy.apparent_mass_coefficient = 1.5 needs opening_exponent >= 1 (events[1].actions[1].body.canopy.opening_exponent = 0.5"},
    {"initial_drag_area = 1.0", "initial_drag_area = 200.0", "body.canopy.initial_drag_area = 200 exceeds drag_area = 100"},
    {"{ drag_area = 30.0", "{ drag_area = 130.0", "body.canopy.reefing[1].drag_area = 130 exceeds the canopy's drag_area = 100"},
    {"cutter_time = 2.0", "cutter_time = -2.0", "body.canopy.reefing[1].cutter_time = -2 must not be less than 0"},
    {"cutter_time = 2.0, fill_constant = 3.0", "cutter_time = 2.0", "body.canopy.reefing[1].fill_constant is missing"},
    {"fill_constant = 3.0 }", "fill_constant = -3.0 }", "body.canopy.reefing[1].fill_constant = -3 must not be less than 0"},
    {"fill_constant = 3.0 }", "fill_constant = 3.0, cutter = 1.0 }", "body.canopy.reefing[1].cutter is not a known key"},
    {"drag_area = 100.0, canopy", "reefed_drag_area = 50.0, drag_area = 100.0, canopy",
     "body.reefed_drag_area and events[1].actions[1].body.canopy are both given"},
    {"drag_area = 100.0, canopy", "canopy", "body.canopy is not used without drag_area"},
    {"type = \"start_inflation\"\nbody = \"drogue\"", "type = \"start_inflation\"\nbody = \"vehicle\"",
     "events[2].actions[1].body = \"vehicle\" is not the name of a body with a [canopy] table"},
    {"type = \"start_inflation\"\nbody = \"drogue\"", "type = \"set_drag_area\"\nbody = \"drogue\"",
     "events[2].actions[1].body = \"drogue\" is a canopy with a [canopy] table"},
};

TEST(TomlCanopy, EveryMalformedKeyIsRefusedNamingTheKeyAndValue) {
  for (const Refusal& r : kRefusals) {
    const std::string message = Error(With(r.from, r.to));
    EXPECT_NE(message.find(r.message), std::string::npos) << "edit " << r.from << " -> " << r.to << "\n got: " << message;
  }
}

}  // namespace
}  // namespace drogue::core::io
