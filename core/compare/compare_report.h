#pragma once
/// @file
/// Writers of a comparison (core/compare/divergence.h): the text report, the same as JSON
/// (machine-readable, SI and case units side by side), and the CSV of the differences over
/// time. Everything printed is in the case's units (angles in degrees); JSON carries both.

#include <ostream>
#include <string>

#include "core/compare/attribution.h"
#include "core/compare/divergence.h"
#include "core/compare/exact_reference.h"
#include "core/models/units.h"

namespace drogue::core::compare {

/// What the report says about the runs besides the divergence itself.
struct CompareContext {
  std::string title;                ///< case title (COM)
  std::string case_path;
  models::units::UnitSystem units = models::units::UnitSystem::kEnglish;
  double t_end = 0;                 ///< [s] end time compared (TTT or --t-end)
  double legacy_dt1 = 0;            ///< [s] the legacy step DT1
  double legacy_t_end = 0;          ///< [s] time of the legacy run's last state
  std::string legacy_end;           ///< how the legacy run ended ("time", "altitude", error)
  double legacy_tniny = 0;          ///< [s] TNINY at the end
  double legacy_true_frozen = 0;    ///< [s] true time in the window(s)
  double legacy_peak_tens = 0;      ///< [N]
  double legacy_peak_tens_time = 0; ///< [s]
  std::string reference_integrator; ///< e.g. "DP5(4)"
  double reference_rtol = 0, reference_atol = 0;
  double loose_rtol = 0, loose_atol = 0;  ///< the error-estimate run's tolerances
  double reference_output_interval = 0;   ///< [s]
  long reference_steps = 0;
  std::string reference_end;
  double reference_peak_tens = 0;       ///< [N]
  double reference_peak_tens_time = 0;  ///< [s]
};

/// The text report: header, reference accuracy, one line per quantity (max, RMS, time of
/// max, first time above threshold, verdict), the freeze windows, with `exact` the section
/// "Against the exact solution" (both formulations' errors, overall and per window), with
/// `attribution` what each divergence is (its cause on the verdict lines and the overall
/// verdict, "DIVERGE (tension: legacy step error)"), an overall verdict.
void WriteTextReport(std::ostream& out, const CompareContext& c, const Divergence& d,
                     const ExactErrors* exact = nullptr,
                     const Attribution* attribution = nullptr);

/// The same content as JSON (nlohmann-json, 2-space indent).
/// With `exact`, an "exact" object holding the same as the text section; with
/// `attribution`, an "attribution" object (per diverging quantity: cause, max, half-step max,
/// shrink, window).
void WriteJsonReport(std::ostream& out, const CompareContext& c, const Divergence& d,
                     const ExactErrors* exact = nullptr,
                     const Attribution* attribution = nullptr);

/// CSV of the differences at the compared rows: T, FROZEN, then one column per quantity in
/// the case's units, headed `<key>[<unit>]`; "nan" where a quantity does not apply. With
/// `exact`, then `exact_<series>[<unit>]` (ExactSeriesKey) and `exact_interpolated` (0/1).
void WriteDifferencesCsv(std::ostream& out, models::units::UnitSystem system, const Divergence& d,
                         const ExactErrors* exact = nullptr);

/// One verdict word per quantity: "agree", "DIVERGE" or "n/a".
std::string Verdict(const QuantityStats& s);

}  // namespace drogue::core::compare
