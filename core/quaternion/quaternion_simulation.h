#pragma once
/// @file
/// The quaternion formulation run from a Case: the forebody (c.g. offset, full inertia) and
/// the decelerator as two rigid bodies with unit quaternions (on the multibody engine, MakeCaseMultibodyModel), wired to
/// the shared models exactly as legacy_euler/subr.cc wires them for the 1974 formulation:
///
/// - the 1962 atmosphere and the listing's gravity g(Z) at the forebody's altitude Z (of O),
///   for both bodies (as the listing: DENS(Z) and G feed the decelerator too);
/// - forebody aerodynamics at O from the air-relative velocity of O in body axes and ω_IB_B;
/// - the drag-area history, with XPBDI latched at step starts (RK4) or exactly at the reefing
///   boundaries TOTRk (DP5(4), which also restarts at each stage's TINF, TOI, TOIR kinks);
/// - the decelerator's apparent masses MPAL, MPS and inertias IXPB, IYPB (see
///   ApparentMassRates for how their time rates enter);
/// - decelerator aerodynamics at its c.g., with the model's damping law
///   (core/models/decelerator_damping.h): roll-invariant by default, or the listing's with
///   θ̇p = −ω_y of the decelerator body (in the 1974 kinematics ω_P,y = −θ̇p exactly);
/// - the quasilinear (or constant) tether between Bt and the confluence point Pc, with CSIGP
///   and MPL of the current evaluation. The quaternion pair is tension only (a damper that
///   would push is clamped to slack); the 1974 listing lets TPD go negative.
///
/// Masses as the listing: M = WT/G0 and MP = (WTC + WTL)/G0, G0 = 32.17 ft/s². The Case's
/// IXB … are about the body axes at O (as eq. 18 uses them); they are moved to the c.g. with
/// the parallel-axis theorem.

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/models/case.h"
#include "core/models/parachute_inflation.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_options.h"

namespace drogue::core::quaternion {

/// Why a quaternion run stopped.
enum class EndReason {
  kTime,      ///< reached TTT
  kAltitude,  ///< an output row had Z < HHH (that row is written, as the listing does)
  kError,     ///< a RunError part-way; rows so far are kept
};

/// What a quaternion run did.
struct RunSummary {
  EndReason reason = EndReason::kTime;
  std::string error;          ///< the RunError message when reason == kError
  /// [N] with kError: the tension the failure says was passed (RunError::tension_exceeded)
  double error_tension_exceeded = std::numeric_limits<double>::quiet_NaN();
  std::string integrator;     ///< "RK4" or "DP5(4)"
  double t_end = 0;           ///< [s] time of the last state
  double dt = 0;              ///< [s] RK4 step (0 for DP5(4))
  double output_interval = 0; ///< [s] DT1·DTP
  long steps = 0;             ///< accepted steps
  long rejected_steps = 0;    ///< DP5(4) only
  long rhs_evaluations = 0;
  std::size_t rows = 0;        ///< output times reached (rows handed to the sink, if any)
  double peak_tens = 0;       ///< [N] peak TENS over the output rows
  double peak_tens_time = 0;  ///< [s]
  std::vector<std::string> clamping;  ///< table-edge clamping, one line per table/axis
  /// The state at t_end (26 or 13 elements, CaseMultibodyIndex order) and the inflation
  /// latch (XPBDI) then: with them core/quaternion/quaternion_jacobian.h linearizes at t_end.
  Eigen::VectorXd final_state;
  models::InflationState final_inflation_state;
};

/// Receives each output row as soon as it is computed (SI, radians). An empty sink means
/// "no rows": the run then does not assemble them (the summary's rows, peak TENS and the
/// altitude stop are the same either way).
using RowSink = std::function<void(const output::OutputRow&)>;

/// Whether rows of `columns` fill output column `column` (col:: index) where the quaternion
/// state defines it (RowColumns::kStateAndLoads leaves the derivative's columns NaN).
bool FillsColumn(RowColumns columns, std::size_t column);

/// Runs one case with the quaternion formulation: MakeQuaternionModel, then the run below.
/// Throws InputError for a case it cannot build; a RunError part-way (also one the sink
/// throws, e.g. a failed write) ends the run with reason kError after the rows written.
RunSummary RunQuaternion(const models::Case& c, const QuaternionOptions& options,
                                   const RowSink& sink);

/// Runs a built model. The model is only read (each run owns its QuaternionRunState), so
/// several threads may run one shared model at once, with the same or different options;
/// each run's rows are bit-identical to a serial run's. options.mass_rates and
/// options.decelerator_damping must be the model's (InputError otherwise); the other options
/// are the run's.
RunSummary RunQuaternion(const multibody::QuaternionModel& model,
                                   const QuaternionOptions& options,
                                   const RowSink& sink);

}  // namespace drogue::core::quaternion
