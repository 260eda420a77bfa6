// Issue 22 item 2: a pack leaves its host without creating mass or momentum. At the
// deployment instant total mass, linear momentum and angular momentum (about the inertial
// origin, spins included) are unchanged; the pack starts with the velocity of the point it
// leaves (ω × r included); the host's points stay where they were; a released riser keeps its
// beads with the side that keeps it.

#include <cmath>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/sequence/apply_actions.h"
#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::sequence::ApplyEvent;
using drogue::core::multibody::CalcPointMotion;
using drogue::core::sequence::Event;
using drogue::core::sequence::FindLink;
using drogue::core::multibody::Link;
using drogue::core::multibody::LinkEnd;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeInitialState;
using drogue::core::sequence::PhaseState;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceRow;

namespace drogue::core::multibody {
namespace {

using seqtest::At;

/// [-] Relative change allowed of mass and momenta at the instant: the parallel-axis update
/// and a few rotations of O(10³) values, sums of ~10 terms: ~1e-15 each; 1e-12 is the issue's.
constexpr double kConservation = 1e-12;

// Free flight: no gravity, no air. A spinning rigid host of 500 kg (off-diagonal inertia),
// a pilot on a line from its nose point.
PhaseState SpinningHost() {
  PhaseState p;
  p.model = seqtest::EmptyModel();
  p.model.gravity.g = 0.0;
  Node host = seqtest::RigidBody("booster", 500.0);
  host.I_Bcm_B << 400.0, -12.0, 5.0, -12.0, 900.0, 8.0, 5.0, 8.0, 950.0;
  p.model.nodes = {host, seqtest::PointMass("pilot", 2.0)};
  p.model.links = {seqtest::Spring("bridle", 0, 1, 5.0, 1e3)};
  p.model.links[0].a.p_BcmQ_B = {3.0, 0.0, 0.0};
  NodeInitialState h = At({10.0, 20.0, 3000.0}, {50.0, -3.0, -80.0});
  h.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()));
  h.w_IB_B = {0.4, -1.1, 2.5};
  p.nodes = {h, At({13.0, 21.0, 3002.0}, {20.0, -3.0, -60.0})};
  return p;
}

Action Pack(Node node, const Eigen::Vector3d& at_point_B, const Eigen::Vector3d& offset_I) {
  Action a;
  a.kind = Action::Kind::kAddNode;
  a.node = std::move(node);
  a.at_node = "booster";
  a.at_point_B = at_point_B;
  a.offset_I = offset_I;
  a.carried = true;
  return a;
}

Event Deploy(std::vector<Action> actions) {
  Event e;
  e.name = "deploy";
  e.actions = std::move(actions);
  return e;
}

struct Totals {
  double mass = 0.0;
  Eigen::Vector3d momentum, angular_momentum;
};
Totals Of(const PhaseState& p) {
  const MultibodySystem system(p.model);
  const Eigen::VectorXd x = system.PackState(p.nodes);
  Totals t;
  for (const Node& n : p.model.nodes) t.mass += n.mass_kg;
  t.momentum = system.CalcLinearMomentum(x);
  t.angular_momentum = system.CalcAngularMomentum(x);
  return t;
}

void ExpectConserved(const Totals& before, const Totals& after) {
  EXPECT_NEAR(after.mass, before.mass, kConservation * before.mass);
  EXPECT_LT((after.momentum - before.momentum).norm(), kConservation * before.momentum.norm());
  EXPECT_LT((after.angular_momentum - before.angular_momentum).norm(),
            kConservation * before.angular_momentum.norm());
}

TEST(Deployment, PacksAndAStowedRiserConserveMassAndMomentaAtTheInstant) {
  const PhaseState before = SpinningHost();
  // A point-mass drogue at the nose, a rigid main (own inertia, own attitude) at an offset,
  // and the drogue's riser stowed in the booster (its 2 beads leave it where they sit).
  Node main = seqtest::RigidBody("main", 30.0);
  main.I_Bcm_B << 6.0, 0.5, 0.0, 0.5, 4.0, 0.2, 0.0, 0.2, 5.0;
  Action main_pack = Pack(main, {-4.0, 0.5, 0.3}, {0.1, -0.2, 0.05});
  main_pack.attitude_from_host = false;
  main_pack.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitY()));
  Action riser = seqtest::AddRiser("riser", "booster", "drogue", 10.0);
  riser.riser.a.p_BcmQ_B = {3.0, 0.0, 0.0};
  riser.carried_by = "booster";
  const PhaseState after = ApplyEvent(
      before, Deploy({Pack(seqtest::PointMass("drogue", 8.0), {3.0, 0.2, -0.1}, {0.0, 0.0, 0.4}),
                      main_pack, riser}),
      1.0);
  ASSERT_EQ(after.model.nodes.size(), 6u);
  ExpectConserved(Of(before), Of(after));
  // The host lost exactly the packs' and beads' mass: 500 − 8 − 30 − 2·(0.1·10/3).
  EXPECT_NEAR(after.model.nodes[0].mass_kg, 500.0 - 38.0 - 2.0 / 3.0, 1e-12);
}

TEST(Deployment, APackStartsWithTheVelocityOfThePointItLeaves) {
  const PhaseState before = SpinningHost();
  const Eigen::Vector3d at{3.0, 0.2, -0.1}, offset{0.0, 0.0, 0.4};
  const PhaseState after =
      ApplyEvent(before, Deploy({Pack(seqtest::PointMass("drogue", 8.0), at, offset)}), 1.0);
  const NodeInitialState& h = before.nodes[0];
  const Eigen::Matrix3d R_IB = h.q_IB.toRotationMatrix();
  const Eigen::Vector3d r_I = R_IB * at + offset;
  const Eigen::Vector3d w_I = R_IB * h.w_IB_B;
  const NodeInitialState& pack = after.nodes[2];
  EXPECT_LT((pack.p_IBcm_I - (h.p_IBcm_I + r_I)).norm(), 1e-12);
  // v = v_cg + ω × r, the offset's lever arm included (|ω × offset| ≈ 1 m/s here).
  EXPECT_LT((pack.v_IBcm_I - (h.v_IBcm_I + w_I.cross(r_I))).norm(), 1e-12);
  // Not the pilot's velocity: a pack a pilot will extract starts at the host's point.
  EXPECT_GT((pack.v_IBcm_I - before.nodes[1].v_IBcm_I).norm(), 10.0);
}

TEST(Deployment, TheHostsPointsStayWhereTheyWereAsItsCgMoves) {
  const PhaseState before = SpinningHost();
  const Eigen::Vector3d at{3.0, 0.2, -0.1};
  Action link;  // a link added after the pack left, at the case's point on the booster
  link.kind = Action::Kind::kAddLink;
  link.link = seqtest::Spring("riser", -1, -1, 10.0, 100.0);
  link.link.a.p_BcmQ_B = {3.0, 0.0, 0.0};
  link.end_a_node = "booster";
  link.end_b_node = "drogue";
  const PhaseState after =
      ApplyEvent(before, Deploy({Pack(seqtest::PointMass("drogue", 50.0), at, Eigen::Vector3d::Zero()), link}), 1.0);
  const auto point = [](const PhaseState& p, const LinkEnd& end, Eigen::Vector3d* v) {
    Eigen::Vector3d x;
    CalcPointMotion(p.model.nodes[0], p.nodes[0], end.p_BcmQ_B, &x, v);
    return x;
  };
  Eigen::Vector3d v_before, v_after, v_new;
  const Eigen::Vector3d x_before = point(before, before.model.links[0].a, &v_before);
  const Eigen::Vector3d x_after = point(after, after.model.links[0].a, &v_after);
  EXPECT_LT((x_after - x_before).norm(), 1e-12 * x_before.norm());  // the bridle's end
  EXPECT_LT((v_after - v_before).norm(), 1e-12 * v_before.norm());
  // The c.g. moved toward −r by m·|r|/(M − m) = 50·|at|/450.
  EXPECT_NEAR((after.nodes[0].p_IBcm_I - before.nodes[0].p_IBcm_I).norm(), 50.0 * at.norm() / 450.0,
              1e-12);
  // The link added later: at the case's point of the booster, where the bridle's end is.
  const Eigen::Vector3d x_new = point(after, after.model.links[1].a, &v_new);
  EXPECT_LT((x_new - x_before).norm(), 1e-12 * x_before.norm());
}

TEST(Deployment, ARunConservesMassAndMomentumAcrossTheDeployment) {
  // Free flight through the event: internal link forces only, so the linear momentum stays
  // to rounding over the run and the event rows (before/after) agree in all three.
  SequenceCase c;
  const PhaseState p = SpinningHost();
  c.initial = p.model;
  c.initial_state = p.nodes;
  c.t_end_s = 0.5;
  c.output_interval_s = 0.1;
  Event e = seqtest::TimeEvent("deploy", 0.25);
  e.actions = {Pack(seqtest::PointMass("drogue", 8.0), {3.0, 0.2, -0.1}, Eigen::Vector3d::Zero())};
  c.events = {e};
  std::vector<Totals> at_event;
  std::vector<Eigen::Vector3d> momentum;
  RunSequence(c, {}, [&](const SequenceRow& row) {
    const Eigen::VectorXd& x = *row.x;
    momentum.push_back(row.system->CalcLinearMomentum(x));
    if (row.kind != SequenceRow::Kind::kBeforeEvent && row.kind != SequenceRow::Kind::kEvent) return;
    Totals t;
    for (const Node& n : row.system->model().nodes) t.mass += n.mass_kg;
    t.momentum = momentum.back();
    t.angular_momentum = row.system->CalcAngularMomentum(x);
    at_event.push_back(t);
  });
  ASSERT_EQ(at_event.size(), 2u);
  ExpectConserved(at_event[0], at_event[1]);
  // [-] ~60 steps of sums of ~10 terms: 1e-12 of |p|.
  for (const Eigen::Vector3d& l : momentum) {
    EXPECT_LT((l - momentum.front()).norm(), 1e-12 * momentum.front().norm());
  }
}

TEST(Deployment, AReleasedRiserKeepsItsBeadsWithTheSideThatKeepsIt) {
  PhaseState p = SpinningHost();
  Action riser = seqtest::AddRiser("riser", "booster", "drogue", 10.0);
  riser.riser.drag_coefficient = 1.0;
  riser.riser.diameter_m = 0.05;
  p = ApplyEvent(p, Deploy({Pack(seqtest::PointMass("drogue", 8.0), {-3.0, 0.0, 0.0}, {0.0, 0.0, -1.0}), riser}), 0.0);
  const Totals before = Of(p);
  Action cut;
  cut.kind = Action::Kind::kRemoveLink;
  cut.name = "riser";
  Event release;
  release.name = "release";
  release.actions = {cut};
  const PhaseState kept_by_drogue = ApplyEvent(p, release, 0.0);
  ASSERT_EQ(kept_by_drogue.model.nodes.size(), 5u);  // booster, pilot, drogue, 2 beads
  ExpectConserved(before, Of(kept_by_drogue));        // nothing left the run
  ASSERT_EQ(kept_by_drogue.model.links.size(), 3u);   // bridle, riser/seg2, riser/seg3
  EXPECT_EQ(FindLink(kept_by_drogue.model, "riser/seg1"), -1);
  for (const Link& l : kept_by_drogue.model.links) {
    if (l.name != "bridle") {
      EXPECT_NE(kept_by_drogue.model.nodes[static_cast<std::size_t>(l.a.node)].name, "booster");
    }
  }
  // Removing the drogue later takes its riser with it; removing the booster does not.
  Action drop;
  drop.kind = Action::Kind::kRemoveNode;
  drop.name = "booster";
  Event away;
  away.name = "away";
  away.actions = {drop};
  EXPECT_EQ(ApplyEvent(kept_by_drogue, away, 0.0).model.nodes.size(), 4u);
  // Kept by the booster: cut at the drogue's end.
  release.actions[0].kept_by = "booster";
  const PhaseState kept_by_booster = ApplyEvent(p, release, 0.0);
  EXPECT_EQ(FindLink(kept_by_booster.model, "riser/seg3"), -1);
  EXPECT_GE(FindLink(kept_by_booster.model, "riser/seg1"), 0);
  const MultibodySystem check(kept_by_booster.model);  // the free bead's drag is valid
  release.actions[0].kept_by = "pilot";
  seqtest::ExpectInputError([&] { ApplyEvent(p, release, 0.0); },
                            {"event 'release'", "kept_by = 'pilot' is not an end of riser 'riser'"});
  release.actions[0].name = "bridle";  // a massless link: nothing to keep
  release.actions[0].kept_by = "booster";
  seqtest::ExpectInputError([&] { ApplyEvent(p, release, 0.0); },
                            {"kept_by = 'booster' but 'bridle' is not a riser with beads"});
}

TEST(Deployment, ErrorsNameThePackItsMassAndTheHost) {
  const PhaseState p = SpinningHost();
  seqtest::ExpectInputError(
      [&] { ApplyEvent(p, Deploy({Pack(seqtest::PointMass("drogue", 500.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero())}), 0.0); },
      {"event 'deploy', action 1 (add_body)", "pack 'drogue' (body.mass) of mass 500 kg",
       "not lighter than its host 'booster' (500 kg there)"});
  Action unknown = Pack(seqtest::PointMass("drogue", 5.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  unknown.at_node = "boster";
  seqtest::ExpectInputError([&] { ApplyEvent(p, Deploy({unknown}), 0.0); },
                            {"action 1 (add_body)", "unknown host node 'boster'"});
  // 400 kg at 10 m off the axis leaves the host's moments unphysical.
  seqtest::ExpectInputError(
      [&] { ApplyEvent(p, Deploy({Pack(seqtest::PointMass("drogue", 400.0), {0.0, 10.0, 0.0}, Eigen::Vector3d::Zero())}), 0.0); },
      {"pack 'drogue'", "leaves host 'booster' with inertia", "not positive definite"});
  Action riser = seqtest::AddRiser("riser", "booster", "pilot", 10.0);
  riser.carried_by = "nobody";
  seqtest::ExpectInputError([&] { ApplyEvent(p, Deploy({riser}), 0.0); },
                            {"action 1 (add_riser)", "carried_by = unknown body 'nobody'"});
}

}  // namespace
}  // namespace drogue::core::multibody
