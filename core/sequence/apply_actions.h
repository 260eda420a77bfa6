#pragma once
/// @file
/// What an event does to a phase: from a phase's model and state, the next phase's model and
/// state (core/sequence/sequence_case.h, Action). The state is carried by node name: a node
/// that stays keeps its p, v, q, ω exactly; indices (link ends, a bead's tangent links) are
/// renumbered by name. Nodes are added as new mass (the host keeps its mass, inertia and
/// state): a pilot or a canopy pack leaving a booster is light against it, and taking the
/// mass off the host would move the host's c.g. and every attachment point given from it.
/// So an added node adds its momentum m·v_host-point to the run's (tested in
/// tests/core/sequence/apply_actions_test.cc).

#include <string>

#include "core/sequence/phase_state.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::multibody {

/// Applies `event`'s actions in order at time t_s [s] to `phase`; returns the next phase.
/// Each action, in the order given:
///   kAddNode: the node at the host point p_IBcm_I + R_IB·at_point_B + offset_I, moving with
///     the host point (v_IBcm_I + R_IB(w_IB_B × at_point_B)), attitude the host's or q_IB,
///     angular velocity the host's (the same ω in I, expressed in the new node's axes);
///   kAddLink: a link between the nodes end_a_node and end_b_node;
///   kAddRiser: the riser expanded (ExpandRiser), its beads evenly on the chord between its
///     ends, moving with the velocity interpolated linearly between the ends' points;
///   kRemoveLink: the link, or every segment and bead of the riser, named `name`;
///   kRemoveNode: the node, every link to it, and every riser to it with its beads;
///   kSetDragArea: the node's DragAreaOpening from its CdS at t_s to drag_area_m2 over fill_s
///     (fill_s = 0: a step at t_s, which the runner settles so that its phase sees the new
///     value from t_s on; core/sequence/drag_area_steps.h); refused for a scheduled canopy;
///   kStartInflation: the canopy's line stretch at t_s (the runner begins its first stage
///     where the next phase starts, knowing its speed).
/// Throws InputError naming the event, the action (number and kind) and the unknown or
/// duplicate name, the value that does not fit, or the body whose removal leaves none.
PhaseState ApplyEvent(const PhaseState& phase, const Event& event, double t_s);

/// The first phase of `sequence`: its initial model and states, with initial_risers expanded
/// (InputError naming the riser when one does not fit).
PhaseState InitialPhase(const SequenceCase& sequence);

/// A short name of an action kind for messages ("add_node", "remove_link", …).
std::string ActionKindName(Action::Kind kind);

}  // namespace drogue::core::multibody
