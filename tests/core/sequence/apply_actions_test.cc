// ApplyEvent: each action on a phase's model and state, the state carried by node name.

#include <cmath>

#include <gtest/gtest.h>

#include "core/sequence/apply_actions.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::sequence::ApplyEvent;
using drogue::core::sequence::Event;
using drogue::core::multibody::NodeInitialState;
using drogue::core::sequence::PhaseState;

namespace drogue::core::multibody {
namespace {

using seqtest::At;

/// [m], [m/s], [rad/s] Placement of an added node against the hand-computed formulas: one
/// rotation and a cross product of O(1–10) values, a few ulps.
constexpr double kPlacementTolerance = 1e-12;

// A tumbling rigid host "booster" and a point mass "pilot" on a line.
PhaseState HostPhase() {
  PhaseState p;
  p.model = seqtest::EmptyModel();
  p.model.nodes = {seqtest::RigidBody("booster", 500.0), seqtest::PointMass("pilot", 2.0)};
  p.model.links = {seqtest::Spring("pilot_line", 0, 1, 5.0, 1e3)};
  p.model.links[0].a.p_BcmQ_B = {-2.0, 0.0, 0.0};
  NodeInitialState host = At({10.0, 20.0, 3000.0}, {50.0, -3.0, -80.0});
  host.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()));
  host.w_IB_B = {0.4, -1.1, 2.5};
  p.nodes = {host, At({5.0, 20.0, 3001.0}, {48.0, -3.0, -79.0})};
  return p;
}

Event OneAction(const std::string& name, const Action& a) {
  Event e;
  e.name = name;
  e.actions = {a};
  return e;
}

TEST(ApplyActions, AddedNodeMovesWithTheHostPoint) {
  const PhaseState before = HostPhase();
  Action add;
  add.kind = Action::Kind::kAddNode;
  add.node = seqtest::PointMass("drogue", 8.0);
  add.at_node = "booster";
  add.at_point_B = {-3.0, 0.5, 0.2};
  add.offset_I = {0.0, 0.0, -0.1};
  const PhaseState after = ApplyEvent(before, OneAction("deploy", add), 1.0);
  ASSERT_EQ(after.model.nodes.size(), 3u);
  EXPECT_EQ(after.model.nodes[2].name, "drogue");
  const NodeInitialState& h = before.nodes[0];
  const Eigen::Matrix3d R_IB = h.q_IB.toRotationMatrix();
  const Eigen::Vector3d p = h.p_IBcm_I + R_IB * add.at_point_B + add.offset_I;
  // The host point's velocity with the offset's lever arm (issue 22 item 2: it lacked
  // ω × offset, 0.27 m/s here).
  const Eigen::Vector3d v = h.v_IBcm_I + (R_IB * h.w_IB_B).cross(R_IB * add.at_point_B + add.offset_I);
  EXPECT_LT((after.nodes[2].p_IBcm_I - p).norm(), kPlacementTolerance);
  EXPECT_LT((after.nodes[2].v_IBcm_I - v).norm(), kPlacementTolerance);
  // The nodes already there keep their state exactly.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(after.nodes[i].p_IBcm_I, before.nodes[i].p_IBcm_I);
    EXPECT_EQ(after.nodes[i].v_IBcm_I, before.nodes[i].v_IBcm_I);
    EXPECT_EQ(after.nodes[i].w_IB_B, before.nodes[i].w_IB_B);
  }
  // Nodes are added as new mass: the run's momentum grows by the node's m·v_point (the host
  // is not lightened; apply_actions.h says why).
  const auto momentum = [](const PhaseState& s) {
    Eigen::Vector3d l = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
      l += s.model.nodes[i].mass_kg * s.nodes[i].v_IBcm_I;
    }
    return l;
  };
  EXPECT_LT((momentum(after) - momentum(before) - 8.0 * v).norm(), 1e3 * kPlacementTolerance);
}

TEST(ApplyActions, AddedRigidBodyTakesTheHostsAngularVelocity) {
  const PhaseState before = HostPhase();
  Action add;
  add.kind = Action::Kind::kAddNode;
  add.node = seqtest::RigidBody("canopy", 30.0);
  add.at_node = "booster";
  add.attitude_from_host = false;
  add.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitY()));
  const PhaseState after = ApplyEvent(before, OneAction("deploy", add), 1.0);
  const NodeInitialState& h = before.nodes[0];
  const NodeInitialState& n = after.nodes[2];
  EXPECT_LT((n.p_IBcm_I - h.p_IBcm_I).norm(), kPlacementTolerance);  // at the c.g.
  EXPECT_LT(n.q_IB.angularDistance(add.q_IB), kPlacementTolerance);
  // The same ω in I: R_IB_host w_host = R_IB_new w_new.
  EXPECT_LT((n.q_IB * n.w_IB_B - h.q_IB * h.w_IB_B).norm(), kPlacementTolerance);
  EXPECT_GT((n.w_IB_B - h.w_IB_B).norm(), 0.1);  // expressed in the new axes

  add.attitude_from_host = true;
  const PhaseState same = ApplyEvent(before, OneAction("deploy", add), 1.0);
  EXPECT_LT(same.nodes[2].q_IB.angularDistance(h.q_IB), kPlacementTolerance);
  EXPECT_LT((same.nodes[2].w_IB_B - h.w_IB_B).norm(), kPlacementTolerance);
}

TEST(ApplyActions, AddLinkResolvesEndsByName) {
  PhaseState before = HostPhase();
  before.model.links.clear();
  Action add;
  add.kind = Action::Kind::kAddLink;
  add.link = seqtest::Spring("bridle", -1, -1, 2.0, 10.0);
  add.link.a.p_BcmQ_B = {1.0, 0.0, 0.0};
  add.end_a_node = "booster";
  add.end_b_node = "pilot";
  const PhaseState after = ApplyEvent(before, OneAction("attach", add), 0.0);
  ASSERT_EQ(after.model.links.size(), 1u);
  EXPECT_EQ(after.model.links[0].a.node, 0);
  EXPECT_EQ(after.model.links[0].b.node, 1);
  EXPECT_EQ(after.model.links[0].a.p_BcmQ_B, Eigen::Vector3d(1.0, 0.0, 0.0));
}

// booster – riser (2 beads) – canopy, and the pilot line.
PhaseState WithRiser() {
  PhaseState p = HostPhase();
  Action add;
  add.kind = Action::Kind::kAddNode;
  add.node = seqtest::PointMass("canopy", 20.0);
  add.at_node = "booster";
  add.offset_I = {-9.0, 0.0, 0.0};
  const Action riser = seqtest::AddRiser("riser", "booster", "canopy", 10.0);
  Event e;
  e.name = "deploy";
  e.actions = {add, riser};
  return ApplyEvent(p, e, 0.0);
}

TEST(ApplyActions, RiserBeadsOnTheChord) {
  const PhaseState p = WithRiser();
  ASSERT_EQ(p.model.nodes.size(), 5u);
  ASSERT_EQ(p.risers.size(), 1u);
  EXPECT_EQ(p.risers[0].beads, (std::vector<std::string>{"riser/bead1", "riser/bead2"}));
  EXPECT_EQ(p.risers[0].links.size(), 3u);
  const Eigen::Vector3d a = p.nodes[0].p_IBcm_I, b = p.nodes[2].p_IBcm_I;
  EXPECT_LT((p.nodes[3].p_IBcm_I - (a + (b - a) / 3.0)).norm(), kPlacementTolerance);
  EXPECT_LT((p.nodes[4].p_IBcm_I - (a + 2.0 * (b - a) / 3.0)).norm(), kPlacementTolerance);
}

// A released riser stays with the side that keeps it (issue 22 item 2; it used to leave the
// run with its beads): tests/core/sequence/deployment_test.cc.
TEST(ApplyActions, ReleasingARiserKeepsItsBeads) {
  Action cut;
  cut.kind = Action::Kind::kRemoveLink;
  cut.name = "riser";
  const PhaseState p = ApplyEvent(WithRiser(), OneAction("release", cut), 0.0);
  EXPECT_EQ(p.model.nodes.size(), 5u);
  ASSERT_EQ(p.model.links.size(), 3u);
  EXPECT_EQ(p.model.links[0].name, "pilot_line");
  EXPECT_EQ(p.model.links[1].name, "riser/seg2");
  ASSERT_EQ(p.risers.size(), 1u);
  EXPECT_EQ(p.risers[0].end_a_node, "");
  EXPECT_EQ(p.risers[0].end_b_node, "canopy");
}

TEST(ApplyActions, RemovingANodeRemovesItsLinksAndRisers) {
  const PhaseState before = WithRiser();
  Action cut;
  cut.kind = Action::Kind::kRemoveNode;
  cut.name = "booster";
  const PhaseState p = ApplyEvent(before, OneAction("separate", cut), 0.0);
  ASSERT_EQ(p.model.nodes.size(), 2u);
  EXPECT_EQ(p.model.nodes[0].name, "pilot");
  EXPECT_EQ(p.model.nodes[1].name, "canopy");
  EXPECT_TRUE(p.model.links.empty());
  EXPECT_TRUE(p.risers.empty());
  // Carried by name: the canopy was node 2, now 1.
  EXPECT_EQ(p.nodes[1].p_IBcm_I, before.nodes[2].p_IBcm_I);
  EXPECT_EQ(p.nodes[0].v_IBcm_I, before.nodes[1].v_IBcm_I);
}

TEST(ApplyActions, RemovingANodeRenumbersTheLinksThatStay) {
  PhaseState before = WithRiser();
  Action cut;
  cut.kind = Action::Kind::kRemoveNode;
  cut.name = "pilot";
  const PhaseState p = ApplyEvent(before, OneAction("drop", cut), 0.0);
  ASSERT_EQ(p.model.links.size(), 3u);  // the pilot line left
  EXPECT_EQ(p.model.links[0].name, "riser/seg1");
  EXPECT_EQ(p.model.nodes[static_cast<std::size_t>(p.model.links[0].a.node)].name, "booster");
  EXPECT_EQ(p.model.nodes[static_cast<std::size_t>(p.model.links[0].b.node)].name, "riser/bead1");
  EXPECT_EQ(p.model.nodes[static_cast<std::size_t>(p.model.links[2].b.node)].name, "canopy");
}

TEST(ApplyActions, ErrorsNameTheEventTheActionAndTheName) {
  const PhaseState p = HostPhase();
  Action add;
  add.kind = Action::Kind::kAddLink;
  add.link = seqtest::Spring("bridle", -1, -1, 2.0, 10.0);
  add.end_a_node = "booster";
  add.end_b_node = "drouge";
  Event e;
  e.name = "attach";
  Action ok;
  ok.kind = Action::Kind::kRemoveLink;
  ok.name = "pilot_line";
  e.actions = {ok, add};
  seqtest::ExpectInputError([&] { ApplyEvent(p, e, 0.0); },
                            {"event 'attach'", "action 2 (add_link)", "'drouge'", "end b"});
  Action area;
  area.kind = Action::Kind::kSetDragArea;
  area.name = "pilot";
  area.drag_area_m2 = 1.0;
  seqtest::ExpectInputError([&] { ApplyEvent(p, OneAction("open", area), 0.0); },
                            {"event 'open'", "action 1 (set_drag_area)", "no drag area"});
  Action twice;
  twice.kind = Action::Kind::kAddNode;
  twice.node = seqtest::PointMass("pilot", 1.0);
  twice.at_node = "booster";
  seqtest::ExpectInputError([&] { ApplyEvent(p, OneAction("again", twice), 0.0); },
                            {"event 'again'", "'pilot' exists already"});
  Action gone;
  gone.kind = Action::Kind::kRemoveNode;
  gone.name = "main";
  seqtest::ExpectInputError([&] { ApplyEvent(p, OneAction("cut", gone), 0.0); },
                            {"action 1 (remove_body)", "unknown node 'main'"});
}

}  // namespace
}  // namespace drogue::core::multibody
