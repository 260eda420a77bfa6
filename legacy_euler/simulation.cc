#include "legacy_euler/simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/models/error.h"
#include "core/models/work_limits.h"
#include "legacy_euler/euler_kinematics.h"

namespace drogue::legacy_euler {
namespace {

using Derivative = std::array<double, 2 * q::kCount>;  // (q̇, q̈)

LegacyState Advance(const LegacyState& y, const Derivative& k, double h) {
  LegacyState out = y;
  for (std::size_t i = 0; i < q::kCount; ++i) {
    out.q[i] += h * k[i];
    out.qd[i] += h * k[q::kCount + i];
  }
  return out;
}

void CheckFinite(const LegacyState& y, double t) {
  static const char* kNames[q::kCount] = {"PSI", "THE", "PHI", "X", "Y", "Z",
                                         "PSIP", "THEP", "XP", "YP", "ZP"};
  for (std::size_t i = 0; i < q::kCount; ++i) {
    if (!std::isfinite(y.q[i]) || !std::isfinite(y.qd[i])) {
      std::ostringstream msg;
      msg << "state became non-finite at T = " << t << " s: " << kNames[i] << " = " << y.q[i]
          << ", its rate = " << y.qd[i];
      throw core::models::RunError(msg.str());
    }
  }
}

// 1 − |sin θ| with the listing's single-precision sine (the freeze and DT-cut tests).
double DistanceFromVertical(const LegacyState& y, const Trig74& trig) {
  return 1.0 - std::abs(trig.sin(y.q[q::kTheta]));
}

}  // namespace

RunSummary RunLegacy(const core::models::Case& c, const LegacyOptions& options, const RowSink& sink) {
  return RunLegacy(MakeLegacyModel(c, options), sink);
}

RunSummary RunLegacy(const LegacyModel& m, const RowSink& sink) {
  RunSummary summary;
  LegacyRunState run;  // everything this run changes; the model stays untouched
  const Trig74& trig = m.trig;
  const core::models::RunControl& control = m.control;
  const double dt1 = m.dt1;
  summary.dt1 = dt1;

  // The work the case asks for, checked before the run (in double: DT1 = 1e-300 gives
  // 5e300 steps, refused): the listing's steps at DT1 from T0 to TTT, and its rows.
  const double span = std::max(control.ttt - control.t0, 0.0);
  const double steps_needed = span / dt1;
  const std::string grid = "TTT = " + core::models::FormatCount(control.ttt) +
                           " s, T0 = " + core::models::FormatCount(control.t0) +
                           " s, DT1 = " + core::models::FormatCount(dt1) + " s";
  const core::models::WorkLimits& limits = m.options.limits;
  core::models::CheckWorkCount(steps_needed, limits.max_steps, "legacy steps", grid, "--max-steps");
  core::models::CheckWorkCount(steps_needed / std::max(control.dtp, 1.0), limits.max_rows,
                       "legacy output rows", grid + ", DTP = " + core::models::FormatCount(control.dtp),
                       "--max-rows");
  // Bound of the steps actually taken (DT1/5 near θ = ±90°, the inflation's halvings), and
  // of a step that no longer advances T (T + DT == T).
  const double max_steps = std::min(limits.max_steps, core::models::kMaxWorkLimit);
  // Departure from the listing (docs/legacy-reconstruction.md, "Termination"): it acts on
  // TTT and HHH at output rows only, so with an output interval longer than the whole run
  // (DTP1 = 1e300) it would never stop. Then the constraint ends the run at the step where
  // it first holds, with a row there. Otherwise the listing's rule stands: the run ends at
  // the next row, less than one interval (≤ TTT − T0) later.
  const bool end_at_any_step = control.dtp * dt1 > control.ttt - control.t0;

  double t = control.t0;
  LegacyState y = m.initial;
  double dt = dt1;
  if (DistanceFromVertical(y, trig) < control.eta1) dt = dt1 / 5.0;

  int dtpc = 0;  // integrations since the last output row (DTPC)
  bool first = true;
  core::output::OutputRow row{};
  bool in_window = false;
  FreezeWindow window;
  double tniny_at_enter = 0;
  std::vector<std::pair<double, double>> true_windows;  // crossings of 1 − |sin θ| = EPSI
  double prev_t = t, prev_w = DistanceFromVertical(y, trig) - control.epsi;

  try {
    while (true) {
      // Label 100: the constraints are tested here but act only after an output row.
      const bool constrained = y.q[q::kZ] < control.hhh || t > control.ttt;
      bool output = first;
      if (!first) {
        ++dtpc;
        if (dtpc >= control.dtp) output = true;
      }
      if (constrained && end_at_any_step) output = true;
      Derivative k1;
      auto eval = [&](double te, const LegacyState& ye) {
        const double tniny_before = run.tniny;
        const LegacyAccelerations a = EvaluateSubr(m, te, ye, dt, run);
        Derivative k;
        for (std::size_t i = 0; i < q::kCount; ++i) {
          k[i] = ye.qd[i];
          k[q::kCount + i] = a[i];
        }
        // Freeze-window bookkeeping at SUBR resolution.
        if (run.frozen) {
          if (!in_window) {
            in_window = true;
            window = FreezeWindow{};
            window.t_enter = te;
            tniny_at_enter = tniny_before;
          }
          ++window.frozen_evaluations;
        } else if (in_window) {
          in_window = false;
          window.t_exit = te;
          window.tniny = run.tniny - tniny_at_enter;
          summary.windows.push_back(window);
        }
        return k;
      };
      // Label 101: CALL SUBR and write the row; its evaluation serves RK4's first stage.
      k1 = eval(t, y);
      const double tens = run.record[core::output::col::TENS];
      if (tens > summary.peak_tens) {
        summary.peak_tens = tens;
        summary.peak_tens_time = t;
      }
      if (run.frozen) ++summary.frozen_steps;
      if (output) {
        dtpc = 0;
        first = false;
        if (sink) {  // no consumer, no row (peak TENS comes from every step start above)
          FillRow(run, t, y, row);
          sink(row);
        }
        ++summary.rows;
        if (constrained) {
          summary.reason = y.q[q::kZ] < control.hhh ? EndReason::kAltitude : EndReason::kTime;
          break;
        }
      }
      // Label 103: RK4 (the listing's increments AA, BB are the standard RK4 stages).
      const double h = dt;
      const Derivative k2 = eval(t + 0.5 * h, Advance(y, k1, 0.5 * h));
      const Derivative k3 = eval(t + 0.5 * h, Advance(y, k2, 0.5 * h));
      const Derivative k4 = eval(t + h, Advance(y, k3, h));
      Derivative sum;
      for (std::size_t i = 0; i < sum.size(); ++i) {
        sum[i] = (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
      }
      y = Advance(y, sum, h);
      t += h;
      ++summary.steps;
      CheckFinite(y, t);
      if (static_cast<double>(summary.steps) > max_steps) {
        std::ostringstream msg;
        msg << "the legacy run took " << summary.steps << " steps by T = " << t
            << " s (TTT = " << control.ttt << " s), the limit: raise it with --max-steps";
        throw core::models::RunError(msg.str());
      }
      // The true window, from the sign of 1 − |sin θ| − EPSI between step ends.
      const double w = DistanceFromVertical(y, trig) - control.epsi;
      if ((prev_w >= 0) != (w >= 0)) {
        const double tc = prev_t + (t - prev_t) * prev_w / (prev_w - w);
        if (w < 0) {
          true_windows.emplace_back(tc, NAN);
        } else if (!true_windows.empty()) {
          true_windows.back().second = tc;
        }
      }
      prev_t = t;
      prev_w = w;
      // Lines 659–660: DT1/5 within ETA1 of the singularity, else DT1.
      dt = DistanceFromVertical(y, trig) < control.eta1 ? dt1 / 5.0 : dt1;
    }
  } catch (const core::models::RunError& e) {
    summary.reason = EndReason::kError;
    summary.error = e.what();
    summary.error_tension_exceeded = e.tension_exceeded;
  }
  if (in_window) {
    window.t_exit = t;
    window.tniny = run.tniny - tniny_at_enter;
    summary.windows.push_back(window);
  }
  if (prev_w < 0 && !true_windows.empty() && std::isnan(true_windows.back().second)) {
    true_windows.back().second = t;  // the run ended inside the window
  }
  for (const auto& [enter, exit] : true_windows) summary.true_frozen_time += exit - enter;
  // Pair each SUBR-resolution window with the true window it overlaps.
  for (FreezeWindow& fw : summary.windows) {
    for (const auto& [enter, exit] : true_windows) {
      if (enter <= fw.t_exit && exit >= fw.t_enter) {
        fw.true_enter = enter;
        fw.true_exit = exit;
        break;
      }
    }
  }
  summary.t_end = t;
  summary.tniny = run.tniny;
  summary.clamping = ClampingReport(run);
  return summary;
}

}  // namespace drogue::legacy_euler
