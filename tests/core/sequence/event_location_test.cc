// Each trigger kind is located at its closed-form time: the motions here are polynomials in
// t of degree ≤ 2 (constant gravity, no air load), which DP5(4) and its 4th-order dense
// output reproduce to rounding, so the located time differs from the analytic one only by
// the root bracket (event_time_tolerance, 1e-12 s) and rounding.

#include <cmath>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Event;
using drogue::core::sequence::EventRecord;
using drogue::core::multibody::LinkLaw;
using drogue::core::multibody::Riser;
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

/// [s] The located time against the analytic one: the bracket (1e-12 s) plus the rounding
/// of a root of a quadratic evaluated near 10³ m (~1e-13 m / 10 m/s); 1e-9 s leaves room
/// and still fails at once for a wrong sign, factor or direction.
constexpr double kEventTimeTolerance = 1e-9;

struct RunLog {
  SequenceResult result;
  std::vector<SequenceRow::Kind> kinds;
  std::vector<double> times;
  std::vector<std::string> events;
};

RunLog RunCase(const SequenceCase& c) {
  RunLog run;
  run.result = RunSequence(c, SequenceOptions{}, [&](const SequenceRow& row) {
    run.kinds.push_back(row.kind);
    run.times.push_back(row.t_s);
    run.events.push_back(row.event);
  });
  return run;
}

// One point mass "body" at (0, 0, z0) with vertical velocity vz0.
SequenceCase Ballistic(double z0, double vz0, double t_end) {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes.push_back(seqtest::PointMass("body", 10.0));
  c.initial_state.push_back(At({0.0, 0.0, z0}, {5.0, 0.0, vz0}));
  c.t_end_s = t_end;
  c.output_interval_s = 0.1;
  return c;
}

double EventTime(const SequenceResult& r, const std::string& name) {
  for (const EventRecord& e : r.events) {
    if (e.name == name) return e.time_s;
  }
  ADD_FAILURE() << "event " << name << " did not fire";
  return std::nan("");
}

TEST(EventLocation, AltitudeFallingInVacuum) {
  // Thrown up from z = 130 m at 30 m/s: it rises and falls through 120 m later. (Started
  // below 120 m, the trigger would hold at t0 and fire there: issue 22, tests/core/sequence/
  // simultaneous_events_test.cc.)
  SequenceCase c = Ballistic(130.0, 30.0, 10.0);
  c.events = {seqtest::AltitudeEvent("low", "body", 120.0)};
  const RunLog run = RunCase(c);
  ASSERT_EQ(run.result.end, SequenceEnd::kEndTime) << run.result.error;
  // z(t) = z0 + v0 t − g t²/2 = 120 m, the positive root.
  const double t_exact = (30.0 + std::sqrt(30.0 * 30.0 + 2.0 * kG * 10.0)) / kG;
  EXPECT_NEAR(EventTime(run.result, "low"), t_exact, kEventTimeTolerance);
  EXPECT_EQ(run.result.events.size(), 1u);
  EXPECT_EQ(run.result.events[0].trigger, "altitude of body fell to 120 m");
}

TEST(EventLocation, AltitudeOfARigidBody) {
  SequenceCase c = Ballistic(1000.0, 0.0, 20.0);
  c.initial.nodes[0] = seqtest::RigidBody("body", 50.0);
  c.initial_state[0].w_IB_B = {0.3, -0.2, 1.0};  // a tumble does not move the c.g.
  c.events = {seqtest::AltitudeEvent("low", "body", 500.0)};
  const RunLog run = RunCase(c);
  ASSERT_EQ(run.result.end, SequenceEnd::kEndTime) << run.result.error;
  EXPECT_NEAR(EventTime(run.result, "low"), std::sqrt(2.0 * 500.0 / kG), kEventTimeTolerance);
}

TEST(EventLocation, DynamicPressureTimeAndAfterEvent) {
  // Dropped from rest: q = ρ (g t)²/2 rises through 600 Pa at t = √(2q/ρ)/g.
  SequenceCase c = Ballistic(2000.0, 0.0, 5.0);
  c.initial_state[0].v_IBcm_I.setZero();
  Event q;
  q.name = "q600";
  q.trigger.kind = Trigger::Kind::kDynamicPressure;
  q.trigger.node = "body";
  q.trigger.value = 600.0;
  q.trigger.direction = +1;
  Event after;
  after.name = "later";
  after.trigger.kind = Trigger::Kind::kAfterEvent;
  after.trigger.event = "q600";
  after.trigger.delay_s = 0.25;
  c.events = {after, seqtest::TimeEvent("clock", 0.37), q};  // listed out of firing order
  const RunLog run = RunCase(c);
  ASSERT_EQ(run.result.end, SequenceEnd::kEndTime) << run.result.error;
  const double t_q = std::sqrt(2.0 * 600.0 / kRho) / kG;
  EXPECT_NEAR(EventTime(run.result, "q600"), t_q, kEventTimeTolerance);
  EXPECT_EQ(EventTime(run.result, "clock"), 0.37);  // a step end, exactly
  EXPECT_EQ(EventTime(run.result, "later"), EventTime(run.result, "q600") + 0.25);
  ASSERT_EQ(run.result.events.size(), 3u);
  EXPECT_EQ(run.result.events[0].name, "clock");  // in time order
  EXPECT_EQ(run.result.events[2].trigger, "0.25 s after event q600");
}

TEST(EventLocation, DynamicPressureFalling) {
  // Thrown up at 60 m/s: q = ρ (v0 − g t)²/2 falls through 600 Pa on the way up.
  SequenceCase c = Ballistic(0.0, 60.0, 3.0);
  c.initial_state[0].v_IBcm_I = {0.0, 0.0, 60.0};
  Event q;
  q.name = "slow";
  q.trigger.kind = Trigger::Kind::kDynamicPressure;
  q.trigger.node = "body";
  q.trigger.value = 600.0;
  q.trigger.direction = -1;
  c.events = {q};
  const RunLog run = RunCase(c);
  ASSERT_EQ(run.result.end, SequenceEnd::kEndTime) << run.result.error;
  const double t_exact = (60.0 - std::sqrt(2.0 * 600.0 / kRho)) / kG;
  EXPECT_NEAR(EventTime(run.result, "slow"), t_exact, kEventTimeTolerance);
}

// Host and pilot fall together; the pilot moves away along x at u, so the distance is
// d0 + u·t and a slack link of rest length L stretches at (L − d0)/u.
SequenceCase PilotOnSlackLine(int bead_count) {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("host", 100.0), seqtest::PointMass("pilot", 1.0)};
  c.initial_state = {At({0.0, 0.0, 1000.0}, {0.0, 0.0, -20.0}),
                     At({0.5, 0.0, 1000.0}, {7.0, 0.0, -20.0})};
  Riser line;
  line.name = "line";
  line.a.node = 0;
  line.b.node = 1;
  line.law.form = LinkLaw::Form::kLinear;
  line.law.stiffness_N_per_m = 1e4;
  line.law.rest_length_m = 4.0;
  line.mass_per_length_kg_per_m = 0.05;
  line.bead_count = bead_count;
  c.initial_risers = {line};
  c.t_end_s = 1.0;
  c.output_interval_s = 0.05;
  Event e;
  e.name = "line_stretch";
  e.trigger.kind = Trigger::Kind::kLinkStretch;
  e.trigger.link = "line";
  c.events = {e};
  return c;
}

TEST(EventLocation, LineStretchOfAMasslessLink) {
  const RunLog run = RunCase(PilotOnSlackLine(0));
  ASSERT_EQ(run.result.end, SequenceEnd::kEndTime) << run.result.error;
  EXPECT_NEAR(EventTime(run.result, "line_stretch"), (4.0 - 0.5) / 7.0, kEventTimeTolerance);
  EXPECT_EQ(run.result.events[0].trigger, "link line reached its rest length");
}

TEST(EventLocation, LineStretchOfARiserIsItsChord) {
  // The beads start on the chord with the interpolated velocity: every segment stays slack
  // and the chord grows as the massless line's does.
  const RunLog run = RunCase(PilotOnSlackLine(3));
  ASSERT_EQ(run.result.end, SequenceEnd::kEndTime) << run.result.error;
  EXPECT_NEAR(EventTime(run.result, "line_stretch"), (4.0 - 0.5) / 7.0, kEventTimeTolerance);
}

TEST(EventLocation, FloorEndsTheRunWithARow) {
  SequenceCase c = Ballistic(100.0, 0.0, 10.0);
  c.floor_altitude_m = 20.0;
  const RunLog run = RunCase(c);
  EXPECT_EQ(run.result.end, SequenceEnd::kFloor);
  const double t_exact = std::sqrt(2.0 * 80.0 / kG);
  EXPECT_NEAR(run.result.t_final_s, t_exact, kEventTimeTolerance);
  EXPECT_EQ(run.kinds.back(), SequenceRow::Kind::kEnd);
  EXPECT_EQ(run.times.back(), run.result.t_final_s);
}

TEST(EventLocation, EachEventFiresOnceInTimeOrder) {
  // Two altitude events on one fall: each fires once, at its own crossing, in time order
  // though listed in the other.
  SequenceCase c = Ballistic(1000.0, 0.0, 20.0);
  const Event a = seqtest::AltitudeEvent("first", "body", 500.0);
  const Event b = seqtest::AltitudeEvent("second", "body", 400.0);
  c.events = {b, a};
  const RunLog run = RunCase(c);
  ASSERT_EQ(run.result.events.size(), 2u);
  EXPECT_EQ(run.result.events[0].name, "first");
  EXPECT_NEAR(run.result.events[0].time_s, std::sqrt(2.0 * 500.0 / kG), kEventTimeTolerance);
  EXPECT_NEAR(run.result.events[1].time_s, std::sqrt(2.0 * 600.0 / kG), kEventTimeTolerance);
}

}  // namespace
}  // namespace drogue::core::multibody
