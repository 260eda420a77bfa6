// A canopy's inflation schedule through the sequence runner (core/multibody/canopy_inflation.h,
// core/sequence/drag_area_steps.h): stage starts at line stretch and at the reefing cutters
// (latest cutter so far), a skipped stage, each stage's fill time n·D0/v from the speed at its
// own start, the opening's power law and overinflation, and the kinks the integrator stops on.
// The canopy is so heavy that its drag does not slow it: it falls under gravity alone, so its
// speed at any time is v0 + g·t in closed form.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/sequence/drag_area_steps.h"
#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::sequence::BeginDueStages;
using drogue::core::multibody::CanopyInflation;
using drogue::core::multibody::CanopyStage;
using drogue::core::sequence::DragAreaKinks;
using drogue::core::multibody::DragAreaOpening;
using drogue::core::sequence::Event;
using drogue::core::multibody::Model;
using drogue::core::sequence::NextDragAreaChange;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;
using drogue::core::sequence::ValidateSequence;

namespace drogue::core::multibody {
namespace {

using seqtest::kG;

constexpr double kMass = 1e14;      ///< [kg] drag deceleration ≤ ½·1.2·40²·12/1e14 ≈ 1.2e-10 m/s²
constexpr double kV0 = 10.0;        ///< [m/s] falling at t = 0
constexpr double kDiameter = 3.0;   ///< [m] D0
constexpr double kInitial = 0.5;    ///< [m²] CdS before line stretch
constexpr double kStretch = 0.25;   ///< [s] line stretch
/// Relative: the speed is v0 + g·t to DP5(4)'s rounding on a quadratic (1e-14) plus the drag
/// (≤ 1.2e-10 m/s² over 3 s: 4e-10 m/s of ~40 m/s, 1e-11 relative).
constexpr double kTolerance = 1e-9;

double Speed(double t) { return kV0 + kG * t; }

// Reefed A (2 m², n = 2, cutter 1.0 s), reefed B (4 m², n = 3, cutter 0.5 s: no later than
// A's, so B is skipped), full (10 m², n = 4, exponent 2, overinflation 1.2 at 0.6 t_f).
SequenceCase CanopyCase() {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  Node canopy = seqtest::PointMass("canopy", kMass);
  canopy.aero.kind = NodeAero::Kind::kDragArea;
  canopy.aero.drag_area = DragAreaOpening{kInitial, kInitial, 0.0, 0.0};
  CanopyInflation& inf = canopy.aero.canopy;
  inf.diameter_m = kDiameter;
  CanopyStage a, b, full;
  a.drag_area_m2 = 2.0;
  a.fill_constant = 2.0;
  a.cutter_time_s = 1.0;
  b.drag_area_m2 = 4.0;
  b.fill_constant = 3.0;
  b.cutter_time_s = 0.5;
  full.drag_area_m2 = 10.0;
  full.fill_constant = 4.0;
  full.exponent = 2.0;
  full.overinflation = 1.2;
  full.overinflation_fraction = 0.6;
  inf.stages = {a, b, full};
  c.initial.nodes = {canopy};
  c.initial_state = {seqtest::At({0.0, 0.0, 5000.0}, {0.0, 0.0, -kV0})};
  Event stretch = seqtest::TimeEvent("stretch", kStretch);
  Action inflate;
  inflate.kind = Action::Kind::kStartInflation;
  inflate.name = "canopy";
  stretch.actions = {inflate};
  c.events = {stretch};
  c.t_end_s = 3.0;
  c.output_interval_s = 0.01;
  return c;
}

// The schedule's CdS in closed form: stage A from kInitial at line stretch, the full stage
// from A's 2 m² (A has filled by then) 1.0 s after line stretch.
double ExpectedDragArea(double t) {
  if (t <= kStretch) return kInitial;
  const double fill_a = 2.0 * kDiameter / Speed(kStretch);
  const double t_full = kStretch + 1.0;
  if (t <= t_full) return t >= kStretch + fill_a ? 2.0 : kInitial + (2.0 - kInitial) * (t - kStretch) / fill_a;
  const double fill = 4.0 * kDiameter / Speed(t_full);
  const double tau = t - t_full, t_peak = 0.6 * fill;
  if (tau >= fill) return 10.0;
  if (tau <= t_peak) return 2.0 + (12.0 - 2.0) * std::pow(tau / t_peak, 2.0);
  return 12.0 + (10.0 - 12.0) * (tau - t_peak) / (fill - t_peak);
}

TEST(CanopyStages, CutterTimersSkippedStageAndFillTimesFromTheSpeedAtEachStart) {
  const SequenceCase c = CanopyCase();
  std::vector<int> stage_of_row;
  double worst = 0.0, fill_full = 0.0, start_full = 0.0;
  bool peak_seen = false;
  const SequenceResult r = RunSequence(c, SequenceOptions{}, [&](const SequenceRow& row) {
    const Node& n = row.system->model().nodes[0];
    const double got = n.aero.drag_area.At(row.t_s);
    worst = std::max(worst, std::abs(got - ExpectedDragArea(row.t_s)) / ExpectedDragArea(row.t_s));
    stage_of_row.push_back(n.aero.canopy.stage);
    if (n.aero.canopy.stage == 2) {
      fill_full = n.aero.drag_area.fill_s;
      start_full = n.aero.drag_area.start_s;
      peak_seen = peak_seen || got > 11.0;
    }
  });
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  EXPECT_LT(worst, kTolerance);
  EXPECT_EQ(start_full, kStretch + 1.0);  // the latest cutter so far (A's), not B's 0.5 s
  EXPECT_NEAR(fill_full / (4.0 * kDiameter / Speed(kStretch + 1.0)), 1.0, kTolerance);
  EXPECT_TRUE(peak_seen);
  for (int s : stage_of_row) EXPECT_NE(s, 1) << "the skipped stage B was begun";
  EXPECT_EQ(stage_of_row.back(), 2);
}

TEST(CanopyStages, StageStartsAndKinksAreWhereTheRunnerStops) {
  Model m = CanopyCase().initial;
  CanopyInflation& inf = m.nodes[0].aero.canopy;
  EXPECT_TRUE(std::isinf(NextDragAreaChange(m, 0.0)));  // before line stretch: nothing due
  inf.line_stretch_s = kStretch;
  EXPECT_EQ(inf.StageStart(0), kStretch);
  EXPECT_EQ(inf.StageStart(1), kStretch + 1.0);
  EXPECT_EQ(inf.StageStart(2), kStretch + 1.0);  // max(1.0, 0.5): B lasts no time
  EXPECT_EQ(inf.StageAt(kStretch + 1.0), 2);
  EXPECT_EQ(NextDragAreaChange(m, 0.0), kStretch);
  const std::vector<NodeInitialState> states = {seqtest::At({0.0, 0.0, 100.0}, {0.0, 0.0, -20.0})};
  ASSERT_TRUE(BeginDueStages(kStretch, states, &m));
  EXPECT_EQ(inf.stage, 0);
  EXPECT_EQ(NextDragAreaChange(m, kStretch), kStretch + 1.0);
  const double fill_a = 2.0 * kDiameter / 20.0;
  EXPECT_EQ(DragAreaKinks(m, 0.0, 10.0), (std::vector<double>{kStretch, kStretch + fill_a}));
  ASSERT_TRUE(BeginDueStages(kStretch + 1.0, states, &m));
  EXPECT_EQ(inf.stage, 2);
  const double fill = 4.0 * kDiameter / 20.0;
  const std::vector<double> kinks = DragAreaKinks(m, 0.0, 10.0);
  ASSERT_EQ(kinks.size(), 3u);  // start, the overinflation peak, the end
  EXPECT_EQ(kinks[0], kStretch + 1.0);
  EXPECT_DOUBLE_EQ(kinks[1], kStretch + 1.0 + 0.6 * fill);
  EXPECT_DOUBLE_EQ(kinks[2], kStretch + 1.0 + fill);
  EXPECT_DOUBLE_EQ(m.nodes[0].aero.drag_area.At(kinks[1]), 12.0);  // 1.2 × 10 m² at the peak
  EXPECT_TRUE(std::isinf(NextDragAreaChange(m, kStretch + 1.0)));
}

// A first reefed stage whose cutter fires at line stretch (0 s) lasts no time: the canopy
// opens from its packed CdS straight to the next stage's.
TEST(CanopyStages, ACutterAtLineStretchSkipsTheFirstStage) {
  Model m = CanopyCase().initial;
  CanopyInflation& inf = m.nodes[0].aero.canopy;
  inf.stages[0].cutter_time_s = 0.0;
  inf.stages[1].cutter_time_s = 0.7;
  inf.line_stretch_s = kStretch;
  const std::vector<NodeInitialState> states = {seqtest::At({0.0, 0.0, 100.0}, {0.0, 0.0, -20.0})};
  ASSERT_TRUE(BeginDueStages(kStretch, states, &m));
  EXPECT_EQ(inf.stage, 1);
  const DragAreaOpening& o = m.nodes[0].aero.drag_area;
  EXPECT_EQ(o.from_m2, kInitial);
  EXPECT_EQ(o.to_m2, 4.0);
  EXPECT_EQ(o.fill_s, 3.0 * kDiameter / 20.0);
  EXPECT_EQ(NextDragAreaChange(m, kStretch), kStretch + 0.7);
}

TEST(CanopyStages, AStageWithAFillConstantAtZeroAirSpeedStopsTheRunNamingTheCanopy) {
  SequenceCase c = CanopyCase();
  c.initial.gravity.g = 0.0;
  c.initial_state[0].v_IBcm_I.setZero();
  const SequenceResult r = RunSequence(c, SequenceOptions{}, [](const SequenceRow&) {});
  ASSERT_EQ(r.end, SequenceEnd::kError);
  EXPECT_NE(r.error.find("canopy 'canopy' begins stage 1 at T = 0.25 s at air speed 0"), std::string::npos)
      << r.error;
}

TEST(CanopyStages, LineStretchTwiceOrWithoutStagesAndASetDragAreaOnACanopyAreRefused) {
  SequenceCase c = CanopyCase();
  Event again = seqtest::TimeEvent("again", 1.0);
  again.actions = c.events[0].actions;
  c.events.push_back(again);
  seqtest::ExpectInputError([&] { ValidateSequence(c); },
                            {"event 'again'", "start_inflation", "reached line stretch already"});
  c.events.pop_back();
  Event reef = seqtest::TimeEvent("reef", 1.0);
  Action set;
  set.kind = Action::Kind::kSetDragArea;
  set.name = "canopy";
  set.drag_area_m2 = 3.0;
  reef.actions = {set};
  c.events.push_back(reef);
  seqtest::ExpectInputError([&] { ValidateSequence(c); },
                            {"event 'reef'", "set_drag_area", "'canopy' is a canopy with inflation stages"});
  c.events.pop_back();
  c.initial.nodes[0].aero.canopy.stages.clear();
  seqtest::ExpectInputError([&] { ValidateSequence(c); },
                            {"event 'stretch'", "'canopy' is not a canopy with inflation stages"});
}

}  // namespace
}  // namespace drogue::core::multibody
