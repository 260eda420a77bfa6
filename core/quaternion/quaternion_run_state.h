#pragma once
/// @file
/// What an evaluation of the pair's laws outside a run reads and writes (Pinocchio's Data
/// beside its Model): the immutable QuaternionModel (core/quaternion/quaternion_model.h) is
/// built once from a Case and may be shared by any number of runs and threads; a Jacobian,
/// a linearization or a sensitivity run owns one QuaternionRunState and passes it explicitly
/// (MakeCaseMultibodyModel binds a model to it). A run of RunQuaternion holds the same two
/// in its run loop (core/sequence/sequence_runner.h), and its rows' own state beside them.

#include "core/models/aero_table.h"
#include "core/models/parachute_inflation.h"

namespace drogue::core::quaternion {

/// The per-run mutable state of the pair's laws.
struct QuaternionRunState {
  /// The drag-area history's latch (XPBDI of each reefing stage), set between steps
  /// (LatchInflationState) and read by every derivative evaluation.
  models::InflationState inflation;
  /// Table lookups that fell outside a table and were clamped, written by the derivative.
  models::ClampLog clamp;
};

}  // namespace drogue::core::quaternion
