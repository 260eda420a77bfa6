#include "core/sequence/apply_actions.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/models/error.h"
#include "core/multibody/node_kinematics.h"
#include "core/multibody/riser.h"

namespace drogue::core::multibody {

std::string ActionKindName(Action::Kind kind) {
  switch (kind) {
    case Action::Kind::kAddNode: return "add_node";
    case Action::Kind::kAddLink: return "add_link";
    case Action::Kind::kAddRiser: return "add_riser";
    case Action::Kind::kRemoveLink: return "remove_link";
    case Action::Kind::kRemoveNode: return "remove_node";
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
  NodeInitialState s;
  Eigen::Vector3d p_IQ_I, v_IQ_I;
  CalcPointMotion(h, hs, action.at_point_B, &p_IQ_I, &v_IQ_I);  // a point mass: its own point
  s.p_IBcm_I = p_IQ_I + action.offset_I;
  s.v_IBcm_I = v_IQ_I;
  // The host's angular velocity, the same vector in I, in the new node's axes.
  const bool host_rigid = h.kind == Node::Kind::kRigidBody;
  const Eigen::Quaterniond q_host = host_rigid ? hs.q_IB : Eigen::Quaterniond::Identity();
  const Eigen::Vector3d w_IH_I =
      host_rigid ? Eigen::Vector3d(q_host * hs.w_IB_B) : Eigen::Vector3d::Zero();
  if (node.kind == Node::Kind::kRigidBody) {
    s.q_IB = action.attitude_from_host ? q_host : action.q_IB.normalized();
    s.w_IB_B = s.q_IB.conjugate() * w_IH_I;
  }
  phase->model.nodes.push_back(std::move(node));
  phase->nodes.push_back(s);
}

LinkEnd ResolveEnd(const Event& event, std::size_t index, const Action& action,
                   const PhaseState& phase, const std::string& node, const LinkEnd& given,
                   const char* which) {
  LinkEnd end = given;
  end.node = FindNode(phase.model, node);
  if (end.node < 0) {
    Fail(event, index, action, std::string("unknown node '") + node + "' at end " + which);
  }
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
}

void Remove(const Event& event, std::size_t index, const Action& action, PhaseState* phase) {
  std::set<std::string> nodes, links;
  if (action.kind == Action::Kind::kRemoveLink) {
    const int riser = FindRiser(*phase, action.name);
    if (riser >= 0) {
      const RiserParts& r = phase->risers[static_cast<std::size_t>(riser)];
      links.insert(r.links.begin(), r.links.end());
      nodes.insert(r.beads.begin(), r.beads.end());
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

}  // namespace drogue::core::multibody
