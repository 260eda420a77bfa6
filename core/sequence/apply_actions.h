#pragma once
/// @file
/// What an event does to a phase: from a phase's model and state, the next phase's model and
/// state (core/sequence/sequence_case.h, Action). The state is carried by node name: a node
/// that stays keeps its p, v, q, ω exactly; indices (link ends, a bead's tangent links) are
/// renumbered by name. A node added as a pack (Action::carried; a riser's beads with
/// carried_by) takes its mass out of its host where it sat: the host keeps the rigid motion,
/// its mass, c.g. and inertia change by the parallel-axis theorem, so total mass, momentum and
/// angular momentum are unchanged at the instant (tests/core/sequence/deployment_test.cc);
/// the host's points are then given from its new c.g., and the points the case gives on it
/// (at, link ends) from the c.g. the case gave (PhaseState::p_BrefBcm_B). A node not carried
/// is new mass (its m·v is added to the run's momentum).

#include <string>

#include "core/sequence/phase_state.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::sequence {

/// Applies `event`'s actions in order at time t_s [s] to `phase`; returns the next phase.
/// Each action, in the order given:
///   kAddNode: the node at the host point p_IBcm_I + r_I, r_I = R_IB·at_point_B + offset_I,
///     moving with that point (v_IBcm_I + ω_I × r_I), attitude the host's or q_IB, angular
///     velocity the host's (the same ω in I, expressed in the new node's axes); carried: its
///     mass (and a rigid node's inertia) leave the host;
///   kAddLink: a link between the nodes end_a_node and end_b_node;
///   kAddRiser: the riser expanded (ExpandRiser), its beads evenly on the chord between its
///     ends, moving with the velocity interpolated linearly between the ends' points;
///   kRemoveLink: the link named `name`; a riser with beads is cut at its end away from
///     kept_by (default: end b keeps it), its beads and other segments staying;
///   kRemoveNode: the node, every link to it, and every riser to it with its beads;
///   kSetDragArea: the node's DragAreaOpening from its CdS at t_s to drag_area_m2 over fill_s
///     (fill_s = 0: a step at t_s, which the runner settles so that its phase sees the new
///     value from t_s on; core/sequence/drag_area_steps.h); refused for a scheduled canopy;
///   kStartInflation: the canopy's line stretch at t_s (the runner begins its first stage
///     where the next phase starts, knowing its speed).
/// Throws InputError naming the event, the action (number and kind) and the unknown or
/// duplicate name, the value that does not fit, the body whose removal leaves none, or a
/// pack not lighter than its host or leaving it an unphysical inertia.
PhaseState ApplyEvent(const PhaseState& phase, const Event& event, double t_s);

/// The first phase of `sequence`: its initial model and states, with initial_risers expanded
/// (InputError naming the riser when one does not fit).
PhaseState InitialPhase(const SequenceCase& sequence);

/// An action kind for messages, as a case file names it (its `type`: "add_body",
/// "release_link", …).
std::string ActionKindName(Action::Kind kind);

}  // namespace drogue::core::sequence
