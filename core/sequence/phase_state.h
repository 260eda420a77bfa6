#pragma once
/// @file
/// One phase of a recovery sequence as the runner carries it from event to event: the
/// phase's immutable model, each node's state (by node, so that a node keeps its p, v, q, ω
/// when the model around it changes) and which links and beads make up each riser (so that
/// a riser can be released, or leave with a node, as a whole).

#include <map>
#include <string>
#include <vector>

#include "core/multibody/multibody_model.h"

namespace drogue::core::sequence {

/// The parts a riser was expanded into, by name.
struct RiserParts {
  std::string name;                 ///< the riser's name (Riser::name)
  std::vector<std::string> links;   ///< its bead_count + 1 segments, from end a to end b
  std::vector<std::string> beads;   ///< its bead_count lumped masses, from end a to end b
  std::string end_a_node, end_b_node;  ///< the nodes it joins
  double rest_length_m = 0.0;       ///< [m] the whole riser's L0
};

/// A phase: the model, one state per node (nodes[i] is the state of model.nodes[i]) and the
/// risers present.
struct PhaseState {
  multibody::Model model;
  std::vector<multibody::NodeInitialState> nodes;
  std::vector<RiserParts> risers;
  /// [m] Of each rigid body a pack left: its present c.g. from the c.g. the case gives it
  /// (the reference the case's points on it are given from), body axes; absent: zero.
  std::map<std::string, Eigen::Vector3d> p_BrefBcm_B;
};

/// [m] The point p_BrefQ_B given by the case on node `node` (from its c.g. as the case
/// gives it), from its present c.g.
Eigen::Vector3d FromPresentCg(const PhaseState& phase, const std::string& node,
                              const Eigen::Vector3d& p_BrefQ_B);

/// Index of the node named `name` in `model`, or −1.
int FindNode(const multibody::Model& model, const std::string& name);
/// Index of the link named `name` in `model`, or −1.
int FindLink(const multibody::Model& model, const std::string& name);
/// Index of the riser named `name` in `phase`, or −1.
int FindRiser(const PhaseState& phase, const std::string& name);

}  // namespace drogue::core::sequence
