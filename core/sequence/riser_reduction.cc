#include "core/sequence/riser_reduction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "core/multibody/link_law.h"
#include "core/multibody/node_kinematics.h"

using drogue::core::multibody::CalcLinkTension;
using drogue::core::multibody::CalcPointMotion;
using drogue::core::multibody::Link;
using drogue::core::multibody::LinkEnd;
using drogue::core::multibody::LinkLaw;
using drogue::core::multibody::LinkState;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::multibody::UnpackNode;

namespace drogue::core::sequence {
namespace {

Eigen::Matrix3d Parallel(const Eigen::Vector3d& r) {
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

// [N] The smallest slope EA of a law (the slowest wave).
double SmallestAxialStiffness(const LinkLaw& law) {
  if (law.form == LinkLaw::Form::kLinear) return law.stiffness_N_per_m * law.rest_length_m;
  double ea = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < law.strain.size(); ++i) {
    ea = std::min(ea, (law.load_N[i] - law.load_N[i - 1]) / (law.strain[i] - law.strain[i - 1]));
  }
  return ea;
}

// The bead fraction s_i = i/(n + 1) of bead index i (0-based) of n.
double Fraction(std::size_t i, std::size_t n) {
  return static_cast<double>(i + 1) / static_cast<double>(n + 1);
}

// The angular velocity change of rigid node `node` that adds dL_I [kg m²/s] to the phase.
void AddSpin(const Node& node, NodeInitialState* s, const Eigen::Vector3d& dL_I) {
  const Eigen::Quaterniond q = s->q_IB.normalized();
  s->w_IB_B += node.I_Bcm_B.inverse() * (q.conjugate() * dL_I);
}

}  // namespace

std::vector<ReducibleRiser> FindReducibleRisers(const PhaseState& phase) {
  std::vector<ReducibleRiser> out;
  const Model& m = phase.model;
  for (const RiserParts& r : phase.risers) {
    if (r.end_a_node.empty() || r.end_b_node.empty() || r.beads.size() < 2 ||
        r.links.size() != r.beads.size() + 1) {
      continue;
    }
    ReducibleRiser rr;
    rr.name = r.name;
    for (const std::string& b : r.beads) rr.beads.push_back(FindNode(m, b));
    for (const std::string& l : r.links) rr.segments.push_back(FindLink(m, l));
    const Link& first = m.links[static_cast<std::size_t>(rr.segments.front())];
    const Link& last = m.links[static_cast<std::size_t>(rr.segments.back())];
    rr.a = first.a;
    rr.b = last.b;
    const bool rigid_end =
        m.nodes[static_cast<std::size_t>(rr.a.node)].kind == Node::Kind::kRigidBody ||
        m.nodes[static_cast<std::size_t>(rr.b.node)].kind == Node::Kind::kRigidBody;
    if (!rigid_end || rr.a.node == rr.b.node) continue;
    // The whole riser's law from a segment's (ExpandRiser's scaling undone).
    const double parts = static_cast<double>(rr.segments.size());
    rr.law = first.law;
    rr.law.rest_length_m = r.rest_length_m;
    rr.law.damping_Ns_per_m = first.law.damping_Ns_per_m / parts;
    rr.law.stiffness_N_per_m = first.law.stiffness_N_per_m / parts;
    double mass = 0.0;
    for (int b : rr.beads) mass += m.nodes[static_cast<std::size_t>(b)].mass_kg;
    const double mu = mass * parts / (parts - 1.0) / r.rest_length_m;  // beads: n/(n+1) of μL0
    rr.transit_s = r.rest_length_m / std::sqrt(SmallestAxialStiffness(rr.law) / mu);
    out.push_back(std::move(rr));
  }
  return out;
}

Eigen::Vector3d CalcPhaseMomentum(const PhaseState& phase) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < phase.nodes.size(); ++i) {
    p += phase.model.nodes[i].mass_kg * phase.nodes[i].v_IBcm_I;
  }
  return p;
}

namespace {

// [kg m²/s] CalcPhaseAngularMomentum of `model`'s nodes at the states `nodes`.
Eigen::Vector3d CalcAngularMomentum(const Model& model, const std::vector<NodeInitialState>& nodes) {
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = model.nodes[i];
    const NodeInitialState& s = nodes[i];
    l += n.mass_kg * s.p_IBcm_I.cross(s.v_IBcm_I);
    if (n.kind == Node::Kind::kRigidBody) l += s.q_IB.normalized() * (n.I_Bcm_B * s.w_IB_B);
  }
  return l;
}

}  // namespace

Eigen::Vector3d CalcPhaseAngularMomentum(const PhaseState& phase) {
  return CalcAngularMomentum(phase.model, phase.nodes);
}

ReducedRisers::ReducedRisers(const PhaseState& beaded, std::vector<ReducibleRiser> risers)
    : beaded_(beaded), risers_(std::move(risers)) {
  const Model& bm = beaded_.model;
  std::set<int> drop_nodes, drop_links;
  std::set<std::string> reduced_names;
  for (const ReducibleRiser& r : risers_) {
    drop_nodes.insert(r.beads.begin(), r.beads.end());
    drop_links.insert(r.segments.begin(), r.segments.end());
    reduced_names.insert(r.name);
  }
  // The model without the beads and segments, every index renumbered.
  reduced_of_.assign(bm.nodes.size(), -1);
  std::vector<int> link_map(bm.links.size(), -1);
  Model& rm = reduced_.model;
  rm.environment = bm.environment;
  rm.gravity = bm.gravity;
  rm.case_1974 = bm.case_1974;
  for (std::size_t i = 0; i < bm.nodes.size(); ++i) {
    if (drop_nodes.count(static_cast<int>(i))) continue;
    reduced_of_[i] = static_cast<int>(rm.nodes.size());
    rm.nodes.push_back(bm.nodes[i]);
    reduced_.nodes.push_back(beaded_.nodes[i]);
  }
  for (std::size_t i = 0; i < bm.links.size(); ++i) {
    if (drop_links.count(static_cast<int>(i))) continue;
    link_map[i] = static_cast<int>(rm.links.size());
    Link l = bm.links[i];
    l.a.node = reduced_of_[static_cast<std::size_t>(l.a.node)];
    l.b.node = reduced_of_[static_cast<std::size_t>(l.b.node)];
    rm.links.push_back(std::move(l));
  }
  for (Node& n : rm.nodes) {
    for (int& tl : n.aero.tangent_links) {
      if (tl >= 0) tl = link_map[static_cast<std::size_t>(tl)];
    }
  }
  for (const ReducibleRiser& r : risers_) {
    Link l{r.name, r.a, r.b, r.law};
    l.a.node = reduced_of_[static_cast<std::size_t>(r.a.node)];
    l.b.node = reduced_of_[static_cast<std::size_t>(r.b.node)];
    rm.links.push_back(std::move(l));
  }
  for (const RiserParts& p : beaded_.risers) {
    if (!reduced_names.count(p.name)) reduced_.risers.push_back(p);
  }
  reduced_.p_BrefBcm_B = beaded_.p_BrefBcm_B;

  // The lever rule: each bead's mass and momentum shared by its two ends, a rigid end's share
  // at its attachment point r_B (from its c.g., body axes): its first mass moment Σ m·r_B and
  // its second, Σ m·(|r|²E − r rᵀ), kept per node.
  const std::size_t nn = bm.nodes.size();
  std::vector<double> mass(nn, 0.0);
  std::vector<Eigen::Vector3d> momentum(nn, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> moment(nn, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> second(nn, Eigen::Matrix3d::Zero());
  const auto share = [&](const LinkEnd& end, double m, const Eigen::Vector3d& v) {
    const auto e = static_cast<std::size_t>(end.node);
    mass[e] += m;
    momentum[e] += m * v;
    moment[e] += m * end.p_BcmQ_B;
    second[e] += m * Parallel(end.p_BcmQ_B);
  };
  for (const ReducibleRiser& r : risers_) {
    for (std::size_t i = 0; i < r.beads.size(); ++i) {
      const auto b = static_cast<std::size_t>(r.beads[i]);
      const double s = Fraction(i, r.beads.size());
      const double m = bm.nodes[b].mass_kg;
      const Eigen::Vector3d& v = beaded_.nodes[b].v_IBcm_I;
      share(r.a, (1.0 - s) * m, v);
      share(r.b, s * m, v);
    }
    if (spin_node_ < 0) {
      spin_node_ = bm.nodes[static_cast<std::size_t>(r.a.node)].kind == Node::Kind::kRigidBody
                       ? r.a.node
                       : r.b.node;
    }
  }
  for (std::size_t i = 0; i < nn; ++i) {
    if (!(mass[i] > 0.0)) continue;
    Lump lump;
    lump.beaded_node = static_cast<int>(i);
    lump.reduced_node = reduced_of_[i];
    lump.mass_kg = mass[i];
    Node& n = rm.nodes[static_cast<std::size_t>(lump.reduced_node)];
    NodeInitialState& s = reduced_.nodes[static_cast<std::size_t>(lump.reduced_node)];
    const double m0 = n.mass_kg;
    const double m1 = m0 + mass[i];
    s.v_IBcm_I = (m0 * s.v_IBcm_I + momentum[i]) / m1;
    n.mass_kg = m1;
    if (n.kind == Node::Kind::kRigidBody) {
      // About the new c.g. d = Σm·r/m1: I + m0·par(d) + Σm·par(r − d) = I + Σm·par(r) − m1·par(d).
      lump.d_B = moment[i] / m1;
      n.I_Bcm_B += second[i] - m1 * Parallel(lump.d_B);
      n.I_Bcm_B = 0.5 * (n.I_Bcm_B + n.I_Bcm_B.transpose());
      s.p_IBcm_I += s.q_IB.normalized() * lump.d_B;
      for (Link& l : rm.links) {
        if (l.a.node == lump.reduced_node) l.a.p_BcmQ_B -= lump.d_B;
        if (l.b.node == lump.reduced_node) l.b.p_BcmQ_B -= lump.d_B;
      }
      if (n.aero.kind == NodeAero::Kind::kForebodyTables) n.aero.forebody.p_BcmBo_B -= lump.d_B;
      reduced_.p_BrefBcm_B.try_emplace(n.name, Eigen::Vector3d::Zero()).first->second += lump.d_B;
    }
    lumps_.push_back(lump);
  }
  // The angular momentum the lumping left out goes into the rigid end's spin.
  const int spin = reduced_of_[static_cast<std::size_t>(spin_node_)];
  AddSpin(rm.nodes[static_cast<std::size_t>(spin)], &reduced_.nodes[static_cast<std::size_t>(spin)],
          CalcPhaseAngularMomentum(beaded_) - CalcPhaseAngularMomentum(reduced_));
}

PhaseState ReducedRisers::Expand(const std::vector<NodeInitialState>& reduced_nodes) const {
  PhaseState out = beaded_;
  ExpandNodes(reduced_nodes, &out.nodes);
  return out;
}

void ReducedRisers::ExpandNodes(const std::vector<NodeInitialState>& reduced_nodes,
                                std::vector<NodeInitialState>* beaded_nodes) const {
  const Model& bm = beaded_.model;
  std::vector<NodeInitialState>& nodes = *beaded_nodes;
  nodes.resize(bm.nodes.size());
  for (std::size_t i = 0; i < bm.nodes.size(); ++i) {
    if (reduced_of_[i] >= 0) nodes[i] = reduced_nodes[static_cast<std::size_t>(reduced_of_[i])];
  }
  // A rigid end's c.g. back where the beaded body has it; the rigid motion is the same.
  for (const Lump& lump : lumps_) {
    if (bm.nodes[static_cast<std::size_t>(lump.beaded_node)].kind != Node::Kind::kRigidBody) continue;
    NodeInitialState& s = nodes[static_cast<std::size_t>(lump.beaded_node)];
    const Eigen::Quaterniond q = s.q_IB.normalized();
    s.p_IBcm_I -= q * lump.d_B;
    s.v_IBcm_I -= q * s.w_IB_B.cross(lump.d_B);
  }
  // The beads on the chord, with the velocity interpolated between the ends' points.
  for (const ReducibleRiser& r : risers_) {
    Eigen::Vector3d p_a, v_a, p_b, v_b;
    CalcPointMotion(bm.nodes[static_cast<std::size_t>(r.a.node)],
                    nodes[static_cast<std::size_t>(r.a.node)], r.a.p_BcmQ_B, &p_a, &v_a);
    CalcPointMotion(bm.nodes[static_cast<std::size_t>(r.b.node)],
                    nodes[static_cast<std::size_t>(r.b.node)], r.b.p_BcmQ_B, &p_b, &v_b);
    for (std::size_t i = 0; i < r.beads.size(); ++i) {
      const double s = Fraction(i, r.beads.size());
      NodeInitialState& bead = nodes[static_cast<std::size_t>(r.beads[i])];
      bead = NodeInitialState{};
      bead.p_IBcm_I = p_a + s * (p_b - p_a);
      bead.v_IBcm_I = v_a + s * (v_b - v_a);
    }
  }
  // The angular momentum the chord's beads lack (or have over) the reduced phase's: taken up
  // by the rigid end's motion (Δv of its c.g., Δω), its beads' velocities still interpolated
  // between the ends' points (bead i moves by f_i·(Δv + Δω × r), f_i its lever share of that
  // end, r the end's point from its c.g.) and the momentum unchanged: the 6×6 system
  //   (M + Σw)·Δv − Σ w·[r]×·Δω = 0,
  //   (M·[p]× + Σ[ρ]×)·Δv + (R I Rᵀ − Σ[ρ]×[r]×)·Δω = ΔL,
  // w = Σ m_i f_i, ρ = Σ m_i f_i p_i over each riser's beads at that end.
  const Eigen::Vector3d dL =
      CalcAngularMomentum(reduced_.model, reduced_nodes) - CalcAngularMomentum(bm, nodes);
  const auto spin = static_cast<std::size_t>(spin_node_);
  const Node& body = bm.nodes[spin];
  NodeInitialState& bs = nodes[spin];
  const Eigen::Matrix3d R = bs.q_IB.normalized().toRotationMatrix();
  const auto cross = [](const Eigen::Vector3d& a) {
    Eigen::Matrix3d m;
    m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return m;
  };
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A.topLeftCorner<3, 3>() = body.mass_kg * Eigen::Matrix3d::Identity();
  A.bottomLeftCorner<3, 3>() = body.mass_kg * cross(bs.p_IBcm_I);
  A.bottomRightCorner<3, 3>() = R * body.I_Bcm_B * R.transpose();
  struct Share { int bead; double f; Eigen::Vector3d r_I; };
  std::vector<Share> shares;
  for (const ReducibleRiser& r : risers_) {
    for (const bool at_a : {true, false}) {
      const LinkEnd& end = at_a ? r.a : r.b;
      if (end.node != spin_node_) continue;
      const Eigen::Vector3d r_I = R * end.p_BcmQ_B;
      double w = 0.0;
      Eigen::Vector3d rho = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < r.beads.size(); ++i) {
        const double s = Fraction(i, r.beads.size());
        const double f = at_a ? 1.0 - s : s;
        const auto b = static_cast<std::size_t>(r.beads[i]);
        w += bm.nodes[b].mass_kg * f;
        rho += bm.nodes[b].mass_kg * f * nodes[b].p_IBcm_I;
        shares.push_back({r.beads[i], f, r_I});
      }
      A.topLeftCorner<3, 3>() += w * Eigen::Matrix3d::Identity();
      A.topRightCorner<3, 3>() -= w * cross(r_I);
      A.bottomLeftCorner<3, 3>() += cross(rho);
      A.bottomRightCorner<3, 3>() -= cross(rho) * cross(r_I);
    }
  }
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << Eigen::Vector3d::Zero(), dL;
  const Eigen::Matrix<double, 6, 1> u = A.partialPivLu().solve(rhs);
  const Eigen::Vector3d dv = u.head<3>(), dw = u.tail<3>();
  bs.v_IBcm_I += dv;
  bs.w_IB_B += R.transpose() * dw;
  for (const Share& sh : shares) {
    nodes[static_cast<std::size_t>(sh.bead)].v_IBcm_I += sh.f * (dv + dw.cross(sh.r_I));
  }
}

double CalcTensionRate(const MultibodySystem& system, int link, double t, const Eigen::VectorXd& x) {
  constexpr double kH = 1e-6;  // [s] roundoff ~1e-12 m of ~1e-4 m moved: Ṫ to ~1e-8 relative
  Eigen::VectorXd xdot;
  system.CalcDerivative(t, x, &xdot);
  const Eigen::VectorXd xp = x + kH * xdot;
  const Eigen::VectorXd xm = x - kH * xdot;
  return (system.CalcLink(t + kH, xp, link).tension_N - system.CalcLink(t - kH, xm, link).tension_N) /
         (2.0 * kH);
}

namespace {

// [N] The massless link's tension on riser r's chord at (t, x) of the beaded system.
double ChordTension(const MultibodySystem& system, const ReducibleRiser& r,
                    const Eigen::VectorXd& x) {
  const auto ka = UnpackNode<double>(system.model(), system.layout(), r.a.node, x);
  const auto kb = UnpackNode<double>(system.model(), system.layout(), r.b.node, x);
  const Eigen::Vector3d p_a = ka.PointPosition(r.a.p_BcmQ_B), v_a = ka.PointVelocity(r.a.p_BcmQ_B);
  const Eigen::Vector3d p_b = kb.PointPosition(r.b.p_BcmQ_B), v_b = kb.PointVelocity(r.b.p_BcmQ_B);
  const Eigen::Vector3d chord = p_b - p_a;
  const double length = chord.norm();
  if (!(length > r.law.rest_length_m)) return 0.0;
  const double rate = chord.dot(v_b - v_a) / length;
  return std::max(0.0, CalcLinkTension(r.law, length, rate));
}

}  // namespace

std::vector<int> FindJoinedLinks(const Model& model, const std::vector<int>& nodes) {
  std::vector<bool> joined(model.nodes.size(), false);
  for (int n : nodes) joined[static_cast<std::size_t>(n)] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (const Link& l : model.links) {
      const auto a = static_cast<std::size_t>(l.a.node), b = static_cast<std::size_t>(l.b.node);
      if (joined[a] != joined[b]) {
        joined[a] = joined[b] = true;
        grew = true;
      }
    }
  }
  std::vector<int> links;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    if (joined[static_cast<std::size_t>(model.links[i].a.node)]) links.push_back(static_cast<int>(i));
  }
  return links;
}

bool RisersSettled(const MultibodySystem& system, const std::vector<ReducibleRiser>& risers,
                   const RiserReductionCriteria& criteria, double t, const Eigen::VectorXd& x) {
  thread_local std::vector<LinkState> links;
  system.CalcLinks(t, x, &links);
  for (const ReducibleRiser& r : risers) {
    for (int l : r.segments) {
      const LinkState& s = links[static_cast<std::size_t>(l)];
      if (s.slack || !(s.tension_N > 0.0)) return false;
    }
  }
  // Ṫ of the chord's tension along the motion: the ends' motion, not the beads' ringing.
  Eigen::VectorXd xdot;
  system.CalcDerivative(t, x, &xdot);
  constexpr double kH = 1e-6;  // [s] as CalcTensionRate
  const Eigen::VectorXd xp = x + kH * xdot;
  const Eigen::VectorXd xm = x - kH * xdot;
  for (const ReducibleRiser& r : risers) {
    double mean = 0.0;
    for (int s : r.segments) mean += links[static_cast<std::size_t>(s)].tension_N;
    mean /= static_cast<double>(r.segments.size());
    const double band = criteria.tension_spread * mean;
    for (int s : r.segments) {
      if (std::abs(links[static_cast<std::size_t>(s)].tension_N - mean) > band) return false;
    }
    // The reduced riser starts from its chord's tension: within the same band of the mean.
    const double chord = ChordTension(system, r, x);
    if (std::abs(chord - mean) > band) return false;
    const double rate = (ChordTension(system, r, xp) - ChordTension(system, r, xm)) / (2.0 * kH);
    if (std::abs(rate) * criteria.transit_times * r.transit_s > criteria.load_change * chord) {
      return false;
    }
  }
  return true;
}

}  // namespace drogue::core::sequence
