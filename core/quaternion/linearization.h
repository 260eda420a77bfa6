#pragma once
/// @file
/// Linearizing a case at a time T: the quaternion model run from T0 to the last output row
/// at or before T, then the exact tangent-space Jacobian there (quaternion_jacobian.h) and
/// its modes. Shared by `drogue linearize` and the Python module.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/models/case.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_jacobian.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_simulation.h"

namespace drogue::core::quaternion {

/// The linearization of a case at one time.
struct Linearization {
  multibody::QuaternionModel model;          ///< the case's model (default options)
  RunSummary run;       ///< the run to the linearization time run.t_end
  output::OutputRow last_row{};           ///< its last output row (SI)
  Eigen::MatrixXd jacobian;       ///< tangent space, SI (quaternion_jacobian.h)
  std::optional<TetherLineJacobian> tether;  ///< with a decelerator
  std::vector<Mode> modes;        ///< CalcModes of the Jacobian (tether shares filled)
};

/// Runs `c` with the quaternion model (default options) to `at` and linearizes there.
/// Throws InputError "--at T: T must lie in [T0, TTT] …" for a time outside the case, and
/// RunError when the run stops before `at` (altitude HHH or a failure part-way).
Linearization LinearizeAt(const models::Case& c, double at);

}  // namespace drogue::core::quaternion
