#pragma once
/// @file
/// What one quaternion run changes (Pinocchio's Data beside its Model): the immutable
/// QuaternionModel (core/quaternion/quaternion_model.h) is built once from a Case and may be
/// shared by any number of runs and threads; each run owns one QuaternionRunState and passes
/// it explicitly — by const& where it is read (the derivative reads the inflation latch), by
/// & where it is written (the run loop latches XPBDI, the derivative records table-edge
/// clamping, the output rows keep KS while the tether is slack and their last Euler angles).

#include "core/models/aero_table.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/models/parachute_inflation.h"

namespace drogue::core {

/// The per-run mutable state of the quaternion formulation.
struct QuaternionRunState {
  /// The drag-area history's latch (XPBDI of each reefing stage), set by the run loop
  /// between steps (LatchInflationState) and read by every derivative evaluation.
  InflationState inflation;
  /// Table lookups that fell outside a table and were clamped, written by the derivative.
  ClampLog clamp;
  /// [N/m] KS as the output rows report it: the last taut value, kept while slack.
  double reported_stiffness = 0;
  /// The last output row's Euler angles of each body (EulerBranch::kContinuous takes the
  /// next row's nearest them); the case's initial angles before the first row.
  EulerAngles1974 row_euler;
  DeceleratorAngles1974 row_decelerator_angles;
};

}  // namespace drogue::core
