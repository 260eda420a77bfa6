#pragma once
/// @file
/// One run of a recovery sequence (issue 14): the chain of phases, each an immutable
/// multibody::Model integrated by DP5(4) (core/numerics/integrators.h) until the next event,
/// which is located exactly (scheduled times are step ends; state triggers are roots of the
/// dense output), applied (core/sequence/apply_actions.h), logged, and written as rows.
/// At each stop (the earliest root, a scheduled time, a phase start) every event due there
/// fires, in the case's order, each judged on the model the events before it left: a
/// scheduled time reached, or a state trigger that holds (TriggerHolds) — equal roots, and
/// triggers already true when their phase begins (issue 22).
///
/// Rows, in time order:
///   - kGrid: every output_interval_s on the absolute grid t0 + k·interval (k = 0, 1, …),
///     up to t_end (the grid's last point within kGridSlack of t_end counts);
///   - at each event, two rows: kBeforeEvent, the state with the old phase's model (the
///     loads just before the event: the tension of a link at its release), then kEvent, the
///     state with the new phase's model (the loads just after), at the event's time. Both
///     carry the event's name. For a located root the kBeforeEvent row is at the root's near
///     bracket end (within event_time_tolerance_s before it, where the trigger does not hold
///     yet: a line at its stretch carries no load), the kEvent row at its far end; for a
///     scheduled time, and for the later events fired at one stop, both rows share the state. A grid time that is a scheduled event's time (kTime, kAfterEvent;
///     within kGridSlack·interval, as 3 × 0.1 is 0.3) is written only as these two rows;
///   - kEnd: the last row, at t_end when it is not a grid time, or where the floor altitude
///     was reached by the phase's first node (located like an event).
/// A run error (a non-finite state, the step limit, a failing derivative, an action that no
/// longer fits at its firing time) ends the run: the rows written so far stay written and the
/// result says what happened (SequenceResult::error).

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/models/parachute_inflation.h"
#include "core/models/work_limits.h"
#include "core/multibody/multibody_system.h"
#include "core/sequence/load_peaks.h"
#include "core/sequence/sequence_case.h"
#include "core/sequence/sequence_validation.h"

namespace drogue::core::sequence {

/// One output row; references are valid during the callback only.
struct SequenceRow {
  enum class Kind { kGrid, kBeforeEvent, kEvent, kEnd };
  Kind kind = Kind::kGrid;
  double t_s = 0.0;
  const multibody::MultibodySystem* system = nullptr;  ///< the phase's system (model, layout, loads)
  const Eigen::VectorXd* x = nullptr;       ///< its state (system->layout())
  /// One per system->model().links (empty when SequenceOptions::link_loads is false).
  std::vector<multibody::LinkState> links;
  std::string event;                        ///< kBeforeEvent / kEvent: the event's name
};

/// How a run steps (the one place a run's stepping is chosen).
enum class SequenceIntegrator {
  kDormandPrince54,  ///< adaptive, events located on the dense output
  /// The 1974 pair's classical RK4 at a fixed step (rk4_steps_per_row steps per output
  /// interval), the inflation latch at every step start; a case without events, floor or
  /// drag-area changes (nothing to locate).
  kRk4,
};

/// Settings of a sequence run.
struct SequenceOptions {
  SequenceIntegrator integrator = SequenceIntegrator::kDormandPrince54;
  /// kRk4: steps per output interval (≥ 1); the step is output_interval_s / this.
  long rk4_steps_per_row = 0;
  /// [s] DP5(4): the first step (0: Hairer's starting-step heuristic at every segment).
  double first_step_s = 0.0;
  /// DP5(4): each later segment starts with the mean accepted step of the segment before
  /// (the 1974 pair's restarts at its kinks), capped at the segment's length.
  bool carry_step = false;
  /// Every row carries each link's state (SequenceRow::links) and the result every link's
  /// peak tension on the integration (load_peaks.h); false: neither (a 1974 pair run, whose
  /// rows compute their own tether columns).
  bool link_loads = true;
  /// Called after each row: true stops the run there (SequenceEnd::kStopped), that row
  /// written — the 1974 altitude stop HHH at output rows. Empty: never.
  std::function<bool(const SequenceRow&)> stop_after_row;
  /// The run as the work-limit messages name it.
  std::string run_label = "the sequence run";
  /// DP5(4): a beaded riser whose waves have died out is reduced to its massless chain, its
  /// beads' mass at its ends, until a load on it changes fast again (core/sequence/
  /// riser_reduction.h; docs/riser.md); false: every riser resolved throughout.
  bool reduce_risers = true;
  double rtol = 1e-8;   ///< DP5(4) relative tolerance
  double atol = 1e-10;  ///< DP5(4) absolute tolerance, every state
  double max_step_s = 0.0;  ///< [s] largest step; 0: unbounded
  /// [s] width of the bracket a state trigger's root is located in (DormandPrinceOptions).
  double event_time_tolerance_s = 1e-12;
  /// max_steps: accepted + rejected steps of the whole run; max_work: those steps × the state
  /// size of their phase (both estimated before the run too: core/sequence/sequence_work.h)
  models::WorkLimits limits;
};

/// How the run ended.
enum class SequenceEnd {
  kEndTime,
  kFloor,
  kError,
  kStopped,  ///< SequenceOptions::stop_after_row said so at a row
};

/// What a run did.
struct SequenceResult {
  std::vector<EventRecord> events;  ///< fired events in time order
  /// Every link's peak tension on the integration (every step, refined on the dense output;
  /// core/sequence/load_peaks.h), overall and per phase; up to the failure on kError.
  SequencePeaks peaks;
  SequenceEnd end = SequenceEnd::kEndTime;
  std::string error;      ///< kError: the message (InputError or RunError text)
  /// [N] kError: the tension the failure says was passed (RunError::tension_exceeded)
  double error_tension_exceeded = std::numeric_limits<double>::quiet_NaN();
  double t_final_s = 0.0;  ///< [s] where the run ended (kError: where the failure was met)
  long rows = 0;
  int phases = 0;         ///< phases begun: 1 + the events fired
  long accepted_steps = 0;
  long rejected_steps = 0;
  long rhs_evaluations = 0;
  /// [s] Each span the risers were reduced (reduce_risers): from the row where they settled
  /// to the switch back (the run's end if none).
  std::vector<std::array<double, 2>> reduced_spans_s;
  /// The last state known and its time: at the end, or the last row's before a failure
  /// (its phase's layout).
  Eigen::VectorXd final_state;
  double final_state_t_s = 0.0;
  /// The 1974 laws' inflation latch at the end (Model::case_1974; else unset).
  models::InflationState final_inflation;
  /// The 1974 laws' table-edge clamping (ClampLog::Summary, one line per table/axis).
  std::vector<std::string> clamping;
};

/// Row callback of RunSequence.
using SequenceRowCallback = std::function<void(const SequenceRow&)>;

/// Runs `sequence` (ValidateSequence first, core/sequence/sequence_validation.h, then the
/// rows and the estimated work against options.limits: InputError before any row) and calls `on_row`
/// for every row. A failure during the run is returned, not thrown (result.end = kError), so
/// that the events and rows so far are reported; an exception from `on_row` propagates.
SequenceResult RunSequence(const SequenceCase& sequence, const SequenceOptions& options,
                           const SequenceRowCallback& on_row);

/// As RunSequence with the state held at its size N fixed at compile time (the 1974 pair's 26
/// or 13, whose DP5(4) error norm then reduces as it always has; instantiated for those two):
/// a case without events that change the state's size.
template <int N>
SequenceResult RunSequenceOfSize(const SequenceCase& sequence, const SequenceOptions& options,
                                 const SequenceRowCallback& on_row);

}  // namespace drogue::core::sequence
