// Tests core/sweep/sequence_overlay.h: every key resolves to its item (initial or added by an
// event) and sets it in SI from the case's units; a key the base lacks is refused naming the
// key and the item; values failing the sign check are refused; rest lengths apply before
// stiffnesses whatever the order; the key forms io::ParseSequenceKey accepts.
#include "core/sweep/sequence_overlay.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;

// A small case in English units: an initial link and riser, a body, a link and a riser
// that events add, each kind of trigger that has a value, an after trigger and a disreef.
const char* kCase = R"(
title = "OVERLAY TEST"
units = "english"
[sequence]
t_end = 5.0
output_interval = 0.1
[[bodies]]
name = "vehicle"
kind = "point"
mass = 10.0
drag_area = 2.0
[bodies.initial]
position = [0.0, 0.0, 1000.0]
velocity = [0.0, 0.0, 0.0]
[[bodies]]
name = "pilot"
kind = "point"
mass = 0.5
drag_area = 4.0
[bodies.initial]
position = [0.0, 0.0, 990.0]
velocity = [0.0, 0.0, 0.0]
[[links]]
name = "bridle"
a = { body = "vehicle" }
b = { body = "pilot" }
rest_length = 10.0
strain = [0.0, 0.1, 0.3]
load = [0.0, 100.0, 500.0]
[[risers]]
name = "line"
a = { body = "vehicle" }
b = { body = "pilot" }
rest_length = 12.0
stiffness = 50.0
mass_per_length = 0.01
beads = 2
[[events]]
name = "deploy"
trigger = { altitude = 900.0, body = "vehicle" }
[[events.actions]]
type = "add_body"
body = { name = "drogue", kind = "point", mass = 1.0, drag_area = 30.0, reefed_drag_area = 10.0 }
at = { body = "vehicle" }
[[events.actions]]
type = "add_link"
link = { name = "riser", a = { body = "vehicle" }, b = { body = "drogue" }, rest_length = 20.0, stiffness = 300.0, damping = 3.0 }
[[events.actions]]
type = "add_riser"
riser = { name = "heavy", a = { body = "vehicle" }, b = { body = "drogue" }, rest_length = 30.0, stiffness = 200.0, mass_per_length = 0.02, beads = 3 }
[[events]]
name = "disreef"
trigger = { after = "deploy", delay = 1.0 }
[[events.actions]]
type = "set_drag_area"
body = "drogue"
fill_time = 0.5
[[events]]
name = "qbar"
trigger = { dynamic_pressure = 20.0, body = "vehicle", direction = "rising" }
[[events.actions]]
type = "release_link"
link = "bridle"
[[events]]
name = "stretch"
trigger = { line_stretch = "riser" }
[[events.actions]]
type = "release_link"
link = "riser"
)";

// The English factors (core/models/units.h).
constexpr double kFt = units::kMetrePerFoot;
constexpr double kSlug = units::kKilogramPerSlug;
constexpr double kLbf = units::kNewtonPerPoundForce;
// Values are scaled by a factor to SI and back: a few ulps of rounding.
constexpr double kRelRoundTrip = 8 * std::numeric_limits<double>::epsilon();

const io::SequenceCaseFile& Base() {
  static const io::SequenceCaseFile file = io::ParseSequenceCase(kCase, "", "overlay.toml");
  return file;
}

sequence::SequenceCase Applied(const std::string& key, double value) {
  sequence::SequenceCase c = Base().sequence;
  SequenceOverlayTarget::Resolve(key, c, Base().units).Apply(c, value);
  return c;
}

std::string ResolveError(const std::string& key) {
  try {
    SequenceOverlayTarget::Resolve(key, Base().sequence, Base().units);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const sequence::Action& ActionOf(const sequence::SequenceCase& c, const std::string& event, std::size_t i) {
  for (const sequence::Event& e : c.events) {
    if (e.name == event) return e.actions.at(i);
  }
  throw std::runtime_error("no event " + event);
}

TEST(SequenceOverlay, KeyForms) {
  const std::optional<io::SequenceKey> k = io::ParseSequenceKey("links.drogue_riser-2.stiffness");
  ASSERT_TRUE(k);
  EXPECT_EQ(k->table, "links");
  EXPECT_EQ(k->name, "drogue_riser-2");
  EXPECT_EQ(k->field, "stiffness");
  EXPECT_FALSE(io::ParseSequenceKey("links.x.mass"));        // not a link's field
  EXPECT_FALSE(io::ParseSequenceKey("links..stiffness"));    // no name
  EXPECT_FALSE(io::ParseSequenceKey("forebody.x.WT"));       // not a sequence table
  EXPECT_FALSE(io::ParseSequenceKey("inflation.TR1"));       // a pair-case key
  EXPECT_EQ(io::CheckParameterKey("events.deploy.value"), "");
  EXPECT_EQ(io::CheckParameterKey("forebody.WT"), "");
  EXPECT_NE(io::CheckParameterKey("events.deploy.height"), "");
}

TEST(SequenceOverlay, SetsEveryFieldInSiFromTheCaseUnits) {
  EXPECT_NEAR(Applied("bodies.vehicle.mass", 20.0).initial.nodes[0].mass_kg, 20 * kSlug,
              20 * kSlug * kRelRoundTrip);
  EXPECT_NEAR(ActionOf(Applied("bodies.drogue.mass", 2.0), "deploy", 0).node.mass_kg, 2 * kSlug,
              2 * kSlug * kRelRoundTrip);
  const mb::DragAreaOpening ramp = ActionOf(Applied("bodies.drogue.drag_area", 12.0), "deploy", 0).node.aero.drag_area;
  EXPECT_NEAR(ramp.from_m2, 12 * kFt * kFt, 12 * kFt * kFt * kRelRoundTrip);
  EXPECT_EQ(ramp.to_m2, ramp.from_m2);
  EXPECT_NEAR(ActionOf(Applied("links.riser.damping", 5.0), "deploy", 1).link.law.damping_Ns_per_m,
              5 * kLbf / kFt, 5 * kLbf / kFt * kRelRoundTrip);
  EXPECT_NEAR(Applied("links.bridle.rest_length", 11.0).initial.links[0].law.rest_length_m, 11 * kFt,
              11 * kFt * kRelRoundTrip);
  EXPECT_NEAR(Applied("risers.line.mass_per_length", 0.03).initial_risers[0].mass_per_length_kg_per_m,
              0.03 * kSlug / kFt, 0.03 * kSlug / kFt * kRelRoundTrip);
  EXPECT_NEAR(ActionOf(Applied("risers.heavy.mass_per_length", 0.04), "deploy", 2).riser.mass_per_length_kg_per_m,
              0.04 * kSlug / kFt, 0.04 * kSlug / kFt * kRelRoundTrip);
  EXPECT_NEAR(Applied("events.deploy.value", 800.0).events[0].trigger.value, 800 * kFt, 800 * kFt * kRelRoundTrip);
  EXPECT_NEAR(Applied("events.qbar.value", 25.0).events[2].trigger.value, 25 * kLbf / (kFt * kFt),
              25 * kLbf / (kFt * kFt) * kRelRoundTrip);
  EXPECT_EQ(Applied("events.disreef.delay", 1.25).events[1].trigger.delay_s, 1.25);
  EXPECT_NEAR(ActionOf(Applied("events.disreef.drag_area", 28.0), "disreef", 0).drag_area_m2, 28 * kFt * kFt,
              28 * kFt * kFt * kRelRoundTrip);
  EXPECT_EQ(ActionOf(Applied("events.disreef.fill_time", 0.75), "disreef", 0).fill_s, 0.75);
}

TEST(SequenceOverlay, BaseValuesInCaseUnits) {
  const sequence::SequenceCase& c = Base().sequence;
  const auto base = [&](const std::string& key) {
    return SequenceOverlayTarget::Resolve(key, c, Base().units).BaseValue(c);
  };
  EXPECT_NEAR(base("bodies.vehicle.mass"), 10.0, 10 * kRelRoundTrip);
  EXPECT_NEAR(base("bodies.drogue.drag_area"), 10.0, 10 * kRelRoundTrip);  // the reefed start
  EXPECT_NEAR(base("links.riser.stiffness"), 300.0, 300 * kRelRoundTrip);
  // A table's stiffness: its first-segment slope load₁ / (strain₁ L0) = 100 / (0.1 · 10).
  EXPECT_NEAR(base("links.bridle.stiffness"), 100.0, 100 * kRelRoundTrip);
  EXPECT_NEAR(base("risers.line.stiffness"), 50.0, 50 * kRelRoundTrip);
  EXPECT_NEAR(base("events.deploy.value"), 900.0, 900 * kRelRoundTrip);
  EXPECT_EQ(base("events.disreef.delay"), 1.0);
  EXPECT_NEAR(base("events.disreef.drag_area"), 30.0, 30 * kRelRoundTrip);  // the full CdS
}

TEST(SequenceOverlay, StiffnessScalesTheWholeTable) {
  const mb::LinkLaw law = Applied("links.bridle.stiffness", 150.0).initial.links[0].law;
  const mb::LinkLaw& was = Base().sequence.initial.links[0].law;
  ASSERT_EQ(law.load_N.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(law.load_N[i], was.load_N[i] * 1.5, was.load_N[i] * 1.5 * kRelRoundTrip);
    EXPECT_EQ(law.strain[i], was.strain[i]);
  }
}

TEST(SequenceOverlay, RestLengthAppliesBeforeStiffnessWhateverTheOrder) {
  const sequence::SequenceCase& c = Base().sequence;
  const std::vector<SequenceOverlayTarget> stiffness_first =
      ResolveSequenceTargets({"links.bridle.stiffness", "links.bridle.rest_length"}, c, Base().units);
  const std::vector<SequenceOverlayTarget> length_first =
      ResolveSequenceTargets({"links.bridle.rest_length", "links.bridle.stiffness"}, c, Base().units);
  const mb::LinkLaw a = ApplySequenceTargets(c, stiffness_first, {400.0, 40.0}).initial.links[0].law;
  const mb::LinkLaw b = ApplySequenceTargets(c, length_first, {40.0, 400.0}).initial.links[0].law;
  EXPECT_EQ(a.load_N, b.load_N);
  EXPECT_EQ(a.rest_length_m, b.rest_length_m);
  // k = load₁ / (strain₁ L0) is the stiffness drawn at the sample's own rest length.
  const double k = a.load_N[1] / (a.strain[1] * a.rest_length_m);
  EXPECT_NEAR(k, 400 * kLbf / kFt, 400 * kLbf / kFt * kRelRoundTrip);
  // NaN leaves the base's value.
  const mb::LinkLaw kept = ApplySequenceTargets(c, length_first, {std::nan(""), 400.0}).initial.links[0].law;
  EXPECT_EQ(kept.rest_length_m, c.initial.links[0].law.rest_length_m);
}

TEST(SequenceOverlay, LinearLawKeepsItsStiffnessOverRestLength) {
  const mb::LinkLaw law = ActionOf(Applied("links.riser.rest_length", 40.0), "deploy", 1).link.law;
  ASSERT_EQ(law.form, mb::LinkLaw::Form::kLinear);
  EXPECT_EQ(law.stiffness_N_per_m, ActionOf(Base().sequence, "deploy", 1).link.law.stiffness_N_per_m);
  EXPECT_NEAR(ActionOf(Applied("links.riser.stiffness", 400.0), "deploy", 1).link.law.stiffness_N_per_m,
              400 * kLbf / kFt, 400 * kLbf / kFt * kRelRoundTrip);
}

TEST(SequenceOverlay, RefusesWhatTheBaseLacks) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bodies.main.mass", "bodies.main.mass: the base case has no body \"main\""},
      {"links.mainline.damping", "links.mainline.damping: the base case has no link \"mainline\""},
      {"links.heavy.damping", "(it is a riser: \"risers.heavy.damping\")"},
      {"risers.riser.mass_per_length", "the base case has no riser \"riser\""},
      {"events.main.value", "events.main.value: the base case has no event \"main\""},
      {"events.stretch.value", "event \"stretch\"'s trigger (line_stretch) has no value"},
      {"events.disreef.value", "(its delay: \"events.disreef.delay\")"},
      {"events.deploy.delay", "event \"deploy\"'s trigger is not `after` an event: no delay"},
      {"events.deploy.drag_area", "event \"deploy\" has 0 set_drag_area actions"},
      {"inflation.TR1", "inflation.TR1: not a key of a sequence case"},
  };
  for (const auto& [key, message] : cases) {
    EXPECT_NE(ResolveError(key).find(message), std::string::npos) << key << ": " << ResolveError(key);
  }
}

TEST(SequenceOverlay, RefusesValuesFailingTheirCheck) {
  const auto error = [](const std::string& key, double value) {
    try {
      Applied(key, value);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("bodies.vehicle.mass", 0.0), "bodies.vehicle.mass = 0: must be positive");
  EXPECT_EQ(error("links.riser.damping", -1.0), "links.riser.damping = -1: must not be negative");
  EXPECT_EQ(error("events.qbar.value", -5.0), "events.qbar.value = -5: must be positive");
  EXPECT_NE(error("links.riser.stiffness", 1e11).find("is beyond"), std::string::npos);
  // A table scaled past the cap: its last load 500 lbf × 1e10 / 100 = 5e10 lbf.
  EXPECT_NE(error("links.bridle.stiffness", 1e10).find("makes a load"), std::string::npos)
      << error("links.bridle.stiffness", 1e10);
  EXPECT_EQ(error("events.deploy.value", -50.0), "");  // an altitude may be below the datum
}

}  // namespace
}  // namespace drogue::core::sweep

namespace drogue::core::sweep {
namespace {

// A body or link with the 1974 laws takes its items from [case_1974], which no sweep key
// reaches: the key is refused, not applied to fields those laws do not read.
TEST(SequenceOverlay, RefusesKeysOfThe1974PairsBodiesAndLink) {
  const io::SequenceCaseFile file =
      io::ReadSequenceFile(std::string(DROGUE_DATA_DIR) + "/sequences/sample_drogue_1974.toml");
  const auto error = [&](const std::string& key) {
    try {
      SequenceOverlayTarget::Resolve(key, file.sequence, file.units);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("bodies.booster.mass").find("body \"booster\" has the 1974 laws (law_1974)"),
            std::string::npos);
  EXPECT_NE(error("bodies.drogue.mass").find("body \"drogue\" has the 1974 laws (law_1974)"),
            std::string::npos);
  EXPECT_NE(error("links.tether.damping").find("link \"tether\" has the 1974 laws (law_1974)"),
            std::string::npos);
}

}  // namespace
}  // namespace drogue::core::sweep
