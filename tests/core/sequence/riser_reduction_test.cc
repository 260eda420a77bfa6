// The quasi-static reduction of a settled beaded riser (core/sequence/riser_reduction.h,
// docs/riser.md "The quasi-static reduction"): mass, momentum and angular momentum at both
// switches, the lever rule, the static shape's tensions, and in a run the switch back at a
// snatch on the reduced riser (a slack tether's line stretch) before the wave matters.

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/multibody/riser.h"
#include "core/sequence/apply_actions.h"
#include "core/sequence/riser_reduction.h"
#include "core/sequence/sequence_runner.h"
#include "sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::sequence::Event;
using drogue::core::sequence::FindReducibleRisers;
using drogue::core::sequence::InitialPhase;
using drogue::core::multibody::LinkLaw;
using drogue::core::multibody::LinkState;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::sequence::PhaseState;
using drogue::core::sequence::ReducedRisers;
using drogue::core::sequence::ReducibleRiser;
using drogue::core::multibody::Riser;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;

namespace drogue::core::multibody {
namespace {

using seqtest::At;
using seqtest::PointMass;
using seqtest::RigidBody;

double TotalMass(const Model& m) {
  double s = 0.0;
  for (const Node& n : m.nodes) s += n.mass_kg;
  return s;
}

// A rigid body (the riser at a point off its c.g.) and a point mass on a 6-bead riser of
// 30 kg, the beads off the chord and moving every way (a riser that still rings).
PhaseState RingingPhase() {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes.push_back(RigidBody("body", 1000.0));
  c.initial.nodes.back().I_Bcm_B = Eigen::Vector3d(500.0, 2000.0, 2500.0).asDiagonal();
  c.initial.nodes.push_back(PointMass("chute", 20.0));
  NodeInitialState body = At({1.0, -2.0, 3000.0}, {30.0, 5.0, -50.0});
  body.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()));
  body.w_IB_B = {0.3, -0.2, 0.1};
  c.initial_state = {body, At({4.0, 3.0, 3021.0}, {28.0, 4.0, -49.0})};
  Riser r;
  r.name = "riser";
  r.a = {0, Eigen::Vector3d(1.5, 0.5, -0.3)};
  r.b = {1, Eigen::Vector3d::Zero()};
  r.law.form = LinkLaw::Form::kLinear;
  r.law.rest_length_m = 20.0;
  r.law.stiffness_N_per_m = 5e4;
  r.law.damping_Ns_per_m = 50.0;
  r.mass_per_length_kg_per_m = 1.5;
  r.bead_count = 6;
  c.initial_risers = {r};
  PhaseState p = InitialPhase(c);
  for (std::size_t i = 2; i < p.nodes.size(); ++i) {
    const double k = static_cast<double>(i);
    p.nodes[i].p_IBcm_I += Eigen::Vector3d(0.3 * std::sin(k), -0.2 * std::cos(2.0 * k), 0.1 * k);
    p.nodes[i].v_IBcm_I += Eigen::Vector3d(4.0 * std::cos(k), 3.0 * std::sin(3.0 * k), -2.0 + k);
  }
  return p;
}

// Mass, momentum and angular momentum of a phase as MultibodySystem computes them (not the
// reduction's own sums).
struct Totals {
  double mass;
  Eigen::Vector3d p, l;
};
Totals Of(const PhaseState& phase) {
  const MultibodySystem s(phase.model);
  const Eigen::VectorXd x = s.PackState(phase.nodes);
  return {TotalMass(phase.model), s.CalcLinearMomentum(x), s.CalcAngularMomentum(x)};
}

// Relative to the larger of the two, 1e-12: a few ulps of sums of ~10 terms.
void ExpectConserved(const Totals& before, const Totals& after) {
  EXPECT_NEAR(after.mass, before.mass, 1e-12 * before.mass);
  EXPECT_LE((after.p - before.p).norm(), 1e-12 * before.p.norm());
  EXPECT_LE((after.l - before.l).norm(), 1e-12 * before.l.norm());
}

TEST(RiserReductionTest, ConservesMassMomentumAndAngularMomentumBothWays) {
  const PhaseState beaded = RingingPhase();
  const std::vector<ReducibleRiser> risers = FindReducibleRisers(beaded);
  ASSERT_EQ(risers.size(), 1u);
  const ReducedRisers reduction(beaded, risers);
  const PhaseState& reduced = reduction.reduced();
  EXPECT_EQ(reduced.model.nodes.size(), 2u);  // the beads gone
  ASSERT_EQ(reduced.model.links.size(), 1u);  // one massless link, the riser's name
  EXPECT_EQ(reduced.model.links[0].name, "riser");
  ExpectConserved(Of(beaded), Of(reduced));
  const PhaseState back = reduction.Expand(reduced.nodes);
  ASSERT_EQ(back.model.nodes.size(), beaded.model.nodes.size());
  ExpectConserved(Of(reduced), Of(back));
}

// The rows' and peak samples' expansion (ExpandNodes into one reused vector) leaves nothing of
// an earlier call: into a vector holding another state's expansion (and one too long) it
// gives, bit for bit, what Expand gives from scratch.
TEST(RiserReductionTest, ExpandNodesIntoAReusedVectorOverwritesEveryNode) {
  const PhaseState beaded = RingingPhase();
  const ReducedRisers reduction(beaded, FindReducibleRisers(beaded));
  std::vector<NodeInitialState> other = reduction.reduced().nodes;
  for (NodeInitialState& n : other) {
    n.p_IBcm_I += Eigen::Vector3d(3.0, -1.0, 2.0);
    n.v_IBcm_I *= 1.5;
    n.w_IB_B += Eigen::Vector3d(0.2, 0.1, -0.3);
  }
  std::vector<NodeInitialState> reused(beaded.nodes.size() + 3);
  reduction.ExpandNodes(other, &reused);
  reduction.ExpandNodes(reduction.reduced().nodes, &reused);
  const PhaseState fresh = reduction.Expand(reduction.reduced().nodes);
  ASSERT_EQ(reused.size(), fresh.nodes.size());
  for (std::size_t i = 0; i < reused.size(); ++i) {
    EXPECT_EQ(reused[i].p_IBcm_I, fresh.nodes[i].p_IBcm_I) << i;
    EXPECT_EQ(reused[i].v_IBcm_I, fresh.nodes[i].v_IBcm_I) << i;
    EXPECT_EQ(reused[i].q_IB.coeffs(), fresh.nodes[i].q_IB.coeffs()) << i;
    EXPECT_EQ(reused[i].w_IB_B, fresh.nodes[i].w_IB_B) << i;
  }
  // And the expansion of the other state differs (the test sees a stale vector).
  std::vector<NodeInitialState> stale;
  reduction.ExpandNodes(other, &stale);
  EXPECT_NE(stale[0].p_IBcm_I, fresh.nodes[0].p_IBcm_I);
}

TEST(RiserReductionTest, EndsCarryTheBeadsByTheLeverRule) {
  const PhaseState beaded = RingingPhase();
  const ReducedRisers reduction(beaded, FindReducibleRisers(beaded));
  // Six equal beads at i/7: Σ s_i = 3, so each end carries half of the beads' mass
  // (6/7 of μ·L0 = 30 kg).
  const double beads = 30.0 * 6.0 / 7.0;
  EXPECT_NEAR(reduction.reduced().model.nodes[0].mass_kg, 1000.0 + 0.5 * beads, 1e-9);
  EXPECT_NEAR(reduction.reduced().model.nodes[1].mass_kg, 20.0 + 0.5 * beads, 1e-9);
  // The rigid end's c.g. moves toward its attachment point by m/(M + m) of it.
  const Eigen::Vector3d r_B(1.5, 0.5, -0.3);
  const Eigen::Vector3d d_B = (0.5 * beads / (1000.0 + 0.5 * beads)) * r_B;
  const Eigen::Vector3d moved = reduction.reduced().nodes[0].p_IBcm_I - beaded.nodes[0].p_IBcm_I;
  EXPECT_LE((moved - beaded.nodes[0].q_IB.normalized() * d_B).norm(), 1e-12 * 3000.0);
  EXPECT_LE((reduction.reduced().model.links[0].a.p_BcmQ_B - (r_B - d_B)).norm(), 1e-12);
}

TEST(RiserReductionTest, ExpandedSegmentsCarryTheReducedRisersTension) {
  PhaseState beaded = RingingPhase();
  const ReducedRisers reduction(beaded, FindReducibleRisers(beaded));
  const MultibodySystem reduced(reduction.reduced().model);
  const PhaseState back = reduction.Expand(reduction.reduced().nodes);
  const MultibodySystem resolved(back.model);
  const double t = reduced.CalcLink(0.0, reduced.PackState(reduction.reduced().nodes), 0).tension_N;
  ASSERT_GT(t, 1e4);  // stretched ~1 m at 5e4 N/m
  std::vector<LinkState> links;
  resolved.CalcLinks(0.0, resolved.PackState(back.nodes), &links);
  ASSERT_EQ(links.size(), 7u);
  // On the chord every segment has 1/7 of the stretch and rate at 7× the stiffness and
  // damping: one tension, the massless link's at the expanded ends' motion (the ends move
  // when the angular momentum is given back, so it is not the reduced state's `t`).
  PhaseState ends = reduction.reduced();
  ends.nodes[0] = back.nodes[0];
  ends.nodes[1] = back.nodes[1];
  ends.model.links[0].a.p_BcmQ_B = back.model.links[0].a.p_BcmQ_B;  // from the beaded c.g.
  ends.model.nodes[0] = back.model.nodes[0];
  ends.model.nodes[1] = back.model.nodes[1];
  const MultibodySystem chord(ends.model);
  const double t_chord = chord.CalcLink(0.0, chord.PackState(ends.nodes), 0).tension_N;
  for (const LinkState& l : links) EXPECT_NEAR(l.tension_N, t_chord, 1e-9 * t_chord);
}

// A steady hang: a rigid body under a drag-area chute on a 6-bead riser, falling at the
// chute's terminal speed, and a payload on a slack tether below the body (9 m of its 10 m)
// falling free from rest relative to it: the tether snaps taut at ~0.45 s, a snatch that
// reaches the riser through the body.
SequenceCase SnatchCase() {
  SequenceCase c;
  c.title = "snatch on a reduced riser";
  c.initial = seqtest::EmptyModel();
  c.initial.nodes.push_back(RigidBody("body", 1000.0));
  Node chute = PointMass("chute", 20.0);
  chute.aero.kind = NodeAero::Kind::kDragArea;
  const double weight = (1000.0 + 20.0 + 10.0) * seqtest::kG;
  const double v = 50.0;
  const double cds = weight / (0.5 * seqtest::kRho * v * v);
  chute.aero.drag_area.from_m2 = chute.aero.drag_area.to_m2 = cds;
  c.initial.nodes.push_back(chute);
  c.initial.nodes.push_back(PointMass("payload", 200.0));
  c.initial.links.push_back(seqtest::Spring("tether", 0, 2, 10.0, 1e5));
  const double stretch = (1000.0 + 10.0) * seqtest::kG / 5e4;  // the body and half the beads
  c.initial_state = {At({0.0, 0.0, 3000.0}, {0.0, 0.0, -v}),
                     At({0.0, 0.0, 3000.0 + 20.0 + stretch}, {0.0, 0.0, -v}),
                     At({0.0, 0.0, 2991.0}, {0.0, 0.0, -v})};
  Riser r;
  r.name = "riser";
  r.a = {0, Eigen::Vector3d::Zero()};
  r.b = {1, Eigen::Vector3d::Zero()};
  r.law.form = LinkLaw::Form::kLinear;
  r.law.rest_length_m = 20.0;
  r.law.stiffness_N_per_m = 5e4;   // EA = 1e6 N: c = 1414 m/s, L0/c = 14.1 ms
  r.law.damping_Ns_per_m = 300.0;  // overdamps the chain's highest modes
  r.mass_per_length_kg_per_m = 0.5;
  r.bead_count = 6;
  c.initial_risers = {r};
  c.t_end_s = 0.8;
  c.output_interval_s = 0.005;
  return c;
}

struct SnatchRun {
  SequenceResult result;
  double t_stretch = NAN;   // [s] the tether's line stretch, from the rows (linear)
  bool rows_have_beads = true;
  std::vector<std::array<double, 2>> spread;  // (t, relative spread of the segments' tensions)
};

// The largest spread at rows inside (inside = true) or outside the reduced spans, from 0.1 s.
double WorstSpread(const SnatchRun& run, bool inside) {
  double worst = 0.0;
  for (const auto& [t, s] : run.spread) {
    bool in = false;
    for (const auto& span : run.result.reduced_spans_s) in = in || (t > span[0] && t < span[1]);
    if (t > 0.1 && in == inside) worst = std::max(worst, s);
  }
  return worst;
}

SnatchRun RunSnatch(bool reduce, const SequenceCase& c = SnatchCase()) {
  SequenceOptions o;
  o.reduce_risers = reduce;
  SnatchRun out;
  double last_t = 0.0, last_l = 0.0;
  out.result = RunSequence(c, o, [&](const SequenceRow& row) {
    const Model& m = row.system->model();
    int tether = -1;
    std::vector<double> seg;
    for (std::size_t i = 0; i < m.links.size(); ++i) {
      if (m.links[i].name == "tether") tether = static_cast<int>(i);
      if (m.links[i].name.rfind("riser/seg", 0) == 0) seg.push_back(row.links[i].tension_N);
    }
    out.rows_have_beads = out.rows_have_beads && seg.size() == 7u && m.nodes.size() == 9u &&
                          m.links.size() == c.initial.links.size() + 7u;
    if (tether >= 0) {
      const double l = row.links[static_cast<std::size_t>(tether)].length_m;
      if (std::isnan(out.t_stretch) && l >= 10.0 && last_t > 0.0) {
        out.t_stretch = last_t + (10.0 - last_l) / (l - last_l) * (row.t_s - last_t);
      }
      last_t = row.t_s;
      last_l = l;
    }
    double lo = seg[0], hi = seg[0], mean = 0.0;
    for (double s : seg) {
      lo = std::min(lo, s);
      hi = std::max(hi, s);
      mean += s / 7.0;
    }
    out.spread.push_back({row.t_s, (hi - lo) / mean});
  });
  return out;
}

// [N] The largest peak of the riser's segments, and when (*t_s).
double RiserPeak(const SequenceResult& r, double* t_s) {
  double peak = 0.0;
  for (std::size_t i = 0; i < r.peaks.links.size(); ++i) {
    if (r.peaks.links[i].rfind("riser/seg", 0) == 0 && r.peaks.overall[i].tension_N > peak) {
      peak = r.peaks.overall[i].tension_N;
      *t_s = r.peaks.overall[i].t_s;
    }
  }
  return peak;
}

TEST(RiserReductionTest, SnatchOnAReducedRiserSwitchesBackAtTheLineStretch) {
  const SnatchRun resolved = RunSnatch(false);
  const SnatchRun reduced = RunSnatch(true);
  ASSERT_EQ(resolved.result.end, SequenceEnd::kEndTime) << resolved.result.error;
  ASSERT_EQ(reduced.result.end, SequenceEnd::kEndTime) << reduced.result.error;
  EXPECT_TRUE(resolved.result.reduced_spans_s.empty());
  // The hang settles (dwell 8 L0/c = 0.11 s after the first settled row) and is reduced
  // before the tether stretches at ~0.45 s (√(2·1 m/g)).
  ASSERT_GE(reduced.result.reduced_spans_s.size(), 1u);
  const auto& span = reduced.result.reduced_spans_s.front();
  EXPECT_LT(span[0], 0.3);
  ASSERT_FALSE(std::isnan(resolved.t_stretch));
  EXPECT_NEAR(resolved.t_stretch, std::sqrt(2.0 / seqtest::kG), 0.02);
  // The switch back is the stretch's located root (L² − L0² through 0), not a later sign of
  // it (the load's rate, which starts from 0 at the stretch): within the event bracket of
  // the rows' linear estimate (the rows are 5 ms apart: the estimate is good to ~1e-4 s).
  EXPECT_NEAR(span[1], reduced.t_stretch, 2e-4);
  EXPECT_NEAR(span[1], resolved.t_stretch, 1e-3);
  // The reduced rows keep the beads' and segments' columns, and in the reduced span the
  // segments carry one tension (the static shape).
  EXPECT_TRUE(reduced.rows_have_beads);
  EXPECT_LT(WorstSpread(reduced, true), 1e-9);
  EXPECT_GT(WorstSpread(resolved, false), 1e-4);  // the resolved riser's differ (its weight)
  // The snatch's peak in the riser, resolved through the wave in both (the reduced run is
  // beaded again from the stretch): within 0.5 % (issue 25's accuracy budget).
  double t_peak = 0.0;
  const double peak = RiserPeak(resolved.result, &t_peak);
  ASSERT_GT(peak, 1.05 * 1010.0 * seqtest::kG);  // above the hang's (the body, half the beads)
  ASSERT_GT(t_peak, resolved.t_stretch);          // the snatch's
  EXPECT_NEAR(RiserPeak(reduced.result, &t_peak), peak, 5e-3 * peak);
}

// An event expands the riser at its time; a load that changes within a few transit times
// keeps it resolved: at 0.3 s the chute's drag area ramps up by 50 % over 0.4 s, its load
// rising faster than the criterion's bound 0.01/14.1 ms = 0.71 T/s most of the way (with
// that bound lifted the riser is reduced again at 0.42 s, mid-ramp: the rate, not the
// segments' spread, keeps the beads).
TEST(RiserReductionTest, AnEventExpandsAndAFastLoadKeepsTheBeads) {
  SequenceCase c = SnatchCase();
  c.initial.links.clear();  // no tether: no snatch
  c.initial.nodes[2].name = "payload";
  Event ramp = seqtest::TimeEvent("ramp", 0.3);
  Action grow;
  grow.kind = Action::Kind::kSetDragArea;
  grow.name = "chute";
  grow.drag_area_m2 = 1.5 * c.initial.nodes[1].aero.drag_area.to_m2;
  grow.fill_s = 0.4;
  ramp.actions.push_back(grow);
  c.events.push_back(ramp);
  c.t_end_s = 1.5;
  const SnatchRun run = RunSnatch(true, c);
  ASSERT_EQ(run.result.end, SequenceEnd::kEndTime) << run.result.error;
  ASSERT_GE(run.result.reduced_spans_s.size(), 2u);
  const auto& first = run.result.reduced_spans_s.front();
  EXPECT_LT(first[0], 0.3);
  EXPECT_EQ(first[1], 0.3);  // the event's time: expanded before its actions
  for (const auto& span : run.result.reduced_spans_s) {
    // None reduced while the drag area ramps (to 0.7 s).
    EXPECT_FALSE(span[1] > 0.3 && span[0] < 0.7) << span[0] << " to " << span[1];
  }
  EXPECT_GT(run.result.reduced_spans_s.back()[0], 0.7);  // settled again after the ramp
}

}  // namespace
}  // namespace drogue::core::multibody
