#pragma once
/// @file
/// The full-physics quaternion right-hand side of a Case, as a reusable model: the immutable
/// QuaternionModel built from the Case (its type and the 1974 laws that read it are in
/// core/multibody/case_1974_laws.h) and the multibody model that composes them
/// (MakeCaseMultibodyModel: aero of both bodies, the drag-area history at the given time,
/// apparent mass, the quasilinear tether, g(Z)), whose exact Jacobians go through ceres::Jet.
///
/// RunQuaternion (core/quaternion/quaternion_simulation.h) integrates this model; here it is exposed so
/// that ∂ẋ/∂x and ∂ẋ/∂p can be formed at any state (linearization, modes, sensitivities).
///
/// Model and run state (docs/conventions.md §4): a `const QuaternionModel&` holds nothing a run changes,
/// so one model may be shared by many threads. What a run changes — the inflation latch, the
/// clamping log, KS kept while slack — is its QuaternionRunState
/// (core/quaternion/quaternion_run_state.h). MakeCaseMultibodyModel binds a model to one
/// run's state: the systems built from it belong to that run.
///
/// Jacobian spaces (docs/conventions.md §5):
/// - raw: ∂ẋ/∂x in the flattened multibody state (26 or 13 numbers: forebody then decelerator,
///   p, v, q, ω each, RigidBodyStateIndex; each quaternion as 4 components Q0..Q3);
/// - tangent: 24 (or 12) numbers, per body (δp_I, δv_I, δθ_B, δω_B), the attitude perturbed
///   on the right, q = q̄ ⊗ exp(δθ/2) (δθ in body axes). Modes and eigenvalues belong here.

#include <optional>

#include <Eigen/Core>

#include "core/models/added_mass.h"
#include "core/models/added_mass_rates.h"
#include "core/models/aero_loads.h"
#include "core/models/aero_table.h"
#include "core/models/atmosphere.h"
#include "core/models/case.h"
#include "core/models/gravity.h"
#include "core/models/environment.h"
#include "core/models/parachute_inflation.h"
#include "core/quaternion/quaternion_options.h"
#include "core/quaternion/quaternion_run_state.h"
#include "core/models/rigid_body_dynamics.h"
#include "core/models/scalar_part.h"
#include "core/models/tether_spring.h"
#include "core/multibody/case_1974_laws.h"
#include "core/multibody/multibody_model.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::quaternion {

// ---------------------------------------------------------------------------------------
// Building the model and the initial state.
// ---------------------------------------------------------------------------------------

/// The model of a Case (masses as the listing, inertia moved to the c.g., tables, inflation,
/// apparent mass, tether law, IXPB, IYPB at T0 as the rigid decelerator's inertia, the
/// schedule and the initial state); of the options only mass_rates, decelerator_damping and
/// added_mass_terms are read. Throws InputError.
multibody::QuaternionModel MakeQuaternionModel(const models::Case& c, const QuaternionOptions& o);

/// The RK4 step DT1 [s] of the case (automatic when OPDT = 1); throws InputError unless > 0.
double RunStep(const models::Case& c);

/// Initial state (26 or 13 elements) from the case's 1974 initial conditions; the
/// decelerator is placed as legacy_euler::InitialLegacyState places it.
Eigen::VectorXd MakeInitialState(const models::Case& c, const multibody::QuaternionModel& m);

/// The case's values of the differentiable parameters (scale 1, CCRIT of the case).
multibody::CaseParameters<double> CaseParametersOf(const multibody::QuaternionModel& m);

/// [m] The tether's attachment Bt from the forebody c.g., forebody axes, and the confluence
/// point Pc from the decelerator c.g. Po, decelerator axes (AP along X_pb, or where a direct
/// decelerator has it).
Eigen::Vector3d TetherPointOnForebody(const multibody::QuaternionModel& m);
Eigen::Vector3d TetherPointOnDecelerator(const multibody::QuaternionModel& m);

/// Node and link indices of the pair's multibody model (MakeCaseMultibodyModel).
struct CaseMultibodyIndex {
  static constexpr int kForebody = 0;     ///< node
  static constexpr int kDecelerator = 1;  ///< node (with a decelerator)
  static constexpr int kTether = 0;       ///< link
  // Offsets in the flattened state (RigidBodyStateIndex within each body).
  static constexpr int kForebodyState = 0;
  static constexpr int kDeceleratorState = models::RigidBodyStateIndex::kSize;
  static constexpr int kPairStateSize = 2 * models::RigidBodyStateIndex::kSize;
};

/// The case as a multibody model: the forebody (node 0, kForebody1974), with a decelerator
/// the decelerator (node 1, kDecelerator1974, Kirchhoff unless given directly) and the
/// tether (link 0, kCase1974) from Bt to Pc; the state is the 26 (or 13) numbers of
/// m.initial_state. Bound to one run's state: it reads run.inflation and records clamping
/// in run.clamp, so it (and the MultibodySystem built from it) is that run's and must not
/// outlive m or run.
multibody::Model MakeCaseMultibodyModel(const multibody::QuaternionModel& m, QuaternionRunState& run);
/// As above, bound to no run's state yet (Case1974Binding's inflation and clamp are null):
/// the run loop binds its own (RunSequence).
multibody::Model MakeCaseMultibodyModel(const multibody::QuaternionModel& m);

/// The case's pair as the scenario of the one run loop (core/sequence/sequence_runner.h): its
/// multibody model (unbound), the initial state of m, t0 = T0, rows every DT1·DTP up to row
/// `rows` (≥ 1), no events, no floor (the altitude stop HHH is the run's, at rows).
sequence::SequenceCase MakeCaseSequence(const multibody::QuaternionModel& m, long rows);

}  // namespace drogue::core::quaternion
