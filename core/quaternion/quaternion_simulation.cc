#include "core/quaternion/quaternion_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/models/error.h"
#include "core/models/work_limits.h"
#include "core/quaternion/pair_rows.h"
#include "core/quaternion/quaternion_model.h"
#include "core/sequence/sequence_runner.h"

using drogue::core::models::Case;
using drogue::core::models::CheckWorkCount;
using drogue::core::models::FormatCount;
using drogue::core::models::InputError;
using drogue::core::models::OutputIntervalCount;
using drogue::core::output::OutputRow;
using drogue::core::multibody::QuaternionModel;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::RunError;
namespace col = drogue::core::output::col;
using drogue::core::models::kMaxWorkLimit;

namespace drogue::core::quaternion {

namespace {

// ---------------------------------------------------------------------------------------
// The run: the case's pair as a scenario of the one run loop (RunSequenceOfSize).
// ---------------------------------------------------------------------------------------

/// One run of the model m on the one run loop (core/sequence/sequence_runner.h) with the
/// pair's particulars: the integrator (RK4 at DT1 with XPBDI at step starts, or DP5(4)
/// restarting at the 1974 kinks and starting each segment with the previous one's mean
/// step), rows on the DT1·DTP grid as the 1974 columns (FillRow), the altitude stop HHH at
/// rows, the work limits' messages in the pair's inputs.
template <int N>
RunSummary Run(const QuaternionModel& m, const QuaternionOptions& o,
                         const RowSink& sink) {
  using State = Eigen::Matrix<double, N, 1>;
  RunSummary summary;
  const double dt1 = m.step;
  const double dtp = m.output_steps;
  const double interval = dt1 * dtp;
  summary.output_interval = interval;
  const double t0 = m.t0;
  const double t_end = o.t_end.value_or(m.t_final);
  // Output index k covers t0 + k·interval ≤ t_end (OutputIntervalCount's slack absorbs TTT
  // written as a decimal multiple of the interval). Counted in double and checked against
  // the limits before any conversion: TTT = 1e300 or DT1 = 1e-300 is refused, not UB.
  const double rows_needed = OutputIntervalCount(t0, t_end, interval);
  const std::string grid = (o.t_end ? "--t-end = " : "TTT = ") + FormatCount(t_end) +
                           " s, T0 = " + FormatCount(t0) + " s, DT1 = " + FormatCount(dt1) +
                           " s, DTP = " + FormatCount(dtp);
  CheckWorkCount(rows_needed, o.limits.max_rows, "output rows", grid, "--max-rows");
  const long n_rows = static_cast<long>(rows_needed);

  sequence::SequenceOptions so;
  so.link_loads = false;  // the rows compute their own tether columns
  so.limits.max_steps = o.limits.max_steps;
  so.limits.max_rows = kMaxWorkLimit;  // the pair's rows are checked above, in its terms
  so.limits.max_work = kMaxWorkLimit;  // the pair's bound is its steps
  if (o.integrator == QuaternionIntegrator::kRk4) {
    summary.integrator = "RK4";
    const double h = o.dt.value_or(dt1);
    if (!(h > 0)) throw InputError("--dt: the RK4 step must be positive");
    const double ratio = interval / h;
    // Every row interval is `ratio` steps (checked in double, before lround).
    const std::string steps = grid + ", RK4 step " + FormatCount(h) + " s";
    CheckWorkCount(rows_needed * ratio, o.limits.max_steps, "RK4 steps", steps, "--max-steps");
    if (!(ratio <= kMaxWorkLimit)) {
      throw InputError("DT1·DTP is " + FormatCount(ratio) + " RK4 steps (" + steps +
                       "), more than " + FormatCount(kMaxWorkLimit) + ": lower DTP1");
    }
    const long per_row = std::lround(ratio);
    // The output interval must be a whole number of steps (to rounding of decimal inputs).
    constexpr double kWholeStepsTolerance = 1e-6;
    if (per_row < 1 || std::abs(ratio - static_cast<double>(per_row)) > kWholeStepsTolerance) {
      throw InputError("--dt: DT1·DTP = " + std::to_string(interval) +
                       " s is not a whole number of RK4 steps of " + std::to_string(h) + " s");
    }
    summary.dt = interval / static_cast<double>(per_row);
    so.integrator = sequence::SequenceIntegrator::kRk4;
    so.rk4_steps_per_row = per_row;
  } else {
    summary.integrator = "DP5(4)";
    so.rtol = o.rtol;
    so.atol = o.atol;
    so.first_step_s = std::min(dt1, interval);
    so.carry_step = true;
    so.run_label = "the DP5(4) run";
  }

  PairRows<State> rows(m, o);
  OutputRow row{};
  std::string sink_error;  // a RunError of the sink (a failed write) ends the run there
  double sink_tension = std::numeric_limits<double>::quiet_NaN();
  double z = 0;
  // An output row: assembled only for a sink; the summary's peak TENS and the altitude
  // stop need only Z and TENS.
  const auto on_row = [&](const sequence::SequenceRow& r) {
    double tens = 0;
    if (sink) {
      rows.Fill(r, &row);
      try {
        sink(row);
      } catch (const RunError& e) {
        sink_error = e.what();
        sink_tension = e.tension_exceeded;
      }
      z = row[col::Z];
      tens = row[col::TENS];
    } else {
      rows.SummaryValues(r, &z, &tens);
    }
    ++summary.rows;
    if (tens > summary.peak_tens) {
      summary.peak_tens = tens;
      summary.peak_tens_time = r.t_s;
    }
  };
  // No whole interval to run (t_end within one of T0, e.g. linearize --at T0): the row at T0
  // alone, the loop's scenario reaching the first grid time but stopped after that row.
  const bool first_row_only = n_rows == 0;
  so.stop_after_row = [&](const sequence::SequenceRow&) {
    // the listing's constraint, at rows
    return !sink_error.empty() || z < m.min_altitude || first_row_only;
  };
  const sequence::SequenceResult result = sequence::RunSequenceOfSize<N>(
      MakeCaseSequence(m, std::max(n_rows, 1L)), so, on_row);

  summary.steps = result.accepted_steps;
  summary.rejected_steps = result.rejected_steps;
  summary.rhs_evaluations = result.rhs_evaluations;
  if (!sink_error.empty()) {
    summary.reason = EndReason::kError;
    summary.error = sink_error;
    summary.error_tension_exceeded = sink_tension;
  } else if (result.end == sequence::SequenceEnd::kStopped && z < m.min_altitude) {
    summary.reason = EndReason::kAltitude;
  } else if (result.end == sequence::SequenceEnd::kError) {
    summary.reason = EndReason::kError;
    summary.error = result.error;
    summary.error_tension_exceeded = result.error_tension_exceeded;
  }
  summary.t_end = result.final_state_t_s;
  summary.final_state = result.final_state;
  summary.final_inflation_state = result.final_inflation;
  summary.clamping = result.clamping;
  return summary;
}

}  // namespace

bool FillsColumn(RowColumns columns, std::size_t column) {
  if (columns == RowColumns::kAll) return true;
  namespace c = col;
  // What FillRow leaves out of kStateAndLoads rows.
  static constexpr std::size_t kDerivativeColumns[] = {
      c::XDD,    c::YDD,    c::ZDD,    c::GAME,   c::CHIE,   c::PSIDE,  c::THEDE,
      c::PHIDE,  c::PSIDDE, c::THEDDE, c::PHIDDE, c::XPDD,   c::YPDD,   c::ZPDD,
      c::GAMPE,  c::PSIPE,  c::THEPE,  c::PSIPDE, c::THEPDE};
  for (const std::size_t k : kDerivativeColumns) {
    if (k == column) return false;
  }
  return true;
}

RunSummary RunQuaternion(const QuaternionModel& m, const QuaternionOptions& options,
                                   const RowSink& sink) {
  if (options.mass_rates != m.mass_rates) {
    throw InputError("RunQuaternion: the options' mass_rates differ from the model's (a model "
                     "option: build the model with them)");
  }
  if (options.decelerator_damping != m.decelerator_damping) {
    throw InputError("RunQuaternion: the options' decelerator_damping differs from the "
                     "model's (a model option: build the model with it)");
  }
  if (options.added_mass_terms != m.added_mass_terms) {
    throw InputError("RunQuaternion: the options' added_mass_terms differ from the model's (a "
                     "model option: build the model with them)");
  }
  // Everything this run changes is the run loop's and the rows'; the model stays untouched.
  if (m.has_decelerator) return Run<CaseMultibodyIndex::kPairStateSize>(m, options, sink);
  return Run<RigidBodyStateIndex::kSize>(m, options, sink);
}

RunSummary RunQuaternion(const Case& c, const QuaternionOptions& options,
                                   const RowSink& sink) {
  return RunQuaternion(MakeQuaternionModel(c, options), options, sink);
}

}  // namespace drogue::core::quaternion
