// A bad sequence fails before its first row, with a message naming the event, the action and
// the name or value.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "core/sequence/sequence_validation.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::sequence::Event;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceRow;
using drogue::core::sequence::Trigger;
using drogue::core::sequence::ValidateSequence;

namespace drogue::core::multibody {
namespace {

using seqtest::At;
using seqtest::ExpectInputError;

SequenceCase Good() {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("booster", 100.0), seqtest::PointMass("pilot", 1.0)};
  c.initial.links = {seqtest::Spring("pilot_line", 0, 1, 5.0, 1e3)};
  c.initial_state = {At({0.0, 0.0, 1000.0}, Eigen::Vector3d::Zero()),
                     At({1.0, 0.0, 1000.0}, Eigen::Vector3d::Zero())};
  c.t_end_s = 1.0;
  Event stretch;
  stretch.name = "line_stretch";
  stretch.trigger.kind = Trigger::Kind::kLinkStretch;
  stretch.trigger.link = "pilot_line";
  const Action add = seqtest::AddPointMass("drogue", 5.0, "booster");
  Action link;
  link.kind = Action::Kind::kAddLink;
  link.link = seqtest::Spring("drogue_line", -1, -1, 5.0, 1e3);
  link.end_a_node = "booster";
  link.end_b_node = "drogue";
  stretch.actions = {add, link};
  Event release;
  release.name = "release";
  release.trigger.kind = Trigger::Kind::kAfterEvent;
  release.trigger.event = "line_stretch";
  release.trigger.delay_s = 0.5;
  Action cut;
  cut.kind = Action::Kind::kRemoveLink;
  cut.name = "drogue_line";
  release.actions = {cut};
  c.events = {stretch, release};
  return c;
}

TEST(SequenceValidation, AGoodCasePasses) { EXPECT_NO_THROW(ValidateSequence(Good())); }

TEST(SequenceValidation, UnknownNamesInTriggersAndActions) {
  SequenceCase c = Good();
  c.events[0].trigger.link = "pilot_lin";
  ExpectInputError([&] { ValidateSequence(c); },
                   {"event 'line_stretch'", "unknown link 'pilot_lin'"});
  c = Good();
  c.events[1].actions[0].name = "drogue_lin";
  ExpectInputError([&] { ValidateSequence(c); },
                   {"event 'release'", "action 1 (release_link)", "unknown link 'drogue_lin'"});
  c = Good();
  c.events[0].actions[1].end_b_node = "main";
  ExpectInputError([&] { ValidateSequence(c); },
                   {"event 'line_stretch'", "action 2 (add_link)", "unknown node 'main'"});
}

TEST(SequenceValidation, ANameUsedBeforeTheEventThatAddsIt) {
  // Listed in the order they can fire: the release of drogue_line before the event adding it.
  SequenceCase c = Good();
  Event early = seqtest::TimeEvent("early_release", 0.1);
  early.actions = c.events[1].actions;
  c.events.insert(c.events.begin(), early);
  ExpectInputError([&] { ValidateSequence(c); },
                   {"event 'early_release'", "unknown link 'drogue_line'"});
  // And a name used after the event that removed it.
  c = Good();
  Event late = seqtest::TimeEvent("late", 0.9);
  late.actions = c.events[1].actions;
  c.events.push_back(late);
  ExpectInputError([&] { ValidateSequence(c); }, {"event 'late'", "unknown link 'drogue_line'"});
}

TEST(SequenceValidation, TriggerValues) {
  SequenceCase c = Good();
  c.events[1].trigger.delay_s = -1.0;
  ExpectInputError([&] { ValidateSequence(c); }, {"event 'release'", "delay -1 s"});
  c = Good();
  c.events[1].trigger.delay_s = std::numeric_limits<double>::quiet_NaN();
  ExpectInputError([&] { ValidateSequence(c); }, {"event 'release'", "delay nan s"});
  c = Good();
  c.events[0].trigger = Trigger{};
  c.events[0].trigger.kind = Trigger::Kind::kAltitude;
  c.events[0].trigger.node = "booster";
  c.events[0].trigger.value = std::numeric_limits<double>::infinity();
  ExpectInputError([&] { ValidateSequence(c); }, {"event 'line_stretch'", "altitude", "inf"});
  c.events[0].trigger.kind = Trigger::Kind::kDynamicPressure;
  c.events[0].trigger.value = 100.0;
  c.events[0].trigger.direction = 0;
  ExpectInputError([&] { ValidateSequence(c); }, {"event 'line_stretch'", "direction 0"});
  c.events[0].trigger.kind = Trigger::Kind::kTime;
  c.events[0].trigger.value = -1.0;
  ExpectInputError([&] { ValidateSequence(c); }, {"event 'line_stretch'", "time trigger at -1 s"});
}

TEST(SequenceValidation, AfterEventReferences) {
  SequenceCase c = Good();
  c.events[1].trigger.event = "line_strech";
  ExpectInputError([&] { ValidateSequence(c); },
                   {"event 'release'", "unknown event 'line_strech'"});
  c = Good();
  c.events[0].trigger = Trigger{};
  c.events[0].trigger.kind = Trigger::Kind::kAfterEvent;
  c.events[0].trigger.event = "release";
  ExpectInputError([&] { ValidateSequence(c); },
                   {"cycle", "line_stretch -> release -> line_stretch"});
  c.events[0].trigger.event = "line_stretch";
  ExpectInputError([&] { ValidateSequence(c); }, {"event 'line_stretch'", "after itself"});
}

TEST(SequenceValidation, EventNamesAndCaseTimes) {
  SequenceCase c = Good();
  c.events[1].name = "line_stretch";
  ExpectInputError([&] { ValidateSequence(c); }, {"two events named 'line_stretch'"});
  c = Good();
  c.t_end_s = 0.0;
  ExpectInputError([&] { ValidateSequence(c); }, {"t_end = 0 s"});
  c = Good();
  c.output_interval_s = 0.0;
  ExpectInputError([&] { ValidateSequence(c); }, {"output interval = 0 s"});
  c = Good();
  c.initial_state.pop_back();
  ExpectInputError([&] { ValidateSequence(c); }, {"1 initial states for 2 nodes"});
}

TEST(SequenceValidation, TheRunRefusesBeforeAnyRow) {
  SequenceCase c = Good();
  c.events[1].actions[0].name = "nothing";
  long rows = 0;
  ExpectInputError([&] { RunSequence(c, SequenceOptions{}, [&](const SequenceRow&) { ++rows; }); },
                   {"event 'release'", "unknown link 'nothing'"});
  EXPECT_EQ(rows, 0);
}

}  // namespace
}  // namespace drogue::core::multibody
