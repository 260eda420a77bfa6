// Issue 24's sequence-engine rows: an event that removes the last body (refused by the
// validation when the listed order does it, a run error with the rows kept when the firing
// order does), the failure time of a run error, a floor altitude above the start, and the
// work of a stiff riser bounded before the run (its stable DP5(4) step from the links'
// stiffness, core/multibody/stable_step.h; the run refused by core/sequence/sequence_work.h).

#include <chrono>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/multibody/riser.h"
#include "core/multibody/stable_step.h"
#include "core/sequence/apply_actions.h"
#include "core/sequence/sequence_runner.h"
#include "core/sequence/sequence_validation.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::multibody::CalcModeRate;
using drogue::core::sequence::Event;
using drogue::core::multibody::FastestLinkMode;
using drogue::core::multibody::FindFastestLinkMode;
using drogue::core::models::FormatCount;
using drogue::core::sequence::InitialPhase;
using drogue::core::multibody::LinkLaw;
using drogue::core::sequence::PhaseState;
using drogue::core::multibody::Riser;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;
using drogue::core::sequence::ValidateSequence;

namespace drogue::core::multibody {
namespace {

using seqtest::At;
using seqtest::ExpectInputError;

Action RemoveNode(const std::string& name) {
  Action a;
  a.kind = Action::Kind::kRemoveNode;
  a.name = name;
  return a;
}

// One point mass falling from 1000 m for 3 s, rows every 0.5 s.
SequenceCase Falling() {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("vehicle", 100.0)};
  c.initial_state = {At({0.0, 0.0, 1000.0}, Eigen::Vector3d::Zero())};
  c.t_end_s = 3.0;
  c.output_interval_s = 0.5;
  return c;
}

TEST(SequenceHardening, AnEventThatRemovesTheLastBodyIsRefusedBeforeTheRun) {
  SequenceCase c = Falling();
  Event gone = seqtest::TimeEvent("gone", 1.2);
  gone.actions = {RemoveNode("vehicle")};
  c.events = {gone};
  ExpectInputError([&] { ValidateSequence(c); },
                   {"event 'gone', action 1 (remove_body): removes 'vehicle', the last body"});
  long rows = 0;
  ExpectInputError([&] { RunSequence(c, SequenceOptions{}, [&](const SequenceRow&) { ++rows; }); },
                   {"the last body"});
  EXPECT_EQ(rows, 0);
}

TEST(SequenceHardening, RemovingTheLastBodyInFiringOrderIsARunErrorWithTheRowsKept) {
  // Listed order: "add" puts a spare on the vehicle, then "drop" removes the vehicle (the
  // spare stays: valid). Firing order: "drop" at 1 s comes first and leaves no body.
  SequenceCase c = Falling();
  Event add = seqtest::TimeEvent("add", 1.5);
  add.actions = {seqtest::AddPointMass("spare", 1.0, "vehicle")};
  Event drop = seqtest::TimeEvent("drop", 1.0);
  drop.actions = {RemoveNode("vehicle")};
  c.events = {add, drop};
  ASSERT_NO_THROW(ValidateSequence(c));
  std::vector<double> row_t;
  const SequenceResult r =
      RunSequence(c, SequenceOptions{}, [&](const SequenceRow& row) { row_t.push_back(row.t_s); });
  EXPECT_EQ(r.end, SequenceEnd::kError);
  EXPECT_NE(r.error.find("at T = 1 s: event 'drop', action 1 (remove_body): removes 'vehicle', "
                         "the last body"), std::string::npos) << r.error;
  EXPECT_EQ(r.t_final_s, 1.0);  // the event's scheduled time, a step end exactly
  // The grid rows at 0 and 0.5 s and the row just before the event, at 1 s.
  EXPECT_EQ(row_t, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(r.rows, 3);
}

TEST(SequenceHardening, TheFailureTimeIsWhereTheRunFailedNotTheLastRow) {
  // Free fall (DP5(4) exact on the parabola: the controller grows every step ×5 to the
  // 0.01 s cap) with a single row interval: the step limit stops it near 100 × 0.01 s,
  // long after the last row (t = 0).
  SequenceCase c = Falling();
  c.t_end_s = 10.0;
  c.output_interval_s = 10.0;
  SequenceOptions o;
  o.max_step_s = 0.01;
  o.limits.max_steps = 100;
  const SequenceResult r = RunSequence(c, o, [](const SequenceRow&) {});
  ASSERT_EQ(r.end, SequenceEnd::kError);
  EXPECT_EQ(r.rows, 1);
  // [s] 101 steps of ≤ 0.01 s reach ≤ 1.01 s; the first few grow from Hairer's start step,
  // which costs at most ~5 of them (×5 each from ≥ 1e-5 s), so ≥ 0.9 s.
  EXPECT_GE(r.t_final_s, 0.9);
  EXPECT_LE(r.t_final_s, 1.01);
  EXPECT_NE(r.error.find("by T = " + FormatCount(r.t_final_s) + " s"), std::string::npos) << r.error;
}

TEST(SequenceHardening, AFloorAltitudeNotBelowTheStartIsRefused) {
  SequenceCase c = Falling();
  c.floor_altitude_m = 1200.0;
  ExpectInputError([&] { ValidateSequence(c); },
                   {"sequence: floor_altitude = 1200 m is not below the start altitude 1000 m of "
                    "the first body 'vehicle'"});
  c.floor_altitude_m = 1000.0;  // equal: the run would end at once, or never
  ExpectInputError([&] { ValidateSequence(c); }, {"floor_altitude = 1000 m"});
  c.floor_altitude_m = 999.0;
  EXPECT_NO_THROW(ValidateSequence(c));
}

TEST(SequenceHardening, ACaseWithoutBodiesIsRefused) {
  SequenceCase c = Falling();
  c.initial.nodes.clear();
  c.initial_state.clear();
  ExpectInputError([&] { ValidateSequence(c); }, {"sequence: no bodies"});
}

// The benchmark riser of docs/riser.md (L0 = 30 m, EA = 3e6 N, μ = 0.3 kg/m) between a
// 65 t booster and a 400 kg chute, with `beads` beads and damping c [N s/m] of the whole riser.
SequenceCase RiserCase(int beads, double damping, double t_end_s) {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("booster", 65000.0), seqtest::PointMass("chute", 400.0)};
  c.initial_state = {At({0.0, 0.0, 3000.0}, {165.0, 0.0, 0.0}),
                     At({-30.0, 0.0, 3000.0}, {165.0, 0.0, 0.0})};
  Riser r;
  r.name = "riser";
  r.a.node = 0;
  r.b.node = 1;
  r.law.form = LinkLaw::Form::kLinear;
  r.law.rest_length_m = 30.0;
  r.law.stiffness_N_per_m = 3e6 / 30.0;
  r.law.damping_Ns_per_m = damping;
  r.mass_per_length_kg_per_m = 0.3;
  r.bead_count = beads;
  c.initial_risers = {r};
  c.t_end_s = t_end_s;
  c.output_interval_s = 0.1;
  return c;
}

TEST(SequenceHardening, TheStableStepBoundOfABeadedRiserIsItsChainsHighestMode) {
  // An interior bead: m = μL0/(n+1), two segments of k_seg = (n+1)·EA/L0 and damping
  // (n+1)·c. The chain's highest mode is ω = 2√(k_seg/m) = 2·c_w·(n+1)/L0 with
  // c_w = √(EA/μ) (neighbouring beads in opposition), and its overdamped rate
  // 4·c_seg/m = 4(n+1)²c/(μL0) (docs/riser.md).
  for (int n : {20, 1000}) {
    const double c_w = std::sqrt(3e6 / 0.3), c = 50.0, s = n + 1.0;
    const PhaseState phase = InitialPhase(RiserCase(n, c, 1.0));
    const FastestLinkMode mode = FindFastestLinkMode(phase.model);
    ASSERT_GE(mode.node, 0);
    EXPECT_EQ(phase.model.nodes[static_cast<std::size_t>(mode.node)].name.rfind("riser/bead", 0), 0u);
    // [-] relative: the two forms round differently (a few ulps).
    constexpr double kRounding = 1e-12;
    EXPECT_NEAR(mode.omega_rad_s, 2.0 * c_w * s / 30.0, kRounding * mode.omega_rad_s);
    EXPECT_NEAR(mode.gamma_per_s, 4.0 * s * s * c / (0.3 * 30.0), kRounding * mode.gamma_per_s);
    EXPECT_EQ(mode.rate_per_s, CalcModeRate(mode.omega_rad_s, mode.gamma_per_s));
  }
}

TEST(SequenceHardening, ARiserOfAThousandBeadsIsRefusedBeforeTheRunNamingItAndTheOption) {
  // 100 s with 1000 beads: ω = 2·c_w·1001/30 ≈ 2.1e5 rad/s (c_w = √(EA/μ) = 3162 m/s),
  // steps ≤ 3.4/ω ≈ 1.6e-5 s, so ≥ 6.2e6 steps of 12 + 6·1000 = 6012 states, 3.7e10
  // state-steps: beyond the default 1e9. With n beads the work is
  // 100·(2·c_w·(n+1)/30)/3.4·(12 + 6n), ≤ 1e9 up to n = 162 (9.945e8; 163: 1.0067e9).
  const SequenceCase c = RiserCase(1000, 0.0, 100.0);
  long rows = 0;
  const auto start = std::chrono::steady_clock::now();
  ExpectInputError([&] { RunSequence(c, SequenceOptions{}, [&](const SequenceRow&) { ++rows; }); },
                   {"riser 'riser' with 1000 beads", "state-steps", "raise it with --max-work",
                    "or give riser 'riser' at most 162 beads", "6012 states"});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(rows, 0);
  EXPECT_LT(seconds, 0.5);  // [s] "well under a second": three model builds, no step
  // The overdamped riser (the pair's η = 2e4 N s, c = η/L0) needs more steps than 1e8.
  ExpectInputError(
      [&] { RunSequence(RiserCase(1000, 2e4 / 30.0, 100.0), SequenceOptions{}, [](const SequenceRow&) {}); },
      {"riser 'riser' with 1000 beads", "steps", "raise it with --max-steps"});
}

TEST(SequenceHardening, ATwentyBeadRiserRunsWithinTheDefaultLimits) {
  // The benchmark's 20 beads, lightly damped: ~1e2 steps a second of 129 states.
  SequenceCase c = RiserCase(20, 906.0 / 30.0, 0.2);
  const SequenceResult r = RunSequence(c, SequenceOptions{}, [](const SequenceRow&) {});
  EXPECT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
}

TEST(SequenceHardening, TheWorkLimitAlsoBoundsTheRun) {
  // The estimate passes (a lower bound); the run's own state-steps reach the limit.
  SequenceCase c = RiserCase(20, 906.0 / 30.0, 1.0);
  SequenceOptions o;
  o.limits.max_work = 1e5;  // the estimate: 1 s × ω 4.4e3 / 3.4 ≈ 1.3e3 steps × 132 = 1.7e5
  ExpectInputError([&] { RunSequence(c, o, [](const SequenceRow&) {}); }, {"--max-work"});
  o.limits.max_work = 2e5;
  long rows = 0;
  const SequenceResult r = RunSequence(c, o, [&](const SequenceRow&) { ++rows; });
  EXPECT_EQ(r.end, SequenceEnd::kError);
  EXPECT_NE(r.error.find("state-steps (steps × state size) by T = "), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("raise it with --max-work"), std::string::npos) << r.error;
  EXPECT_GE(rows, 1);
  EXPECT_GT(r.t_final_s, 0.0);
}

}  // namespace
}  // namespace drogue::core::multibody
