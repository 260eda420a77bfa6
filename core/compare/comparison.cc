#include "core/compare/comparison.h"

#include <algorithm>
#include <cmath>

#include "core/models/case_models.h"
#include "core/models/error.h"
#include "core/models/work_limits.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::compare {
namespace {

/// The legacy step near vertical is DT1/5 (ETA1 cut, listing lines 659–660): the reference
/// writes rows on that grid so that every legacy row time has one.
constexpr double kReferenceGridDivisor = 5.0;

/// Rows of the two runs are the same time when within this fraction of the reference grid
/// spacing: far above the legacy's accumulated rounding of t += DT (~1e-13 s over a run) and
/// far below the spacing itself.
constexpr double kTimeMatchFraction = 1e-6;

/// cos θ below which the 1974 Euler rates of the initial body rates are undefined (the
/// legacy's own start check, legacy_euler/simulation.cc).
constexpr double kVerticalStartCosine = 1e-12;

/// The reference: DP5(4) at `rtol`, `atol` with the decelerator damping law `damping`, rows
/// every DT1/(5·`refine`) up to `t_end`.
core::quaternion::RunSummary RunReference(const core::models::Case& c, double dt1, double t_end,
                                        double rtol, double atol,
                                        core::models::DeceleratorDamping damping, core::quaternion::EulerBranch euler,
                                        const core::models::WorkLimits& limits,
                                        std::vector<core::output::OutputRow>* rows,
                                        core::io::TrajectoryCsvWriter* csv, int refine = 1) {
  core::models::Case rc = c;
  rc.control.automatic_step = false;  // the grid only: DP5(4) physics does not read DT1
  rc.control.dt1 = dt1 / (kReferenceGridDivisor * refine);
  rc.control.dtp = 1;
  core::quaternion::QuaternionOptions qo;
  qo.integrator = core::quaternion::QuaternionIntegrator::kDormandPrince54;
  qo.rtol = rtol;
  qo.atol = atol;
  qo.t_end = t_end;
  qo.euler_branch = euler;
  qo.decelerator_damping = damping;
  qo.limits = limits;
  return core::quaternion::RunQuaternion(rc, qo, [&](const core::output::OutputRow& r) {
    rows->push_back(r);
    if (csv != nullptr) csv->Write(r);
  });
}

/// The legacy run's freeze windows as the divergence takes them.
std::vector<core::compare::FreezeWindowInput> WindowInputs(const legacy_euler::RunSummary& s) {
  std::vector<core::compare::FreezeWindowInput> windows;
  for (const legacy_euler::FreezeWindow& w : s.windows) {
    windows.push_back(
        {w.t_enter, w.t_exit, w.true_enter, w.true_exit, w.tniny, w.frozen_evaluations});
  }
  return windows;
}

}  // namespace

bool Comparison::failed() const {
  return legacy.reason == legacy_euler::EndReason::kError ||
         reference.reason == core::quaternion::EndReason::kError ||
         loose.reason == core::quaternion::EndReason::kError ||
         (half_step_legacy && half_step_legacy->reason == legacy_euler::EndReason::kError);
}

std::string FailedRunMessage(const Comparison& c) {
  const auto at = [](double t) { return " failed at T = " + core::models::FormatCount(t) + " s: "; };
  if (c.legacy.reason == legacy_euler::EndReason::kError) return "the legacy run" + at(c.legacy.t_end) + c.legacy.error;
  if (c.reference.reason == core::quaternion::EndReason::kError) {
    return "the quaternion reference (DP5(4))" + at(c.reference.t_end) + c.reference.error;
  }
  if (c.loose.reason == core::quaternion::EndReason::kError) {
    return "the reference's error-estimate rerun" + at(c.loose.t_end) + c.loose.error;
  }
  if (c.half_step_legacy && c.half_step_legacy->reason == legacy_euler::EndReason::kError) {
    return "the half-step legacy rerun (DT1/2)" + at(c.half_step_legacy->t_end) +
           c.half_step_legacy->error;
  }
  return "";
}

void CheckConvertible(const core::models::Case& c) {
  if (std::abs(std::cos(c.initial.theta)) < kVerticalStartCosine) {
    throw core::models::InputError(
        "initial.THEE = ±90 deg: the case cannot be converted; at the Euler singularity the "
        "1974 rates (PSIDE, PHIDE) of the initial body rates are undefined, so the legacy "
        "run cannot start and the quaternion start cannot be matched to it");
  }
}

void CheckReferenceRows(const core::models::Case& c, const ComparisonSettings& settings) {
  const double dt1 = settings.legacy.dt1_override.value_or(core::models::CaseStep(c));
  const int refine = settings.error_factor > 0 ? 2 : 1;  // RunComparison's finest reference
  const double spacing = dt1 / (kReferenceGridDivisor * refine);
  const std::string grid = "TTT = " + core::models::FormatCount(c.control.ttt) + " s, T0 = " +
                           core::models::FormatCount(c.control.t0) + " s, reference grid DT1/" +
                           std::to_string(static_cast<int>(kReferenceGridDivisor) * refine) +
                           " = " + core::models::FormatCount(spacing) + " s";
  core::models::CheckWorkCount(core::models::OutputIntervalCount(c.control.t0, c.control.ttt, spacing),
                       settings.legacy.limits.max_rows, "reference rows", grid, "--max-rows");
}

Comparison RunComparison(const core::models::Case& c, const ComparisonSettings& settings,
                         core::io::TrajectoryCsvWriter* legacy_csv,
                         core::io::TrajectoryCsvWriter* reference_csv) {
  CheckConvertible(c);
  CheckReferenceRows(c, settings);
  Comparison out;
  // Legacy run, every row kept (its FROZEN column is what the windows are checked against).
  out.legacy = legacy_euler::RunLegacy(c, settings.legacy, [&](const core::output::OutputRow& r) {
    out.legacy_rows.push_back(r);
    if (legacy_csv != nullptr) legacy_csv->Write(r);
  });
  // Reference and its error estimate, on the legacy's DT1/5 grid up to the legacy's end.
  const double dt1 = out.legacy.dt1;
  out.t_end = std::min(c.control.ttt, out.legacy.t_end);
  out.reference = RunReference(c, dt1, out.t_end, settings.rtol, settings.atol,
                               settings.reference_damping, settings.euler_branch,
                               settings.legacy.limits, &out.reference_rows, reference_csv);
  const double time_tolerance = kTimeMatchFraction * dt1 / kReferenceGridDivisor;
  out.divergence =
      core::compare::CalcDivergence(out.legacy_rows, out.reference_rows, WindowInputs(out.legacy),
                                    settings.thresholds, time_tolerance);
  if (settings.attribute) {
    std::optional<core::compare::Divergence> half;
    std::optional<double> half_failed_at;
    if (core::compare::NeedsHalfStepRun(out.divergence)) {
      legacy_euler::LegacyOptions lo = settings.legacy;
      lo.dt1_override = dt1 / 2;
      std::vector<core::output::OutputRow> half_rows;
      out.half_step_legacy = legacy_euler::RunLegacy(
          c, lo, [&](const core::output::OutputRow& r) { half_rows.push_back(r); });
      if (out.half_step_legacy->reason == legacy_euler::EndReason::kError) {
        half_failed_at = out.half_step_legacy->t_end;  // a truncated rerun attributes nothing
      } else {
        half = core::compare::CalcDivergence(half_rows, out.reference_rows,
                                             WindowInputs(*out.half_step_legacy),
                                             settings.thresholds, time_tolerance);
      }
    }
    out.attribution = core::compare::AttributeDivergence(out.divergence, dt1,
                                                         half ? &*half : nullptr, half_failed_at);
  }
  if (settings.exact != nullptr) {
    const core::models::ForebodyData& fb = c.forebody;
    // Torque-free about O: the validation cases put the c.g. at O (no offsets).
    const Eigen::Matrix3d I_B =
        core::models::InertiaTensorFrom1974(fb.ixb, fb.iyb, fb.izb, fb.ixyb, fb.ixzb, fb.iyzb);
    out.exact = core::compare::CalcExactErrors(*settings.exact, settings.exact_interpolation,
                                               I_B, out.legacy_rows, out.reference_rows,
                                               out.divergence, time_tolerance);
  }
  if (settings.error_factor > 0) {
    std::vector<core::output::OutputRow> loose_rows;
    out.loose = RunReference(c, dt1, out.t_end, settings.rtol * settings.error_factor,
                             settings.atol * settings.error_factor, settings.reference_damping,
                             settings.euler_branch, settings.legacy.limits,
                             &loose_rows, nullptr);
    core::compare::ReferenceError re;
    re.loose_difference =
        core::compare::MaxDifferences(loose_rows, out.reference_rows, time_tolerance);
    re.tolerance_ratio = 1.0 / settings.error_factor;
    std::vector<core::output::OutputRow> fine_rows;
    const core::quaternion::RunSummary fine = RunReference(
        c, dt1, out.t_end, settings.rtol, settings.atol, settings.reference_damping,
        settings.euler_branch, settings.legacy.limits, &fine_rows,
        nullptr, /*refine=*/2);
    if (fine.reason == core::quaternion::EndReason::kError) out.loose = fine;  // report it
    re.grid_difference =
        core::compare::MaxDifferences(fine_rows, out.reference_rows, time_tolerance);
    out.divergence.reference_error = re;
  }
  return out;
}

}  // namespace drogue::core::compare

namespace drogue::core::compare {
namespace {

const char* LegacyEnd(const legacy_euler::RunSummary& s) {
  switch (s.reason) {
    case legacy_euler::EndReason::kTime: return "time";
    case legacy_euler::EndReason::kAltitude: return "altitude Z < HHH";
    case legacy_euler::EndReason::kError: return "FAILED";
  }
  return "";
}

const char* QuaternionEnd(const core::quaternion::RunSummary& s) {
  switch (s.reason) {
    case core::quaternion::EndReason::kTime: return "time";
    case core::quaternion::EndReason::kAltitude: return "altitude Z < HHH";
    case core::quaternion::EndReason::kError: return "FAILED";
  }
  return "";
}

}  // namespace

CompareContext MakeCompareContext(const core::models::Case& c, const std::string& case_path,
                                  const ComparisonSettings& settings, const Comparison& cmp) {
  const legacy_euler::RunSummary& ls = cmp.legacy;
  const core::quaternion::RunSummary& qs = cmp.reference;
  CompareContext ctx;
  ctx.title = c.title;
  ctx.case_path = case_path;
  ctx.units = c.units;
  ctx.t_end = cmp.t_end;
  ctx.legacy_dt1 = ls.dt1;
  ctx.legacy_t_end = ls.t_end;
  ctx.legacy_end = LegacyEnd(ls) + (ls.error.empty() ? std::string() : ": " + ls.error);
  ctx.legacy_tniny = ls.tniny;
  ctx.legacy_true_frozen = ls.true_frozen_time;
  ctx.legacy_peak_tens = ls.peak_tens;
  ctx.legacy_peak_tens_time = ls.peak_tens_time;
  ctx.reference_integrator = qs.integrator;
  ctx.reference_rtol = settings.rtol;
  ctx.reference_atol = settings.atol;
  ctx.loose_rtol = settings.rtol * settings.error_factor;
  ctx.loose_atol = settings.atol * settings.error_factor;
  ctx.reference_output_interval = qs.output_interval;
  ctx.reference_steps = qs.steps;
  ctx.reference_end = QuaternionEnd(qs) + (qs.error.empty() ? std::string() : ": " + qs.error);
  ctx.reference_peak_tens = qs.peak_tens;
  ctx.reference_peak_tens_time = qs.peak_tens_time;
  return ctx;
}

}  // namespace drogue::core::compare
