// Tests the TOML reader of a sequence case (core/io/toml_sequence.h): every value read in
// SI as the file gives it, the English units converted by the case-unit factors, and each
// class of malformed input refused with a message naming the key and the value; the pair
// reader refuses a sequence case.
#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "tests/core/io/sequence_case_text.h"

#include "core/io/toml_case.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::GravityData;
using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace mb = multibody;
using units::Dimension;
using units::UnitSystem;

const std::string kCase = R"(title = "READER TEST"
units = "metric"
[environment]
gravity = "constant"
g = 9.81
[sequence]
t_end = 10.0
output_interval = 0.1
floor_altitude = 5.0

[[bodies]]
name = "booster"
kind = "rigid"
mass = 1000.0
inertia = [[100.0, 0.0, 0.0], [0.0, 2000.0, 0.0], [0.0, 0.0, 2000.0]]
drag_area = 3.0
[bodies.initial]
position = [0.0, 0.0, 3000.0]
velocity = [10.0, 0.0, -50.0]
quaternion = [1.0, 0.0, 0.0, 0.0]
rates = [0.0, 10.0, 0.0]

[[bodies]]
name = "pilot"
kind = "point"
mass = 2.0
drag_area = 1.5
[bodies.initial]
position = [0.0, 0.0, 3010.0]
velocity = [10.0, 0.0, -50.0]

[[links]]
name = "bridle"
a = { body = "booster", point = [5.0, 0.0, 0.0] }
b = { body = "pilot" }
rest_length = 20.0
stiffness = 4000.0
damping = 50.0

[[events]]
name = "stretch"
trigger = { line_stretch = "bridle" }
[[events.actions]]
type = "add_body"
body = { name = "drogue", kind = "point", mass = 20.0, drag_area = 40.0, reefed_drag_area = 10.0 }
at = { body = "booster", point = [5.0, 0.0, 0.0] }
offset = [0.0, 0.0, 1.0]
[[events.actions]]
type = "add_link"
link = { name = "drogue_line", a = { body = "booster", point = [5.0, 0.0, 0.0] }, b = { body = "drogue" }, rest_length = 30.0, strain = [0.0, 0.1, 0.2], load = [0.0, 1000.0, 3000.0] }
[[events.actions]]
type = "release_link"
link = "bridle"

[[events]]
name = "disreef"
trigger = { after = "stretch", delay = 2.0 }
[[events.actions]]
type = "set_drag_area"
body = "drogue"
fill_time = 0.5

[[events]]
name = "low"
trigger = { altitude = 1000.0, body = "booster" }
[[events.actions]]
type = "remove_body"
body = "pilot"
[[events.actions]]
type = "add_riser"
riser = { name = "riser", a = { body = "booster" }, b = { body = "drogue" }, rest_length = 40.0, stiffness = 9000.0, mass_per_length = 0.5, beads = 3, drag_coefficient = 1.1, diameter = 0.05 }

[[events]]
name = "slow"
trigger = { dynamic_pressure = 500.0, body = "booster", direction = "falling" }
[[events.actions]]
type = "set_drag_area"
body = "booster"
drag_area = 1.0

[[events]]
name = "clock"
trigger = { time = 8.0 }
[[events.actions]]
type = "remove_body"
body = "drogue"
)";

SequenceCaseFile Read(const std::string& text) { return test::ReadSequenceText(text); }

std::string Error(const std::string& text) { return test::SequenceTextError(text); }

/// kCase with `from` replaced by `to`; `from` must occur.
std::string With(const std::string& from, const std::string& to, std::string text = kCase) {
  return test::Replaced(from, to, std::move(text));
}

TEST(TomlSequence, ReadsEveryItemInSi) {
  const SequenceCaseFile f = Read(kCase);
  const sequence::SequenceCase& s = f.sequence;
  EXPECT_EQ(f.units, UnitSystem::kMetric);
  EXPECT_EQ(s.title, "READER TEST");
  EXPECT_EQ(s.t0_s, 0.0);
  EXPECT_EQ(s.t_end_s, 10.0);
  EXPECT_EQ(s.output_interval_s, 0.1);
  EXPECT_EQ(s.floor_altitude_m, 5.0);
  EXPECT_EQ(s.initial.gravity.law, GravityData::Law::kConstant);
  EXPECT_EQ(s.initial.gravity.g, 9.81);

  ASSERT_EQ(s.initial.nodes.size(), 2u);
  ASSERT_EQ(s.initial_state.size(), 2u);
  const mb::Node& booster = s.initial.nodes[0];
  EXPECT_EQ(booster.name, "booster");
  EXPECT_EQ(booster.kind, mb::Node::Kind::kRigidBody);
  EXPECT_EQ(booster.mass_kg, 1000.0);
  EXPECT_EQ(booster.I_Bcm_B(1, 1), 2000.0);
  EXPECT_EQ(booster.aero.kind, mb::NodeAero::Kind::kDragArea);
  EXPECT_EQ(booster.aero.drag_area.At(0.0), 3.0);
  EXPECT_EQ(s.initial_state[0].p_IBcm_I.z(), 3000.0);
  EXPECT_EQ(s.initial_state[0].v_IBcm_I.x(), 10.0);
  EXPECT_EQ(s.initial_state[0].q_IB.w(), 1.0);
  constexpr double kDegreeRounding = 1e-15;  // 10 deg/s × π/180 in one product
  EXPECT_NEAR(s.initial_state[0].w_IB_B.y(), 10.0 * M_PI / 180.0, kDegreeRounding);
  const mb::Node& pilot = s.initial.nodes[1];
  EXPECT_EQ(pilot.kind, mb::Node::Kind::kPointMass);
  EXPECT_EQ(s.initial_state[1].p_IBcm_I.z(), 3010.0);

  ASSERT_EQ(s.initial.links.size(), 1u);
  const mb::Link& bridle = s.initial.links[0];
  EXPECT_EQ(bridle.name, "bridle");
  EXPECT_EQ(bridle.a.node, 0);
  EXPECT_EQ(bridle.b.node, 1);
  EXPECT_EQ(bridle.a.p_BcmQ_B.x(), 5.0);
  EXPECT_EQ(bridle.law.rest_length_m, 20.0);
  EXPECT_EQ(bridle.law.damping_Ns_per_m, 50.0);
  EXPECT_EQ(bridle.law.form, mb::LinkLaw::Form::kLinear);
  EXPECT_EQ(bridle.law.stiffness_N_per_m, 4000.0);
  EXPECT_EQ(s.events[0].actions[1].link.law.form, mb::LinkLaw::Form::kTable);

  ASSERT_EQ(s.events.size(), 5u);
  const sequence::Event& stretch = s.events[0];
  EXPECT_EQ(stretch.trigger.kind, sequence::Trigger::Kind::kLinkStretch);
  EXPECT_EQ(stretch.trigger.link, "bridle");
  ASSERT_EQ(stretch.actions.size(), 3u);
  const sequence::Action& add = stretch.actions[0];
  EXPECT_EQ(add.kind, sequence::Action::Kind::kAddNode);
  EXPECT_EQ(add.node.name, "drogue");
  EXPECT_EQ(add.node.mass_kg, 20.0);
  EXPECT_EQ(add.node.aero.drag_area.At(0.0), 10.0);  // starts reefed
  EXPECT_EQ(add.at_node, "booster");
  EXPECT_EQ(add.at_point_B.x(), 5.0);
  EXPECT_EQ(add.offset_I.z(), 1.0);
  EXPECT_TRUE(add.attitude_from_host);
  const sequence::Action& line = stretch.actions[1];
  EXPECT_EQ(line.kind, sequence::Action::Kind::kAddLink);
  EXPECT_EQ(line.end_a_node, "booster");
  EXPECT_EQ(line.end_b_node, "drogue");
  EXPECT_EQ(line.link.law.strain, (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(line.link.law.load_N, (std::vector<double>{0.0, 1000.0, 3000.0}));
  EXPECT_EQ(stretch.actions[2].kind, sequence::Action::Kind::kRemoveLink);
  EXPECT_EQ(stretch.actions[2].name, "bridle");

  const sequence::Event& disreef = s.events[1];
  EXPECT_EQ(disreef.trigger.kind, sequence::Trigger::Kind::kAfterEvent);
  EXPECT_EQ(disreef.trigger.event, "stretch");
  EXPECT_EQ(disreef.trigger.delay_s, 2.0);
  EXPECT_EQ(disreef.actions[0].kind, sequence::Action::Kind::kSetDragArea);
  EXPECT_EQ(disreef.actions[0].drag_area_m2, 40.0);  // no value: the body's full drag_area
  EXPECT_EQ(disreef.actions[0].fill_s, 0.5);

  const sequence::Event& low = s.events[2];
  EXPECT_EQ(low.trigger.kind, sequence::Trigger::Kind::kAltitude);
  EXPECT_EQ(low.trigger.node, "booster");
  EXPECT_EQ(low.trigger.value, 1000.0);
  EXPECT_EQ(low.actions[0].kind, sequence::Action::Kind::kRemoveNode);
  const sequence::Action& riser = low.actions[1];
  EXPECT_EQ(riser.kind, sequence::Action::Kind::kAddRiser);
  EXPECT_EQ(riser.riser.bead_count, 3);
  EXPECT_EQ(riser.riser.mass_per_length_kg_per_m, 0.5);
  EXPECT_EQ(riser.riser.drag_coefficient, 1.1);
  EXPECT_EQ(riser.riser.diameter_m, 0.05);

  const sequence::Trigger& slow = s.events[3].trigger;
  EXPECT_EQ(slow.kind, sequence::Trigger::Kind::kDynamicPressure);
  EXPECT_EQ(slow.value, 500.0);
  EXPECT_EQ(slow.direction, -1);
  EXPECT_EQ(s.events[3].actions[0].drag_area_m2, 1.0);
  EXPECT_EQ(s.events[4].trigger.kind, sequence::Trigger::Kind::kTime);
  EXPECT_EQ(s.events[4].trigger.value, 8.0);
}

TEST(TomlSequence, EnglishUnitsConvertByTheCaseFactors) {
  std::string text = With("units = \"metric\"", "units = \"english\"");
  text = With("g = 9.81", "g = 32.174", text);
  const sequence::SequenceCase s = Read(text).sequence;
  const auto f = [](Dimension d) { return units::ToSiFactor(d, UnitSystem::kEnglish); };
  EXPECT_EQ(s.initial.nodes[0].mass_kg, 1000.0 * f(Dimension::kMass));
  EXPECT_EQ(s.initial.nodes[0].I_Bcm_B(1, 1), 2000.0 * f(Dimension::kInertia));
  EXPECT_EQ(s.initial.nodes[0].aero.drag_area.At(0.0), 3.0 * f(Dimension::kArea));
  EXPECT_EQ(s.initial_state[0].p_IBcm_I.z(), 3000.0 * f(Dimension::kLength));
  EXPECT_EQ(s.initial.gravity.g, 32.174 * f(Dimension::kAcceleration));
  EXPECT_EQ(s.initial.links[0].law.damping_Ns_per_m, 50.0 * f(Dimension::kDamping));
  EXPECT_EQ(s.initial.links[0].law.stiffness_N_per_m, 4000.0 * f(Dimension::kStiffness));
  EXPECT_EQ(s.floor_altitude_m, 5.0 * f(Dimension::kLength));
  EXPECT_EQ(s.events[2].trigger.value, 1000.0 * f(Dimension::kLength));
  EXPECT_EQ(s.events[3].trigger.value, 500.0 * f(Dimension::kPressure));
  EXPECT_EQ(s.events[0].actions[1].link.law.load_N[2], 3000.0 * f(Dimension::kForce));
  EXPECT_EQ(s.events[2].actions[1].riser.mass_per_length_kg_per_m,
            0.5 * f(Dimension::kMass) / f(Dimension::kLength));
  EXPECT_EQ(s.events[0].actions[0].offset_I.z(), 1.0 * f(Dimension::kLength));
}

TEST(TomlSequence, EulerAttitudeOfAnAddedRigidBodyAndItsInitialState) {
  std::string text = With("quaternion = [1.0, 0.0, 0.0, 0.0]", "euler = [0.0, 90.0, 0.0]");
  text = With("body = { name = \"drogue\", kind = \"point\", mass = 20.0,",
              "euler = [0.0, 90.0, 0.0]\nbody = { name = \"drogue\", kind = \"rigid\", inertia = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], mass = 20.0,",
              text);
  const sequence::SequenceCase s = Read(text).sequence;
  // θ = 90° nose up: the body X axis along inertial Z.
  constexpr double kRotationRounding = 1e-15;
  const Eigen::Vector3d x_I = s.initial_state[0].q_IB * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x_I.z(), 1.0, kRotationRounding);
  const sequence::Action& add = s.events[0].actions[0];
  EXPECT_FALSE(add.attitude_from_host);
  EXPECT_NEAR((add.q_IB * Eigen::Vector3d::UnitX()).z(), 1.0, kRotationRounding);
}

TEST(TomlSequence, InitialRisersAreLeftToTheRunToExpand) {
  const std::string riser = R"(
[[risers]]
name = "tether"
a = { body = "booster", point = [-5.0, 0.0, 0.0] }
b = { body = "pilot" }
rest_length = 12.0
strain = [0.0, 0.5]
load = [0.0, 600.0]
damping = 3.0
mass_per_length = 0.25
beads = 4
)";
  const sequence::SequenceCase s = Read(With("[[events]]\nname = \"stretch\"", riser + "[[events]]\nname = \"stretch\"")).sequence;
  ASSERT_EQ(s.initial_risers.size(), 1u);
  const mb::Riser& r = s.initial_risers[0];
  EXPECT_EQ(r.name, "tether");
  EXPECT_EQ(r.a.node, 0);
  EXPECT_EQ(r.b.node, 1);
  EXPECT_EQ(r.a.p_BcmQ_B.x(), -5.0);
  EXPECT_EQ(r.law.rest_length_m, 12.0);
  EXPECT_EQ(r.law.load_N.back(), 600.0);
  EXPECT_EQ(r.law.damping_Ns_per_m, 3.0);
  EXPECT_EQ(r.mass_per_length_kg_per_m, 0.25);
  EXPECT_EQ(r.bead_count, 4);
  EXPECT_EQ(r.drag_coefficient, 0.0);
  EXPECT_EQ(s.initial.links.size(), 1u);  // the bridle only: the riser is not a plain link
}

TEST(TomlSequence, ThePairReaderRefusesASequenceCase) {
  try {
    ParseTomlCase(kCase, ".", "case.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml: is a sequence case"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("only `drogue run` runs it"), std::string::npos) << e.what();
  }
}

struct Refusal {
  const char* from;
  const char* to;
  const char* message;
};

// One edit per class of malformed input; each message names the key and the value.
const Refusal kRefusals[] = {
    {"units = \"metric\"", "units = \"si\"", "case.toml: units = \"si\" must be \"english\" or \"metric\""},
    {"title = \"READER TEST\"", "title = \"\\u0001\"", "title = "},
    {"[sequence]\nt_end = 10.0", "[sequenc]\nt_end = 10.0", "case.toml: sequence is missing (t_end, output_interval)"},
    {"t_end = 10.0", "t_end = 0.0", "sequence.t_end = 0 must be greater than 0"},
    {"output_interval = 0.1", "output_interval = -0.1", "sequence.output_interval = -0.1 must be greater than 0"},
    {"floor_altitude = 5.0", "floor_altitude = \"x\"", "sequence.floor_altitude = \"x\" is not a number"},
    {"output_interval = 0.1", "output_interval = 0.1\nt_stop = 3.0", "sequence.t_stop is not a known key in [sequence]"},
    {"g = 9.81", "g = 9.81\nwinds = 1", "environment.winds is not a known key"},
    {"kind = \"rigid\"", "kind = \"solid\"", "bodies[1].kind = \"solid\" must be \"rigid\" | \"point\""},
    {"name = \"booster\"", "name = \"boo ster\"", "bodies[1].name = \"boo ster\" must be 1 to 40 letters"},
    {"name = \"pilot\"", "name = \"booster\"", "bodies[2].name = \"booster\" is already the name of a body"},
    {"mass = 2.0", "mass = -2.0", "bodies[2].mass = -2 must be positive"},
    {"mass = 2.0", "mass = 2.0\ninertia = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]", "bodies[2].inertia is not used for a point mass"},
    {"inertia = [[100.0, 0.0, 0.0], [0.0, 2000.0, 0.0], [0.0, 0.0, 2000.0]]", "", "bodies[1].inertia is missing"},
    {"inertia = [[100.0, 0.0, 0.0], [0.0, 2000.0, 0.0], [0.0, 0.0, 2000.0]]", "inertia = [[100.0, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 2000.0]]", "bodies[1].inertia = [[100, 0, 0], [0, 20, 0], [0, 0, 2000]] has principal moments"},
    {"drag_area = 1.5", "drag_area = -1.5", "bodies[2].drag_area = -1.5 must not be less than 0"},
    {"reefed_drag_area = 10.0", "reefed_drag_area = 50.0", "events[1].actions[1].body.reefed_drag_area = 50 exceeds drag_area = 40"},
    {"drag_area = 1.5", "reefed_drag_area = 1.5", "bodies[2].reefed_drag_area is not used without drag_area"},
    {"drag_area = 3.0", "drag_area = 3.0\n[bodies.forebody_aero]\nS = 1.0", "bodies[1].drag_area and bodies[1].forebody_aero are both given"},
    {"drag_area = 1.5", "forebody_aero = { S = 1.0 }", "bodies[2].forebody_aero is given for a point mass"},
    {"velocity = [10.0, 0.0, -50.0]\nquaternion", "velocity = [10.0, -50.0]\nquaternion", "bodies[1].initial.velocity has 2 entries, expected 3"},
    {"quaternion = [1.0, 0.0, 0.0, 0.0]", "quaternion = [1.0, 0.1, 0.0, 0.0]", "bodies[1].initial.quaternion = [1, 0.1, 0, 0] has norm"},
    {"quaternion = [1.0, 0.0, 0.0, 0.0]", "", "bodies[1].initial.quaternion or bodies[1].initial.euler is missing"},
    {"position = [0.0, 0.0, 3010.0]", "position = [0.0, 0.0, 3010.0]\nrates = [0.0, 0.0, 0.0]", "bodies[2].initial.rates is not used for a point mass"},
    {"b = { body = \"pilot\" }", "b = { body = \"pilot\", point = [1.0, 0.0, 0.0] }", "links[1].b.point must be [0, 0, 0] (or absent): pilot is a point mass"},
    {"b = { body = \"pilot\" }", "b = { body = \"drogue\" }", "links[1].b.body = \"drogue\" is not one of the [[bodies]]"},
    {"b = { body = \"pilot\" }", "b = { bod = \"pilot\" }", "links[1].b.body is missing"},
    {"rest_length = 20.0", "rest_length = 0.0", "links[1].rest_length = 0 must be greater than 0"},
    {"stiffness = 4000.0\ndamping = 50.0", "damping = 50.0", "links[1].stiffness or links[1].strain and load is missing"},
    {"stiffness = 4000.0", "stiffness = 4000.0\nstrain = [0.0, 1.0]", "links[1].stiffness and links[1].strain/load are both given"},
    {"damping = 50.0", "damping = -50.0", "links[1].damping = -50 must not be less than 0"},
    {"strain = [0.0, 0.1, 0.2]", "strain = [0.01, 0.1, 0.2]", "strain[1] = 0.01 must be 0"},
    {"strain = [0.0, 0.1, 0.2]", "strain = [0.0, 0.2, 0.1]", "strain not increasing at entry 3 (0.1 after 0.2)"},
    {"load = [0.0, 1000.0, 3000.0]", "load = [0.0, 1000.0]", "link.load has 2 entries but strain has 3"},
    {"name = \"drogue_line\"", "name = \"bridle\"", "events[1].actions[2].link.name = \"bridle\" is already the name of a link or riser"},
    {"beads = 3", "beads = 2.5", "riser.beads = 2.5 must be a whole number from 0 to 1000"},
    {"beads = 3", "beads = 1e9", "riser.beads = 1000000000 must be a whole number from 0 to 1000"},
    {"mass_per_length = 0.5", "mass_per_length = 0.0", "riser.mass_per_length = 0 but beads = 3: beads need a riser with mass"},
    {"beads = 3, drag_coefficient", "beads = 0, drag_coefficient", "riser.drag_coefficient is given but beads = 0"},
    {"drag_coefficient = 1.1, diameter = 0.05", "drag_coefficient = 1.1", "riser.diameter is missing"},
    {"trigger = { line_stretch = \"bridle\" }", "trigger = { }", "events[1].trigger has none of time, altitude"},
    {"trigger = { line_stretch = \"bridle\" }", "trigger = { line_stretch = \"bridle\", time = 1.0 }", "events[1].trigger has both time and line_stretch"},
    {"trigger = { line_stretch = \"bridle\" }", "trigger = { line_stretch = \"bridl\" }", "events[1].trigger.line_stretch = \"bridl\" is not the name of any link or riser"},
    {"body = \"booster\", direction = \"falling\"", "body = \"booster\", direction = \"down\"", "events[4].trigger.direction = \"down\" must be \"rising\" | \"falling\""},
    {"body = \"booster\", direction = \"falling\"", "body = \"booster\"", "events[4].trigger.direction is missing"},
    {"dynamic_pressure = 500.0", "dynamic_pressure = 0.0", "events[4].trigger.dynamic_pressure = 0 must be greater than 0"},
    {"altitude = 1000.0, body = \"booster\"", "altitude = 1000.0, body = \"boster\"", "events[3].trigger.body = \"boster\" is not the name of any body"},
    {"altitude = 1000.0, body = \"booster\"", "altitude = 1000.0", "events[3].trigger.body is missing"},
    {"after = \"stretch\", delay = 2.0", "after = \"strech\", delay = 2.0", "events[2].trigger.after = \"strech\" is not the name of any event"},
    {"after = \"stretch\", delay = 2.0", "after = \"disreef\"", "events[2].trigger.after = \"disreef\" makes a cycle"},
    {"delay = 2.0", "delay = -2.0", "events[2].trigger.delay = -2 must not be less than 0"},
    {"name = \"clock\"", "name = \"low\"", "events[5].name = \"low\" is already the name of an event"},
    {"type = \"release_link\"", "type = \"cut_link\"", "events[1].actions[3].type = \"cut_link\" must be \"add_body\" | \"add_link\""},
    {"link = \"bridle\"", "link = \"bridl\"", "events[1].actions[3].link = \"bridl\" is not the name of any link or riser"},
    {"type = \"remove_body\"\nbody = \"pilot\"", "type = \"remove_body\"\nbody = \"pilo\"", "events[3].actions[1].body = \"pilo\" is not the name of any body"},
    {"body = \"booster\"\ndrag_area = 1.0", "body = \"pilot\"\ndrag_area = 1.0\nfill_time = -1.0", "events[4].actions[1].fill_time = -1 must not be less than 0"},
    {"body = \"drogue\"\nfill_time", "body = \"nobody\"\nfill_time", "events[2].actions[1].body = \"nobody\" is not the name of a body with a drag_area"},
    {"at = { body = \"booster\", point = [5.0, 0.0, 0.0] }\noffset", "at = { body = \"booster\", point = [5.0, 0.0, 0.0] }\nquaternion = [1.0, 0.0, 0.0, 0.0]\noffset", "events[1].actions[1].quaternion is not used for a point mass"},
    {"mass = 20.0, drag_area = 40.0", "mass = 20.0, initial = { position = [0.0, 0.0, 0.0] }, drag_area = 40.0", "events[1].actions[1].body.initial is not used for a body an event adds"},
    {"[[events.actions]]\ntype = \"remove_body\"\nbody = \"drogue\"", "", "events[5].actions is missing"},
    {"[[events.actions]]\ntype = \"add_body\"", "[[events.actions]]\ntype = \"add_body\"\nhost = 1", "events[1].actions[1].host is not a known key"},
    {"mass = 1000.0", "mass = 1e11", "bodies[1].mass = 100000000000 is beyond"},
    // Issue 22 item 2: the deployment keys.
    {"offset = [0.0, 0.0, 1.0]", "offset = [0.0, 0.0, 1.0]\ncarried = \"yes\"", "events[1].actions[1].carried = \"yes\" must be true or false"},
    {"type = \"add_riser\"", "type = \"add_riser\"\ncarried_by = \"boster\"", "events[3].actions[2].carried_by = \"boster\" is not the name of any body"},
    {"link = \"bridle\"", "link = \"bridle\"\nkept_by = \"nobody\"", "events[1].actions[3].kept_by = \"nobody\" is not the name of any body"},
    {"stiffness = 4000.0", "stiffness = 4000.0\nextrapolate = true", "links[1].extrapolate applies to a strain/load table only"},
    {"load = [0.0, 1000.0, 3000.0]", "load = [0.0, 1000.0, 3000.0], extrapolate = \"yes\"", "link.extrapolate = \"yes\" must be true or false"},
};

TEST(TomlSequence, DeploymentKeysAreRead) {
  const sequence::SequenceCase s =
      Read(With("type = \"add_riser\"", "type = \"add_riser\"\ncarried_by = \"booster\"",
                With("offset = [0.0, 0.0, 1.0]", "offset = [0.0, 0.0, 1.0]\ncarried = true",
                     With("link = \"bridle\"", "link = \"bridle\"\nkept_by = \"booster\""))))
          .sequence;
  EXPECT_TRUE(s.events[0].actions[0].carried);
  EXPECT_EQ(s.events[0].actions[2].kept_by, "booster");
  EXPECT_EQ(s.events[2].actions[1].carried_by, "booster");
  EXPECT_FALSE(Read(kCase).sequence.events[0].actions[0].carried);  // default: new mass
}

TEST(TomlSequence, ATableLawExtrapolatesOnlyWhenTheCaseSaysSo) {
  // issue 22 item 6: past its last point a table stops the run unless extrapolate = true.
  const auto drogue_line = [](const SequenceCaseFile& f) {
    for (const sequence::Event& e : f.sequence.events) {
      for (const sequence::Action& a : e.actions) {
        if (a.kind == sequence::Action::Kind::kAddLink) return a.link.law;
      }
    }
    ADD_FAILURE() << "no add_link";
    return mb::LinkLaw{};
  };
  EXPECT_FALSE(drogue_line(Read(kCase)).extrapolate);
  EXPECT_TRUE(drogue_line(Read(With("load = [0.0, 1000.0, 3000.0]",
                                     "load = [0.0, 1000.0, 3000.0], extrapolate = true")))
                  .extrapolate);
}

TEST(TomlSequence, EveryMalformedItemIsRefusedNamingTheKeyAndValue) {
  for (const Refusal& r : kRefusals) {
    const std::string message = Error(With(r.from, r.to));
    EXPECT_NE(message.find(r.message), std::string::npos) << "edit " << r.from << " -> " << r.to << "\n got: " << message;
  }
}

// Issue 24: an 'after' chain listed before the event that names an unknown event
// ("disreef" after "stretch", made to follow "disreef", which follows "nope") was followed
// through the unknown name, a read past the end of the events (valgrind: invalid read in
// CheckReferences) behind the normal message; now every 'after' name is checked first.
TEST(TomlSequence, AnAfterChainEndingAtAnUnknownEventIsRefusedBeforeItIsFollowed) {
  std::string text = With("trigger = { line_stretch = \"bridle\" }", "trigger = { after = \"disreef\" }");
  text = With("after = \"stretch\", delay = 2.0", "after = \"nope\", delay = 2.0", text);
  const std::string message = Error(text);
  EXPECT_NE(message.find("case.toml: events[2].trigger.after = \"nope\" is not the name of any event"),
            std::string::npos) << message;
}

TEST(TomlSequence, NoBodiesAndNoSequenceTable) {
  EXPECT_NE(Error("title = \"X\"\nunits = \"metric\"\n[sequence]\nt_end = 1.0\noutput_interval = 0.1\n")
                .find("case.toml: bodies is missing"),
            std::string::npos);
  const std::string no_sequence = With("[sequence]\nt_end = 10.0\noutput_interval = 0.1\nfloor_altitude = 5.0\n", "");
  EXPECT_NE(Error(no_sequence).find("case.toml: sequence is missing"), std::string::npos) << Error(no_sequence);
  EXPECT_NE(Error("title = \"X\"\nunits = \"metric\"\n").find("not a sequence case"), std::string::npos);
}

}  // namespace
}  // namespace drogue::core::io
