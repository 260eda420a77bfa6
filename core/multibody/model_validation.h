#pragma once
/// @file
/// Checks of a multibody::Model before it is integrated: every bad value throws InputError
/// naming the node or link, the field and the value.

#include "core/multibody/multibody_model.h"

namespace drogue::core::multibody {

/// Throws InputError unless: names are unique among nodes and among links (and not empty);
/// masses > 0; a rigid body's inertia is symmetric positive definite (diagonal when
/// principal_axes_division); a point mass has no forebody tables; drag areas and cross-flow
/// areas ≥ 0, fill times ≥ 0, cross-flow tangent links in range; link ends in range and not
/// the same node; a point mass's attachment at its c.g.; kTable laws with tables from (0, 0),
/// strictly increasing, of equal length ≥ 2; kLinear k ≥ 0; L0 > 0; c ≥ 0.
void ValidateModel(const Model& model);

/// The checks of one link law alone; `where` names it in the message ("link \"riser\"").
void ValidateLinkLaw(const LinkLaw& law, const std::string& where);

}  // namespace drogue::core::multibody
