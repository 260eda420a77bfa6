#include "core/sequence/apply_actions.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/models/error.h"
#include "core/models/inertia_check.h"
#include "core/multibody/node_kinematics.h"
#include "core/multibody/riser.h"

using drogue::core::multibody::CalcPointMotion;
using drogue::core::multibody::DragAreaOpening;
using drogue::core::multibody::ExpandRiser;
using drogue::core::multibody::ExpandedRiser;
using drogue::core::models::InertiaTensorFault;
using drogue::core::models::InputError;
using drogue::core::multibody::Link;
using drogue::core::multibody::LinkEnd;
using drogue::core::multibody::Model;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::multibody::PlaceRiserBeads;
using drogue::core::multibody::Riser;
using drogue::core::multibody::RiserBeadName;

namespace drogue::core::sequence {

std::string ActionKindName(Action::Kind kind) {
  switch (kind) {
    case Action::Kind::kAddNode: return "add_body";
    case Action::Kind::kAddLink: return "add_link";
    case Action::Kind::kAddRiser: return "add_riser";
    case Action::Kind::kRemoveLink: return "release_link";
    case Action::Kind::kRemoveNode: return "remove_body";
    case Action::Kind::kSetDragArea: return "set_drag_area";
    case Action::Kind::kStartInflation: return "start_inflation";
  }
  return "?";
}

namespace {

// "event 'deploy', action 2 (add_link)" for messages.
std::string Where(const Event& event, std::size_t index, const Action& action) {
  std::ostringstream s;
  s << "event '" << event.name << "', action " << index + 1 << " (" << ActionKindName(action.kind)
    << ")";
  return s.str();
}

[[noreturn]] void Fail(const Event& event, std::size_t index, const Action& action,
                       const std::string& what) {
  throw InputError(Where(event, index, action) + ": " + what);
}

// The name an added part goes by: its own, else the action's.
std::string AddedName(const std::string& own, const Action& action) {
  return own.empty() ? action.name : own;
}

bool NameTaken(const PhaseState& phase, const std::string& name) {
  return FindLink(phase.model, name) >= 0 || FindRiser(phase, name) >= 0;
}

// The phase without the named nodes and links, and without every link to a dropped node;
// indices renumbered by name (a bead's tangent link that left becomes −1), riser records
// keep the parts that stay.
PhaseState Without(const PhaseState& in, const std::set<std::string>& drop_nodes,
                   std::set<std::string> drop_links) {
  const Model& m = in.model;
  for (const Link& l : m.links) {
    if (drop_nodes.count(m.nodes[static_cast<std::size_t>(l.a.node)].name) ||
        drop_nodes.count(m.nodes[static_cast<std::size_t>(l.b.node)].name)) {
      drop_links.insert(l.name);
    }
  }
  PhaseState out;
  for (const auto& [name, shift] : in.p_BrefBcm_B) {
    if (!drop_nodes.count(name)) out.p_BrefBcm_B.emplace(name, shift);
  }
  out.model.environment = m.environment;
  out.model.gravity = m.gravity;
  std::vector<int> node_map(m.nodes.size(), -1), link_map(m.links.size(), -1);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (drop_nodes.count(m.nodes[i].name)) continue;
    node_map[i] = static_cast<int>(out.model.nodes.size());
    out.model.nodes.push_back(m.nodes[i]);
    out.nodes.push_back(in.nodes[i]);
  }
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    if (drop_links.count(m.links[i].name)) continue;
    link_map[i] = static_cast<int>(out.model.links.size());
    Link l = m.links[i];
    l.a.node = node_map[static_cast<std::size_t>(l.a.node)];
    l.b.node = node_map[static_cast<std::size_t>(l.b.node)];
    out.model.links.push_back(l);
  }
  for (Node& n : out.model.nodes) {
    for (int& tl : n.aero.tangent_links) {
      if (tl >= 0) tl = link_map[static_cast<std::size_t>(tl)];
    }
  }
  for (RiserParts r : in.risers) {
    const auto gone = [&](const std::set<std::string>& drop) {
      return [&drop](const std::string& name) { return drop.count(name) > 0; };
    };
    r.links.erase(std::remove_if(r.links.begin(), r.links.end(), gone(drop_links)),
                  r.links.end());
    r.beads.erase(std::remove_if(r.beads.begin(), r.beads.end(), gone(drop_nodes)),
                  r.beads.end());
    if (!r.links.empty()) out.risers.push_back(std::move(r));
  }
  return out;
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// [m] The point at `p_BcmQ_B` (from the host's present c.g., its axes) plus offset_I, in
// the host's axes from its present c.g. (a point mass: the offset in I).
Eigen::Vector3d HostPoint(const Node& host, const NodeInitialState& hs,
                          const Eigen::Vector3d& p_BcmQ_B, const Eigen::Vector3d& offset_I) {
  if (host.kind == Node::Kind::kPointMass) return offset_I;
  return p_BcmQ_B + hs.q_IB.normalized().conjugate() * offset_I;
}

// Takes mass m_kg (with inertia I_Pcm_H about its own c.g., host axes) at r_H (from the host's
// c.g., host axes; a point-mass host: inertial) out of host `host`: the rest keeps the rigid
// motion, so each part moves as before and total mass, momentum and angular momentum are
// unchanged. Its c.g. moves to d = −m·r/(M − m); its inertia about it is
// I − I_P − m(|r|²E − r rᵀ) − (M − m)(|d|²E − d dᵀ) (parallel axes); its points (link ends,
// the forebody tables' O) are given anew from it, and the case's points through p_BrefBcm_B.
void Detach(const std::string& what, int host, const Eigen::Vector3d& r_H, double m_kg,
            const Eigen::Matrix3d& I_Pcm_H, PhaseState* phase) {
  Node& h = phase->model.nodes[static_cast<std::size_t>(host)];
  NodeInitialState& hs = phase->nodes[static_cast<std::size_t>(host)];
  if (!(m_kg < h.mass_kg)) {
    throw InputError(what + " of mass " + Num(m_kg) + " kg is not lighter than its host '" +
                     h.name + "' (" + Num(h.mass_kg) + " kg there)");
  }
  const double m_rest = h.mass_kg - m_kg;
  const Eigen::Vector3d d = -(m_kg / m_rest) * r_H;
  h.mass_kg = m_rest;
  if (h.kind == Node::Kind::kPointMass) {
    hs.p_IBcm_I += d;  // the same velocity: nothing else changes
    return;
  }
  const auto parallel = [](const Eigen::Vector3d& r) {
    return Eigen::Matrix3d(r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  };
  const Eigen::Matrix3d I =
      h.I_Bcm_B - I_Pcm_H - m_kg * parallel(r_H) - m_rest * parallel(d);
  if (const auto fault = InertiaTensorFault(I, Num)) {
    std::ostringstream shown;
    shown << I.format(Eigen::IOFormat(12, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]"));
    throw InputError(what + " leaves host '" + h.name + "' with inertia " + shown.str() +
                     " kg m² about its new c.g., which " + *fault);
  }
  h.I_Bcm_B = 0.5 * (I + I.transpose());
  const Eigen::Quaterniond q = hs.q_IB.normalized();
  hs.p_IBcm_I += q * d;
  hs.v_IBcm_I += q * hs.w_IB_B.cross(d);
  for (Link& l : phase->model.links) {
    if (l.a.node == host) l.a.p_BcmQ_B -= d;
    if (l.b.node == host) l.b.p_BcmQ_B -= d;
  }
  if (h.aero.kind == NodeAero::Kind::kForebodyTables) h.aero.forebody.p_BcmBo_B -= d;
  phase->p_BrefBcm_B.try_emplace(h.name, Eigen::Vector3d::Zero()).first->second += d;
}

void AddNode(const Event& event, std::size_t index, const Action& action, PhaseState* phase) {
  Node node = action.node;
  node.name = AddedName(node.name, action);
  if (node.name.empty()) Fail(event, index, action, "the added node has no name");
  if (FindNode(phase->model, node.name) >= 0) {
    Fail(event, index, action, "node '" + node.name + "' exists already");
  }
  const int host = FindNode(phase->model, action.at_node);
  if (host < 0) Fail(event, index, action, "unknown host node '" + action.at_node + "'");
  const Node& h = phase->model.nodes[static_cast<std::size_t>(host)];
  const NodeInitialState& hs = phase->nodes[static_cast<std::size_t>(host)];
  const Eigen::Vector3d r_H =
      HostPoint(h, hs, FromPresentCg(*phase, h.name, action.at_point_B), action.offset_I);
  NodeInitialState s;
  // The host point's motion, ω × r included (a point mass is its own point: r is inertial).
  CalcPointMotion(h, hs, h.kind == Node::Kind::kRigidBody ? r_H : Eigen::Vector3d::Zero(),
                  &s.p_IBcm_I, &s.v_IBcm_I);
  if (h.kind == Node::Kind::kPointMass) s.p_IBcm_I += r_H;
  // The host's angular velocity, the same vector in I, in the new node's axes.
  const bool host_rigid = h.kind == Node::Kind::kRigidBody;
  const Eigen::Quaterniond q_host = host_rigid ? hs.q_IB : Eigen::Quaterniond::Identity();
  const Eigen::Vector3d w_IH_I =
      host_rigid ? Eigen::Vector3d(q_host * hs.w_IB_B) : Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_Pcm_H = Eigen::Matrix3d::Zero();
  if (node.kind == Node::Kind::kRigidBody) {
    s.q_IB = action.attitude_from_host ? q_host : action.q_IB.normalized();
    s.w_IB_B = s.q_IB.conjugate() * w_IH_I;
    // The pack's inertia in the host's axes: R_HP I R_HPᵀ with R_HP = R_HI·R_IP.
    const Eigen::Matrix3d R_HP =
        (q_host.normalized().conjugate() * s.q_IB.normalized()).toRotationMatrix();
    I_Pcm_H = R_HP * node.I_Bcm_B * R_HP.transpose();
  }
  const double m_pack = node.mass_kg;
  const std::string pack = "pack '" + node.name + "' (body.mass)";
  phase->model.nodes.push_back(std::move(node));
  phase->nodes.push_back(s);
  if (action.carried) {
    try {
      Detach(pack, host, r_H, m_pack, I_Pcm_H, phase);
    } catch (const InputError& e) {
      Fail(event, index, action, e.what());
    }
  }
}

LinkEnd ResolveEnd(const Event& event, std::size_t index, const Action& action,
                   const PhaseState& phase, const std::string& node, const LinkEnd& given,
                   const char* which) {
  LinkEnd end = given;
  end.node = FindNode(phase.model, node);
  if (end.node < 0) {
    Fail(event, index, action, std::string("unknown node '") + node + "' at end " + which);
  }
  end.p_BcmQ_B = FromPresentCg(phase, node, given.p_BcmQ_B);
  return end;
}

// Names a link or riser being added and resolves its two ends by node name.
template <class Part>
void NameAndEnds(const Event& event, std::size_t index, const Action& action,
                 const PhaseState& phase, const char* what, Part* part) {
  part->name = AddedName(part->name, action);
  if (part->name.empty()) Fail(event, index, action, std::string("the added ") + what + " has no name");
  if (NameTaken(phase, part->name)) {
    Fail(event, index, action, "link '" + part->name + "' exists already");
  }
  part->a = ResolveEnd(event, index, action, phase, action.end_a_node, part->a, "a");
  part->b = ResolveEnd(event, index, action, phase, action.end_b_node, part->b, "b");
}

void AddLink(const Event& event, std::size_t index, const Action& action, PhaseState* phase) {
  Link link = action.link;
  NameAndEnds(event, index, action, *phase, "link", &link);
  phase->model.links.push_back(std::move(link));
}

// Expands `riser` (ends resolved) into the phase, its beads on the chord between its ends.
RiserParts AppendRiser(const Riser& riser, PhaseState* phase) {
  const ExpandedRiser expanded = ExpandRiser(riser, &phase->model);
  PlaceRiserBeads(phase->model, riser, expanded, &phase->nodes);
  RiserParts parts;
  parts.name = riser.name;
  for (int l : expanded.links) {
    parts.links.push_back(phase->model.links[static_cast<std::size_t>(l)].name);
  }
  for (int n : expanded.beads) {
    parts.beads.push_back(phase->model.nodes[static_cast<std::size_t>(n)].name);
  }
  parts.end_a_node = phase->model.nodes[static_cast<std::size_t>(riser.a.node)].name;
  parts.end_b_node = phase->model.nodes[static_cast<std::size_t>(riser.b.node)].name;
  parts.rest_length_m = riser.law.rest_length_m;
  return parts;
}

void AddRiser(const Event& event, std::size_t index, const Action& action, PhaseState* phase) {
  Riser riser = action.riser;
  NameAndEnds(event, index, action, *phase, "riser", &riser);
  for (int i = 1; i <= riser.bead_count; ++i) {
    const std::string bead = RiserBeadName(riser.name, i);
    if (FindNode(phase->model, bead) >= 0) {
      Fail(event, index, action, "node '" + bead + "' (a bead of the riser) exists already");
    }
  }
  try {
    phase->risers.push_back(AppendRiser(riser, phase));
  } catch (const InputError& e) {
    Fail(event, index, action, e.what());
  }
  if (action.carried_by.empty()) return;
  const int host = FindNode(phase->model, action.carried_by);
  if (host < 0) Fail(event, index, action, "carried_by = unknown body '" + action.carried_by + "'");
  // Each bead leaves the host where it sits, moving with that point of the host.
  for (const std::string& bead_name : phase->risers.back().beads) {
    const auto bead = static_cast<std::size_t>(FindNode(phase->model, bead_name));
    const Node& h = phase->model.nodes[static_cast<std::size_t>(host)];
    const NodeInitialState& hs = phase->nodes[static_cast<std::size_t>(host)];
    NodeInitialState& b = phase->nodes[bead];
    const Eigen::Vector3d r_I = b.p_IBcm_I - hs.p_IBcm_I;
    Eigen::Vector3d r_H = r_I;
    if (h.kind == Node::Kind::kRigidBody) {
      r_H = hs.q_IB.normalized().conjugate() * r_I;
      Eigen::Vector3d p;
      CalcPointMotion(h, hs, r_H, &p, &b.v_IBcm_I);
    } else {
      b.v_IBcm_I = hs.v_IBcm_I;
    }
    try {
      Detach("bead '" + bead_name + "' of the riser (mass_per_length)", host, r_H,
             phase->model.nodes[bead].mass_kg, Eigen::Matrix3d::Zero(), phase);
    } catch (const InputError& e) {
      Fail(event, index, action, e.what());
    }
  }
}

// A riser with beads released: cut at the end away from the side that keeps it (action
// kept_by, else end b); its beads and other segments stay, as mass of that side.
void CutRiser(const Event& event, std::size_t index, const Action& action, PhaseState* phase) {
  RiserParts& r = phase->risers[static_cast<std::size_t>(FindRiser(*phase, action.name))];
  if (r.end_a_node.empty() || r.end_b_node.empty()) {
    Fail(event, index, action, "riser '" + action.name + "' is released already");
  }
  const std::string keeper = action.kept_by.empty() ? r.end_b_node : action.kept_by;
  if (keeper != r.end_a_node && keeper != r.end_b_node) {
    Fail(event, index, action, "kept_by = '" + keeper + "' is not an end of riser '" +
                                   action.name + "' ('" + r.end_a_node + "', '" + r.end_b_node + "')");
  }
  const bool cut_at_a = keeper == r.end_b_node;
  const std::string cut = cut_at_a ? r.links.front() : r.links.back();
  const std::string free_bead = cut_at_a ? r.beads.front() : r.beads.back();
  (cut_at_a ? r.end_a_node : r.end_b_node).clear();
  *phase = Without(*phase, {}, {cut});
  // The freed end bead's direction is its one remaining segment (core/multibody
  // MultibodySystem::CalcChord).
  NodeAero& aero = phase->model.nodes[static_cast<std::size_t>(FindNode(phase->model, free_bead))].aero;
  if (aero.kind == NodeAero::Kind::kRiserCrossflow) {
    const int other = aero.tangent_links[0] < 0 ? aero.tangent_links[1] : aero.tangent_links[0];
    aero.tangent_links[0] = aero.tangent_links[1] = other;
  }
}

void Remove(const Event& event, std::size_t index, const Action& action, PhaseState* phase) {
  std::set<std::string> nodes, links;
  if (action.kind == Action::Kind::kRemoveLink) {
    const int riser = FindRiser(*phase, action.name);
    if (riser >= 0 && !phase->risers[static_cast<std::size_t>(riser)].beads.empty()) {
      CutRiser(event, index, action, phase);
      return;
    }
    if (!action.kept_by.empty()) {
      Fail(event, index, action, "kept_by = '" + action.kept_by + "' but '" + action.name +
                                     "' is not a riser with beads (a massless link leaves nothing)");
    }
    if (riser >= 0) {
      const RiserParts& r = phase->risers[static_cast<std::size_t>(riser)];
      links.insert(r.links.begin(), r.links.end());
    } else if (FindLink(phase->model, action.name) >= 0) {
      links.insert(action.name);
    } else {
      Fail(event, index, action, "unknown link '" + action.name + "'");
    }
  } else {
    if (FindNode(phase->model, action.name) < 0) {
      Fail(event, index, action, "unknown node '" + action.name + "'");
    }
    nodes.insert(action.name);
    for (const RiserParts& r : phase->risers) {
      if (r.end_a_node == action.name || r.end_b_node == action.name) {
        nodes.insert(r.beads.begin(), r.beads.end());
      }
    }
  }
  *phase = Without(*phase, nodes, links);
  // A phase without a body has no state to integrate and no first body for the floor.
  if (phase->model.nodes.empty()) {
    Fail(event, index, action, "removes '" + action.name + "', the last body (a run keeps at "
                               "least one: end it with t_end or floor_altitude instead)");
  }
}

void SetDragArea(const Event& event, std::size_t index, const Action& action, double t_s,
                 PhaseState* phase) {
  const int node = FindNode(phase->model, action.name);
  if (node < 0) Fail(event, index, action, "unknown node '" + action.name + "'");
  NodeAero& aero = phase->model.nodes[static_cast<std::size_t>(node)].aero;
  if (aero.kind != NodeAero::Kind::kDragArea) {
    Fail(event, index, action, "node '" + action.name + "' has no drag area (its aerodynamics "
                               "are not given by a drag area)");
  }
  if (aero.canopy.scheduled()) {
    Fail(event, index, action, "node '" + action.name + "' is a canopy with inflation stages "
                               "(its cutter timers open it; a set_drag_area would fight them)");
  }
  if (!(std::isfinite(action.drag_area_m2) && action.drag_area_m2 >= 0.0)) {
    std::ostringstream s;
    s << "drag area " << action.drag_area_m2 << " m² (must be finite and ≥ 0)";
    Fail(event, index, action, s.str());
  }
  if (!(std::isfinite(action.fill_s) && action.fill_s >= 0.0)) {
    std::ostringstream s;
    s << "fill time " << action.fill_s << " s (must be finite and ≥ 0)";
    Fail(event, index, action, s.str());
  }
  DragAreaOpening ramp;  // linear: exponent 1, no overinflation
  ramp.from_m2 = aero.drag_area.At(t_s);
  ramp.to_m2 = action.drag_area_m2;
  ramp.start_s = t_s;
  ramp.fill_s = action.fill_s;
  aero.drag_area = ramp;
}

// Line stretch: the runner begins the first stage where the phase starts (it needs the
// canopy's speed there: core/sequence/drag_area_steps.h).
void StartInflation(const Event& event, std::size_t index, const Action& action, double t_s,
                    PhaseState* phase) {
  const int node = FindNode(phase->model, action.name);
  if (node < 0) Fail(event, index, action, "unknown node '" + action.name + "'");
  NodeAero& aero = phase->model.nodes[static_cast<std::size_t>(node)].aero;
  if (aero.kind != NodeAero::Kind::kDragArea || !aero.canopy.scheduled()) {
    Fail(event, index, action, "node '" + action.name + "' is not a canopy with inflation stages");
  }
  if (!std::isnan(aero.canopy.line_stretch_s)) {
    std::ostringstream s;
    s << "canopy '" << action.name << "' reached line stretch already, at T = "
      << aero.canopy.line_stretch_s << " s";
    Fail(event, index, action, s.str());
  }
  aero.canopy.line_stretch_s = t_s;
}

}  // namespace

PhaseState InitialPhase(const SequenceCase& sequence) {
  PhaseState phase;
  phase.model = sequence.initial;
  phase.nodes = sequence.initial_state;
  for (const Riser& riser : sequence.initial_risers) {
    if (FindLink(phase.model, riser.name) >= 0 || FindRiser(phase, riser.name) >= 0) {
      throw InputError("initial riser '" + riser.name + "': a link of that name exists already");
    }
    phase.risers.push_back(AppendRiser(riser, &phase));
  }
  return phase;
}

PhaseState ApplyEvent(const PhaseState& phase, const Event& event, double t_s) {
  PhaseState next = phase;
  for (std::size_t i = 0; i < event.actions.size(); ++i) {
    const Action& a = event.actions[i];
    switch (a.kind) {
      case Action::Kind::kAddNode: AddNode(event, i, a, &next); break;
      case Action::Kind::kAddLink: AddLink(event, i, a, &next); break;
      case Action::Kind::kAddRiser: AddRiser(event, i, a, &next); break;
      case Action::Kind::kRemoveLink:
      case Action::Kind::kRemoveNode: Remove(event, i, a, &next); break;
      case Action::Kind::kSetDragArea: SetDragArea(event, i, a, t_s, &next); break;
      case Action::Kind::kStartInflation: StartInflation(event, i, a, t_s, &next); break;
    }
  }
  return next;
}

}  // namespace drogue::core::sequence
