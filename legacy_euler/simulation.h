#pragma once
/// @file
/// The 1974 main program: initialisation from the case, the RK4 loop with the listing's DT
/// control (DT1, DT1/5 within ETA1 of θ = ±90°, halving during inflation), output every DTP
/// integrations, termination at TTT or below HHH (checked at output rows, as the listing
/// does; at every step when the output interval DT1·DTP exceeds the run TTT − T0, a
/// departure: docs/legacy-reconstruction.md), and the freeze-window bookkeeping.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/output/output_schema.h"
#include "legacy_euler/legacy_model.h"
#include "legacy_euler/subr.h"

namespace drogue::legacy_euler {

/// Why a run stopped.
enum class EndReason {
  kTime,      ///< T > TTT ("RUN ENDED BY CONSTRAINTS")
  kAltitude,  ///< Z < HHH ("RUN ENDED BY CONSTRAINTS")
  kError,     ///< a RunError part-way (NaN, singular system …); rows so far are kept
};

/// One passage through the freeze window 1 − |sin θ| < EPSI.
struct FreezeWindow {
  double t_enter = 0;        ///< [s] first SUBR evaluation with held accelerations
  double t_exit = 0;         ///< [s] first evaluation after it without
  double true_enter = 0;     ///< [s] crossing of 1 − |sin θ| = EPSI, interpolated in steps
  double true_exit = 0;      ///< [s]
  double tniny = 0;          ///< [s] what the listing's TNINY counted during the window
  int frozen_evaluations = 0;  ///< SUBR calls that held the accelerations
};

/// Run summary printed on stdout and used by `drogue compare`.
struct RunSummary {
  EndReason reason = EndReason::kTime;
  std::string error;       ///< the RunError message when reason == kError
  /// [N] with kError: the tension the failure says was passed (RunError::tension_exceeded)
  double error_tension_exceeded = std::numeric_limits<double>::quiet_NaN();
  double t_end = 0;        ///< [s]
  long steps = 0;          ///< integration steps taken
  std::size_t rows = 0;    ///< output rows (handed to the sink, if any)
  double peak_tens = 0;    ///< [N] peak tether tension over all step starts
  double peak_tens_time = 0;  ///< [s]
  double tniny = 0;        ///< [s] the listing's TNINY at the end
  double true_frozen_time = 0;  ///< [s] the time actually spent in the window(s)
  long frozen_steps = 0;   ///< steps whose first evaluation held the accelerations
  std::vector<FreezeWindow> windows;
  std::vector<std::string> clamping;  ///< table-edge clamping, one line per table/axis
  double dt1 = 0;          ///< [s] the step used (DT1)
};

/// Receives each output row as soon as it is computed (SI, radians). An empty sink means
/// "no rows": none is assembled (the summary is the same either way).
using RowSink = std::function<void(const core::output::OutputRow&)>;

/// Runs one case with the 1974 formulation: MakeLegacyModel, then the run below. Throws
/// core::InputError for a case it cannot build; never throws core::RunError: a failure
/// part-way (also a RunError the sink throws, e.g. a failed write) ends the run with reason
/// kError after the rows already written.
RunSummary RunLegacy(const core::models::Case& c, const LegacyOptions& options, const RowSink& sink);

/// Runs a built model. The model is only read (each run owns its LegacyRunState), so several
/// threads may run one shared model at once, each bit-identical to a serial run.
RunSummary RunLegacy(const LegacyModel& model, const RowSink& sink);

}  // namespace drogue::legacy_euler
