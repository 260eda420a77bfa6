#pragma once
/// @file
/// A riser with its own mass (multibody::Riser) expanded into lumped masses and segments,
/// and the beads' initial states along the chord between its two ends.
///
/// Names of the parts: bead i (1..n) is "<riser>/bead<i>", segment j (1..n+1, from end a) is
/// "<riser>/seg<j>"; a riser of bead_count = 0 is one link named "<riser>" (the massless
/// link).

#include <string>
#include <vector>

#include "core/multibody/multibody_model.h"

namespace drogue::core::multibody {

/// Where an expanded riser's parts went in the model.
struct ExpandedRiser {
  std::vector<int> beads;  ///< node indices, from end a to end b
  std::vector<int> links;  ///< link indices of the segments, from end a to end b
};

/// Name of bead i (1-based) of riser `riser`.
std::string RiserBeadName(const std::string& riser, int i);
/// Name of segment j (1-based, from end a) of riser `riser` with bead_count > 0.
std::string RiserSegmentName(const std::string& riser, int j);

/// Appends `riser`'s beads (point masses μ·L0/(n+1), with cross-flow drag Cd·d·L0/(n+1) when
/// both Cd and d are > 0) to model->nodes and its n + 1 segments to model->links (rest length
/// L0/(n+1), damping (n+1)·c, the same strain table or (n+1)·k). Throws InputError for a
/// negative bead count, μ < 0 (μ = 0 with beads), Cd or d < 0, an invalid law, or ends not
/// naming existing nodes. The model is not validated as a whole (ValidateModel).
ExpandedRiser ExpandRiser(const Riser& riser, Model* model);

/// The beads' initial states: bead i of n at the fraction i/(n+1) of the chord from end a's
/// attachment point to end b's, its velocity interpolated linearly between the two points'
/// velocities. `states` holds one state per node of `model` (resized to it if shorter; the
/// ends' states must be set); the beads' entries are overwritten.
void PlaceRiserBeads(const Model& model, const Riser& riser, const ExpandedRiser& expanded,
                     std::vector<NodeInitialState>* states);

}  // namespace drogue::core::multibody
