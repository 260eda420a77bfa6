// Every trigger fires (issue 22, item 1): triggers with equal roots all fire, in the case's
// order, at the root; a trigger that holds when its phase begins fires at the phase start;
// `after` events chained to any of them follow; a root later in the same step is located on
// the model the earlier event left. The motions are closed-form (constant gravity, vacuum or
// constant-density air) so that every firing time is known.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::sequence::Event;
using drogue::core::sequence::EventRecord;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;
using drogue::core::sequence::Trigger;

namespace drogue::core::multibody {
namespace {

using seqtest::At;
using seqtest::kG;
using seqtest::kRho;

/// [s] A located time against its closed form: the root bracket (1e-12 s) and the rounding of
/// a root near 10³ m; 1e-9 s still fails at once for a lost, late or misplaced event.
constexpr double kEventTimeTolerance = 1e-9;
/// [s] A root located on a drag motion: DP5(4) at rtol 1e-8 integrates z to ~1e-7 m at
/// ~20 m/s, i.e. ~1e-8 s; 1e-6 s leaves room and is 10⁴ below the 0.01 s the undragged
/// (old-model) root lies earlier.
constexpr double kDragEventTimeTolerance = 1e-6;

SequenceResult RunCase(const SequenceCase& c) {
  return RunSequence(c, SequenceOptions{}, [](const SequenceRow&) {});
}

int Count(const SequenceResult& r, const std::string& name) {
  int n = 0;
  for (const EventRecord& e : r.events) n += e.name == name ? 1 : 0;
  return n;
}

double TimeOf(const SequenceResult& r, const std::string& name) {
  for (const EventRecord& e : r.events) {
    if (e.name == name) return e.time_s;
  }
  ADD_FAILURE() << "event " << name << " did not fire";
  return std::nan("");
}

Event LineStretch(const std::string& name, const std::string& link) {
  Event e;
  e.name = name;
  e.trigger.kind = Trigger::Kind::kLinkStretch;
  e.trigger.link = link;
  return e;
}

Event After(const std::string& name, const std::string& cause, double delay_s) {
  Event e;
  e.name = name;
  e.trigger.kind = Trigger::Kind::kAfterEvent;
  e.trigger.event = cause;
  e.trigger.delay_s = delay_s;
  return e;
}

Action SetDragArea(const std::string& node, double area_m2) {
  Action a;
  a.kind = Action::Kind::kSetDragArea;
  a.name = node;
  a.drag_area_m2 = area_m2;
  return a;
}

Action RemoveNode(const std::string& node) {
  Action a;
  a.kind = Action::Kind::kRemoveNode;
  a.name = node;
  return a;
}

Node Canopy(const std::string& name, double mass_kg, double drag_area_m2) {
  Node n = seqtest::PointMass(name, mass_kg);
  n.aero.kind = NodeAero::Kind::kDragArea;
  n.aero.drag_area.from_m2 = drag_area_m2;
  n.aero.drag_area.to_m2 = drag_area_m2;
  return n;
}

// A confluence in vacuum-like flight (no drag) with two identical canopies placed
// symmetrically about it (±1 m across), each on its own slack line of rest length 10 m: the
// canopies' drag pulls them back, both lines stretch at one instant, and each canopy
// disreefs 0.2 s after its own line stretch.
SequenceCase SymmetricCluster() {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("confluence", 200.0), Canopy("canopy1", 5.0, 2.0),
                     Canopy("canopy2", 5.0, 2.0)};
  const Eigen::Vector3d v(60.0, 0.0, -10.0);
  c.initial_state = {At({0.0, 0.0, 3000.0}, v), At({0.0, 1.0, 3000.0}, v),
                     At({0.0, -1.0, 3000.0}, v)};
  c.initial.links = {seqtest::Spring("lines1", 0, 1, 10.0, 5e4),
                     seqtest::Spring("lines2", 0, 2, 10.0, 5e4)};
  Event stretch1 = LineStretch("stretch1", "lines1");
  Event stretch2 = LineStretch("stretch2", "lines2");
  Event disreef1 = After("disreef1", "stretch1", 0.2);
  disreef1.actions = {SetDragArea("canopy1", 6.0)};
  Event disreef2 = After("disreef2", "stretch2", 0.2);
  disreef2.actions = {SetDragArea("canopy2", 6.0)};
  c.events = {stretch1, stretch2, disreef1, disreef2};
  c.t_end_s = 3.0;
  c.output_interval_s = 0.1;
  return c;
}

TEST(SimultaneousEvents, SymmetricClusterBothStretchAndBothDisreef) {
  const SequenceResult r = RunCase(SymmetricCluster());
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 4u);  // today's main: 2 (stretch1, disreef1)
  EXPECT_EQ(TimeOf(r, "stretch1"), TimeOf(r, "stretch2"));  // the mirror images are exact
  EXPECT_EQ(r.events[0].name, "stretch1");  // the case's order at one instant
  EXPECT_EQ(r.events[1].name, "stretch2");
  EXPECT_EQ(TimeOf(r, "disreef1"), TimeOf(r, "stretch1") + 0.2);
  EXPECT_EQ(TimeOf(r, "disreef2"), TimeOf(r, "stretch2") + 0.2);
  EXPECT_EQ(r.phases, 5);
}

TEST(SimultaneousEvents, TwoEventsOnOneLinkFireTogetherInTheCaseOrder) {
  // The two events of one line stretch set the canopy's drag area one after the other.
  SequenceCase c = SymmetricCluster();
  Event first = LineStretch("open_a", "lines1");
  first.actions = {SetDragArea("canopy1", 3.0)};
  Event second = LineStretch("open_b", "lines1");
  second.actions = {SetDragArea("canopy1", 4.0)};
  Event chained = After("after_b", "open_b", 0.0);  // delay 0: at the same instant
  c.events = {first, second, chained};
  const SequenceResult r = RunCase(c);
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 3u);  // today's main: 1 (open_a)
  EXPECT_EQ(r.events[0].name, "open_a");
  EXPECT_EQ(r.events[1].name, "open_b");
  EXPECT_EQ(r.events[2].name, "after_b");
  EXPECT_EQ(r.events[1].time_s, r.events[0].time_s);
  EXPECT_EQ(r.events[2].time_s, r.events[0].time_s);
}

TEST(SimultaneousEvents, NBodiesThroughOneAltitudeAllFire) {
  // Four bodies dropped side by side from rest at 1000 m fall through 500 m together, at
  // t = √(2·500/g).
  constexpr int kBodies = 4;
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  for (int i = 0; i < kBodies; ++i) {
    const std::string name = "body" + std::to_string(i);
    c.initial.nodes.push_back(seqtest::PointMass(name, 10.0 + i));
    c.initial_state.push_back(At({10.0 * i, 0.0, 1000.0}, {0.0, 0.0, 0.0}));
    c.events.push_back(seqtest::AltitudeEvent("low" + std::to_string(i), name, 500.0));
  }
  c.t_end_s = 12.0;
  c.output_interval_s = 0.5;
  const SequenceResult r = RunCase(c);
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), static_cast<std::size_t>(kBodies));  // today's main: 1
  for (int i = 0; i < kBodies; ++i) {
    EXPECT_EQ(r.events[static_cast<std::size_t>(i)].name, "low" + std::to_string(i));
    EXPECT_NEAR(r.events[static_cast<std::size_t>(i)].time_s, std::sqrt(2.0 * 500.0 / kG),
                kEventTimeTolerance);
  }
}

TEST(SimultaneousEvents, ATriggerThatHoldsAtItsPhaseStartFiresThere) {
  // The pack appears at t = 1 s at the host's c.g., already below its trigger altitude: it
  // fires at 1 s; and a trigger that holds at t0 fires at t0.
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("host", 100.0)};
  c.initial_state = {At({0.0, 0.0, 800.0}, {10.0, 0.0, -20.0})};
  Event add = seqtest::TimeEvent("add", 1.0);
  add.actions = {seqtest::AddPointMass("pack", 2.0, "host")};
  c.events = {add, seqtest::AltitudeEvent("pack_low", "pack", 900.0),
              seqtest::AltitudeEvent("host_low", "host", 850.0)};
  c.t_end_s = 2.0;
  const SequenceResult r = RunCase(c);
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 3u);  // today's main: 1 (add)
  EXPECT_EQ(TimeOf(r, "host_low"), 0.0);
  EXPECT_EQ(TimeOf(r, "add"), 1.0);
  EXPECT_EQ(TimeOf(r, "pack_low"), 1.0);
}

TEST(SimultaneousEvents, AnEventThatRemovesAnotherTriggersNodeStopsIt) {
  // Two bodies through 500 m; b_low is listed first (so the case is valid: ValidateSequence
  // refuses a trigger on a node an event listed before it removes). At one instant both
  // fire, b_low first. With b 1 mm higher, a_low fires first and removes b: b_low cannot fire
  // any more and the run goes on.
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("a", 10.0), seqtest::PointMass("b", 10.0)};
  c.initial_state = {At({0.0, 0.0, 1000.0}, {0.0, 0.0, 0.0}),
                     At({5.0, 0.0, 1000.0}, {0.0, 0.0, 0.0})};
  Event a_low = seqtest::AltitudeEvent("a_low", "a", 500.0);
  a_low.actions = {RemoveNode("b")};
  c.t_end_s = 12.0;
  c.events = {seqtest::AltitudeEvent("b_low", "b", 500.0), a_low};
  SequenceResult r = RunCase(c);
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 2u);  // today's main: 1 (b_low)
  EXPECT_EQ(r.events[0].name, "b_low");
  EXPECT_EQ(r.events[1].time_s, r.events[0].time_s);
  c.initial_state[1].p_IBcm_I.z() += 1e-3;
  r = RunCase(c);
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  EXPECT_EQ(Count(r, "a_low"), 1);
  EXPECT_EQ(Count(r, "b_low"), 0);
  EXPECT_EQ(r.t_final_s, 12.0);
}

TEST(SimultaneousEvents, ALaterRootInTheSameStepIsLocatedOnTheNewModel) {
  // Body b falls without drag beside a; when a passes 500 m (b with it, dropped together
  // from rest at 520 m), the event gives b a drag area. b's trigger at 499 m lies in the
  // same vacuum step; it must be located on the dragged motion,
  //   z(τ) = 500 − (v_t²/g)·[ln cosh(gτ/v_t + α) − ln cosh α],  α = atanh(v_A/v_t),
  // not at the vacuum root 0.01 s earlier.
  constexpr double kMass = 1.0, kArea = 0.01;
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("a", 10.0), Canopy("b", kMass, 0.0)};
  c.initial_state = {At({0.0, 0.0, 520.0}, {0.0, 0.0, 0.0}),
                     At({5.0, 0.0, 520.0}, {0.0, 0.0, 0.0})};
  Event a_low = seqtest::AltitudeEvent("a_low", "a", 500.0);
  a_low.actions = {SetDragArea("b", kArea)};
  c.events = {a_low, seqtest::AltitudeEvent("b_low", "b", 499.0)};
  c.t_end_s = 3.0;
  c.output_interval_s = 1.0;
  const SequenceResult r = RunCase(c);
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 2u);
  const double t_a = std::sqrt(2.0 * 20.0 / kG);
  EXPECT_NEAR(TimeOf(r, "a_low"), t_a, kEventTimeTolerance);
  const double v_t = std::sqrt(2.0 * kMass * kG / (kRho * kArea));
  const double alpha = std::atanh(kG * t_a / v_t);
  // ln cosh(gτ/v_t + α) = ln cosh α + 1 m·g/v_t²  →  τ.
  const double tau = (std::acosh(std::cosh(alpha) * std::exp(kG / (v_t * v_t))) - alpha) * v_t / kG;
  EXPECT_NEAR(TimeOf(r, "b_low") - TimeOf(r, "a_low"), tau, kDragEventTimeTolerance);
  const double tau_vacuum = (std::sqrt(2.0 * 21.0 / kG) - t_a);
  EXPECT_GT(TimeOf(r, "b_low") - TimeOf(r, "a_low") - tau_vacuum, 100.0 * kDragEventTimeTolerance);
}

TEST(SimultaneousEvents, AfterEventsThatWaitForEachOtherAreRefused) {
  // A fires B fires A: neither can fire first; the case is refused before the run, naming the
  // cycle (each event fires at most once, so no chain of state triggers can loop either).
  SequenceCase c = SymmetricCluster();
  c.events = {After("ping", "pong", 0.0), After("pong", "ping", 0.0)};
  seqtest::ExpectInputError([&] { RunCase(c); }, {"cycle", "ping", "pong"});
}

}  // namespace
}  // namespace drogue::core::multibody
