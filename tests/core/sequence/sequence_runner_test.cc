// The chain of phases: rows on the absolute grid and at each event, a released link leaving
// the bodies independent, a disreef ramp, a run error keeping its rows, the name list.

#include <cmath>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "core/sequence/drag_area_steps.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::sequence::DragAreaKinks;
using drogue::core::multibody::DragAreaOpening;
using drogue::core::sequence::Event;
using drogue::core::multibody::Link;
using drogue::core::multibody::LinkState;
using drogue::core::sequence::ListSequenceNames;
using drogue::core::multibody::Model;
using drogue::core::sequence::NextDragAreaChange;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceNames;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;
using drogue::core::sequence::SettleDragAreaJumps;

namespace drogue::core::multibody {
namespace {

using seqtest::At;
using seqtest::kG;

/// [m] A ballistic position after release against the closed form: DP5(4) is exact on the
/// quadratic to rounding of ~1e3 m positions (1e-13 m) accumulated over ~10² steps; 1e-9 m
/// fails at once if the link still pulls (its ~5 N moves the bodies by decimetres).
constexpr double kBallisticTolerance = 1e-9;

/// [s] Grid times t0 + k·0.1 differ from the decimal k/10 by rounding (≤ 1 ulp of 1).
constexpr double kTimeRounding = 1e-15;

struct Row {
  SequenceRow::Kind kind;
  double t;
  std::string event;
  std::vector<std::string> nodes, links;
  std::vector<NodeInitialState> states;
  std::vector<LinkState> link_states;
  std::vector<DragAreaOpening> ramps;
};

std::vector<Row> Collect(const SequenceCase& c, SequenceResult* result,
                         const SequenceOptions& options = SequenceOptions{}) {
  std::vector<Row> rows;
  *result = RunSequence(c, options, [&](const SequenceRow& r) {
    Row row{r.kind, r.t_s, r.event, {}, {}, r.system->UnpackState(*r.x), r.links, {}};
    for (const Node& n : r.system->model().nodes) {
      row.nodes.push_back(n.name);
      row.ramps.push_back(n.aero.drag_area);
    }
    for (const Link& l : r.system->model().links) row.links.push_back(l.name);
    rows.push_back(std::move(row));
  });
  return rows;
}

// Two point masses 1 m apart on a soft spring of rest length 0.5 m (stretched: it pulls,
// and stays taut for the first ~0.5 s: ω = √(k/μ) ≈ 2.9 rad/s).
SequenceCase PairOnSpring() {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("a", 2.0), seqtest::PointMass("b", 3.0)};
  c.initial.links = {seqtest::Spring("spring", 0, 1, 0.5, 10.0)};
  c.initial_state = {At({0.0, 0.0, 1000.0}, {10.0, 0.0, 0.0}),
                     At({1.0, 0.0, 1000.0}, {10.0, 2.0, 0.0})};
  c.t_end_s = 1.0;
  c.output_interval_s = 0.1;
  return c;
}

TEST(SequenceRunner, RowsOnTheGridAndTwoAtEachEvent) {
  SequenceCase c = PairOnSpring();
  c.t_end_s = 0.55;  // not a grid time: a last kEnd row there
  c.events = {seqtest::TimeEvent("at_grid", 0.3), seqtest::TimeEvent("between", 0.42)};
  SequenceResult result;
  const std::vector<Row> rows = Collect(c, &result);
  ASSERT_EQ(result.end, SequenceEnd::kEndTime) << result.error;
  std::vector<double> t;
  std::vector<SequenceRow::Kind> kind;
  for (const Row& r : rows) {
    t.push_back(r.t);
    kind.push_back(r.kind);
  }
  using K = SequenceRow::Kind;
  // The grid time 3 × 0.1 (0.30000000000000004) is the event's time 0.3 within the grid
  // slack: it is written as the event's two rows only.
  const std::vector<double> t_expected = {0.0, 0.1, 0.2, 0.3, 0.3, 0.4, 0.42, 0.42, 0.5, 0.55};
  const std::vector<K> k_expected = {K::kGrid,   K::kGrid,        K::kGrid,  K::kBeforeEvent,
                                     K::kEvent,  K::kGrid,        K::kBeforeEvent, K::kEvent,
                                     K::kGrid,   K::kEnd};
  ASSERT_EQ(t.size(), t_expected.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(t[i], t_expected[i], kTimeRounding) << i;
    EXPECT_EQ(kind[i], k_expected[i]) << i;
  }
  EXPECT_EQ(rows[3].event, "at_grid");
  EXPECT_EQ(rows[4].event, "at_grid");
  EXPECT_EQ(rows[5].event, "");
  // Grid rows are the absolute grid t0 + k·interval, not times counted from an event.
  EXPECT_EQ(rows[5].t, 4 * 0.1);
  EXPECT_EQ(result.rows, static_cast<long>(rows.size()));
  EXPECT_EQ(result.phases, 3);
}

// A state event ends its segment before the grid rows after it: those rows are still written
// (the next segment writes them), on the same absolute grid.
TEST(SequenceRunner, GridRowsAfterAStateEventAreWritten) {
  SequenceCase c = PairOnSpring();
  // Node a falls from rest at Z = 1000 m: it passes 999.5 m at √(2·0.5/g) ≈ 0.319 s.
  c.events = {seqtest::AltitudeEvent("passed", "a", 999.5)};
  SequenceResult result;
  const std::vector<Row> rows = Collect(c, &result);
  ASSERT_EQ(result.end, SequenceEnd::kEndTime) << result.error;
  ASSERT_EQ(result.events.size(), 1u);
  std::vector<double> grid;
  for (const Row& r : rows) {
    if (r.kind == SequenceRow::Kind::kGrid) grid.push_back(r.t);
  }
  ASSERT_EQ(grid.size(), 11u);  // 0, 0.1, …, 1.0: none lost after the event at ≈ 0.32 s
  for (std::size_t k = 0; k < grid.size(); ++k) {
    EXPECT_NEAR(grid[k], 0.1 * static_cast<double>(k), kTimeRounding) << k;
  }
}

TEST(SequenceRunner, ReleasedBodiesMoveIndependently) {
  SequenceCase c = PairOnSpring();
  Event release = seqtest::TimeEvent("release", 0.25);
  Action cut;
  cut.kind = Action::Kind::kRemoveLink;
  cut.name = "spring";
  release.actions = {cut};
  c.events = {release};
  SequenceResult result;
  const std::vector<Row> rows = Collect(c, &result);
  ASSERT_EQ(result.end, SequenceEnd::kEndTime) << result.error;
  const Row* before = nullptr;
  const Row* after = nullptr;
  for (const Row& r : rows) {
    if (r.kind == SequenceRow::Kind::kBeforeEvent) before = &r;
    if (r.kind == SequenceRow::Kind::kEvent) after = &r;
  }
  ASSERT_TRUE(before && after);
  ASSERT_EQ(before->links.size(), 1u);
  EXPECT_GT(before->link_states[0].tension_N, 0.0);  // the load at release
  EXPECT_TRUE(after->links.empty());
  // The state is carried across: the same p, v at the event.
  for (std::size_t n = 0; n < 2; ++n) {
    EXPECT_EQ(before->states[n].p_IBcm_I, after->states[n].p_IBcm_I);
    EXPECT_EQ(before->states[n].v_IBcm_I, after->states[n].v_IBcm_I);
  }
  const Row& last = rows.back();
  ASSERT_EQ(last.t, 1.0);
  const double dt = last.t - after->t;
  for (std::size_t n = 0; n < 2; ++n) {
    const Eigen::Vector3d p = after->states[n].p_IBcm_I + after->states[n].v_IBcm_I * dt -
                              Eigen::Vector3d(0.0, 0.0, 0.5 * kG * dt * dt);
    EXPECT_NEAR((last.states[n].p_IBcm_I - p).norm(), 0.0, kBallisticTolerance) << n;
  }
}

TEST(SequenceRunner, DisreefRampsFromThePresentDragArea) {
  SequenceCase c = PairOnSpring();
  c.initial.links.clear();
  c.initial.nodes[1].aero.kind = NodeAero::Kind::kDragArea;
  c.initial.nodes[1].aero.drag_area = DragAreaOpening{1.0, 1.0, 0.0, 0.0};
  const auto disreef = [](const std::string& name, double t, double to, double fill) {
    Action open;
    open.kind = Action::Kind::kSetDragArea;
    open.name = "b";
    open.drag_area_m2 = to;
    open.fill_s = fill;
    Event e = seqtest::TimeEvent(name, t);
    e.actions = {open};
    return e;
  };
  // The second starts during the first's fill, the third is a step.
  c.events = {disreef("first", 0.5, 3.0, 0.4), disreef("second", 0.7, 5.0, 0.2),
              disreef("third", 0.95, 7.0, 0.0)};
  SequenceResult result;
  const std::vector<Row> rows = Collect(c, &result);
  ASSERT_EQ(result.end, SequenceEnd::kEndTime) << result.error;
  std::vector<DragAreaOpening> after;
  for (const Row& r : rows) {
    if (r.kind == SequenceRow::Kind::kEvent) after.push_back(r.ramps[1]);
  }
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(after[0].from_m2, 1.0);
  EXPECT_EQ(after[0].to_m2, 3.0);
  EXPECT_EQ(after[0].start_s, 0.5);
  EXPECT_EQ(after[0].fill_s, 0.4);
  EXPECT_EQ(after[0].At(0.6), 1.5);  // linear: 1 + 2·(0.1/0.4)
  // From the value reached at 0.7 s: 1 + 2·(0.2/0.4) = 2 m².
  EXPECT_NEAR(after[1].from_m2, 2.0, kTimeRounding);
  EXPECT_EQ(after[1].to_m2, 5.0);
  EXPECT_EQ(after[1].start_s, 0.7);
  EXPECT_EQ(after[1].fill_s, 0.2);
  // A step is the new value from the event time on (the phase that starts there sees it).
  EXPECT_EQ(after[2].At(0.95), 7.0);
}

TEST(DragAreaSteps, KinksJumpsAndSettling) {
  Model m = seqtest::EmptyModel();
  m.nodes = {seqtest::PointMass("a", 1.0), seqtest::PointMass("b", 1.0),
             seqtest::PointMass("c", 1.0)};
  for (Node& n : m.nodes) n.aero.kind = NodeAero::Kind::kDragArea;
  m.nodes[0].aero.drag_area = DragAreaOpening{1.0, 3.0, 0.5, 0.4};  // ramp: kinks 0.5, 0.9
  m.nodes[1].aero.drag_area = DragAreaOpening{1.0, 2.0, 0.7, 0.0};  // step at 0.7
  m.nodes[2].aero.drag_area = DragAreaOpening{2.0, 2.0, 0.3, 0.0};  // constant
  EXPECT_EQ(DragAreaKinks(m, 0.0, 2.0), (std::vector<double>{0.5, 0.9}));
  EXPECT_EQ(DragAreaKinks(m, 0.5, 2.0), std::vector<double>{0.9});  // open interval
  EXPECT_TRUE(DragAreaKinks(m, 0.9, 2.0).empty());
  EXPECT_EQ(NextDragAreaChange(m, 0.0), 0.7);
  EXPECT_TRUE(std::isinf(NextDragAreaChange(m, 0.7)));
  EXPECT_FALSE(SettleDragAreaJumps(0.69, &m));
  EXPECT_EQ(m.nodes[1].aero.drag_area.At(0.7), 1.0);  // At(start) is the value before
  EXPECT_TRUE(SettleDragAreaJumps(0.7, &m));
  EXPECT_EQ(m.nodes[1].aero.drag_area.At(0.7), 2.0);
  EXPECT_EQ(m.nodes[0].aero.drag_area.from_m2, 1.0);  // a ramp is left alone
}

TEST(SequenceRunner, DragAreaKinksAreStepEnds) {
  // A reefing schedule in the first phase's model: the drag area jumps from 0.5 to 1 m² at
  // 0.4 s (fill 0) and ramps to 2 m² from 0.6 to 0.9 s. With the kinks as step ends no step
  // straddles a jump: the controller does not have to find it by rejecting steps.
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  Node canopy = seqtest::PointMass("canopy", 5.0);
  canopy.aero.kind = NodeAero::Kind::kDragArea;
  canopy.aero.drag_area = DragAreaOpening{0.5, 1.0, 0.4, 0.0};
  c.initial.nodes = {canopy};
  c.initial_state = {At({0.0, 0.0, 3000.0}, {0.0, 0.0, -60.0})};
  Action open;
  open.kind = Action::Kind::kSetDragArea;
  open.name = "canopy";
  open.drag_area_m2 = 2.0;
  open.fill_s = 0.3;
  Event e = seqtest::TimeEvent("open", 0.6);
  e.actions = {open};
  c.events = {e};
  c.t_end_s = 1.5;
  c.output_interval_s = 0.5;
  SequenceResult smooth, kinked;
  Collect(c, &kinked);
  c.initial.nodes[0].aero.drag_area = DragAreaOpening{0.5, 0.5, 0.0, 0.0};
  c.events.clear();
  Collect(c, &smooth);
  ASSERT_EQ(kinked.end, SequenceEnd::kEndTime) << kinked.error;
  /// [-] Rejected steps the kinks may add: one per restart, when the step the controller
  /// carries over is too long for the new drag (a straddled jump costs ~10).
  constexpr long kRejectionsPerRestart = 1;
  EXPECT_LE(kinked.rejected_steps, smooth.rejected_steps + 3 * kRejectionsPerRestart)
      << kinked.rejected_steps << " vs " << smooth.rejected_steps;
}

TEST(SequenceRunner, RunErrorKeepsTheRowsAndEvents) {
  // A canopy falls out of its atmosphere table (900–1100 m) at ~1 s: the derivative throws
  // RunError there, after an event and ten rows.
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.environment.atmosphere.altitude = {900.0, 1100.0};
  Node canopy = seqtest::PointMass("canopy", 5.0);
  canopy.aero.kind = NodeAero::Kind::kDragArea;
  canopy.aero.drag_area = DragAreaOpening{0.01, 0.01, 0.0, 0.0};
  c.initial.nodes = {canopy};
  c.initial_state = {At({0.0, 0.0, 1000.0}, {0.0, 0.0, -100.0})};
  c.t_end_s = 3.0;
  c.output_interval_s = 0.1;
  c.events = {seqtest::TimeEvent("early", 0.05)};
  long rows = 0;
  const SequenceResult r = RunSequence(c, SequenceOptions{}, [&](const SequenceRow&) { ++rows; });
  EXPECT_EQ(r.end, SequenceEnd::kError);
  EXPECT_NE(r.error.find("atmosphere_table constant test air"), std::string::npos) << r.error;
  EXPECT_GE(rows, 10);
  EXPECT_EQ(r.rows, rows);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].name, "early");
  // The failure's time (issue 24; it was the last row's, 1 s): the canopy (drag 12 m/s² up
  // against g at 100 m/s) falls to the table's 900 m at 1.010330 s (z'' = −g + ½ρCdS·ż²/m
  // integrated to 1e-12); the last accepted step ends within the root bracket of it.
  constexpr double kFailureTime = 1.01033032;  // [s]
  constexpr double kStepBracket = 1e-3;        // [s] a DP5(4) step here is ~1e-2 s; its end lands on the boundary
  EXPECT_NEAR(r.t_final_s, kFailureTime, kStepBracket);
}

TEST(SequenceRunner, StepLimitIsARunError) {
  SequenceCase c = PairOnSpring();
  SequenceOptions o;
  o.limits.max_steps = 5;
  long rows = 0;
  const SequenceResult r = RunSequence(c, o, [&](const SequenceRow&) { ++rows; });
  EXPECT_EQ(r.end, SequenceEnd::kError);
  EXPECT_NE(r.error.find("more than 5 steps"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("--max-steps"), std::string::npos) << r.error;
  EXPECT_GE(rows, 1);
}

TEST(SequenceRunner, NamesOfTheWholeRun) {
  SequenceCase c = PairOnSpring();
  const Action add = seqtest::AddPointMass("main", 4.0, "b");
  const Action riser = seqtest::AddRiser("riser", "b", "main", 3.0);
  Event deploy = seqtest::TimeEvent("deploy", 0.5);
  deploy.actions = {add, riser};
  Action cut;
  cut.kind = Action::Kind::kRemoveNode;
  cut.name = "a";
  Event drop = seqtest::TimeEvent("drop", 0.6);
  drop.actions = {cut};
  c.events = {deploy, drop};
  const SequenceNames names = ListSequenceNames(c);
  EXPECT_EQ(names.nodes,
            (std::vector<std::string>{"a", "b", "main", "riser/bead1", "riser/bead2"}));
  EXPECT_EQ(names.links, (std::vector<std::string>{"spring", "riser/seg1", "riser/seg2",
                                                   "riser/seg3"}));
  SequenceResult result;
  const std::vector<Row> rows = Collect(c, &result);
  ASSERT_EQ(result.end, SequenceEnd::kEndTime) << result.error;
  EXPECT_EQ(rows.back().nodes,
            (std::vector<std::string>{"b", "main", "riser/bead1", "riser/bead2"}));
  EXPECT_EQ(rows.back().links.size(), 3u);  // the spring left with a
}

}  // namespace
}  // namespace drogue::core::multibody
