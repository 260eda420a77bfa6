#include "core/compare/compare_report.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

namespace units = drogue::core::models::units;

namespace drogue::core::compare {
namespace {

using units::Dimension;
using units::UnitSystem;

std::size_t Index(Quantity q) { return static_cast<std::size_t>(q); }

/// An SI difference in the unit the report prints for its quantity (deg, ft, lbf …).
double Display(std::size_t i, double si, UnitSystem system) {
  return units::FromSi(si, Quantities()[i].dimension, system);
}
std::string Unit(std::size_t i, UnitSystem system) {
  return std::string(units::UnitSymbol(Quantities()[i].dimension, system));
}

std::string Num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string Time(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", t);
  return buf;
}

/// The quantities reported around a freeze window (the state, as the issue lists it).
constexpr Quantity kWindowQuantities[] = {Quantity::kAttitude, Quantity::kBodyRates,
                                          Quantity::kPosition, Quantity::kVelocity};

/// The series of an exact-error report, with their row labels.
constexpr ExactSeries kExactSeries[] = {ExactSeries::kLegacyAttitude, ExactSeries::kLegacyRates,
                                        ExactSeries::kReferenceAttitude,
                                        ExactSeries::kReferenceRates};
const char* ExactLabel(ExactSeries s) {
  switch (s) {
    case ExactSeries::kLegacyAttitude: return "legacy     attitude";
    case ExactSeries::kLegacyRates: return "legacy     body_rates";
    case ExactSeries::kReferenceAttitude: return "quaternion attitude";
    case ExactSeries::kReferenceRates: return "quaternion body_rates";
  }
  return "";
}
std::size_t ExactIndex(ExactSeries s) { return static_cast<std::size_t>(ExactSeriesQuantity(s)); }

/// The section "Against the exact solution" of the text report.
void WriteExactText(std::ostream& out, UnitSystem u, const Divergence& d, const ExactErrors& e) {
  const std::size_t att = Index(Quantity::kAttitude), rate = Index(Quantity::kBodyRates);
  out << "\nAgainst the exact solution (" << e.path << ", "
      << (e.frame == ExactFrame::kNesc ? "NESC axes -> 1974 by T = diag(1, -1, -1)"
                                       : "1974 axes")
      << "):\n";
  out << "  rows: " << e.rows_at_samples << " at its samples, " << e.rows_interpolated
      << " between them ("
      << (e.interpolation == ExactInterpolation::kTorqueFree
              ? "torque-free propagation from the nearer sample with the case's inertia; "
                "two-sided disagreement"
              : "slerp / linear rates; h^2/8 bound")
      << " <= " << Num(Display(att, e.attitude_estimate, u), 3) << " " << Unit(att, u) << ", "
      << Num(Display(rate, e.rate_estimate, u), 3) << " " << Unit(rate, u) << "), "
      << e.rows_outside << " outside its span\n";
  out << "  error vs exact                     max        RMS      t_max\n";
  for (ExactSeries s : kExactSeries) {
    const std::size_t i = ExactIndex(s);
    const ExactStats& st = e.stats[static_cast<std::size_t>(s)];
    std::ostringstream name;
    name << ExactLabel(s) << " [" << Unit(i, u) << "]";
    out << "  " << std::left << std::setw(30) << name.str() << std::right << std::setw(10)
        << Num(Display(i, st.max, u)) << std::setw(11) << Num(Display(i, st.rms, u))
        << std::setw(11) << Time(st.t_max) << "\n";
  }
  for (std::size_t k = 0; k < e.windows.size() && k < d.windows.size(); ++k) {
    const WindowReport& w = d.windows[k];
    out << "  window " << k + 1 << " (entry T = " << Time(w.window.t_enter) << " s): error vs exact at T = "
        << Time(w.t_before) << " (before) -> T = " << Time(w.t_after) << " (exit), growth:\n";
    for (ExactSeries s : kExactSeries) {
      const std::size_t i = ExactIndex(s);
      const WindowErrors& we = e.windows[k][static_cast<std::size_t>(s)];
      out << "    " << std::left << std::setw(22) << ExactLabel(s) << std::right << std::setw(11)
          << Num(Display(i, we.at_entry, u)) << " -> " << std::setw(11)
          << Num(Display(i, we.at_exit, u)) << "  growth " << std::setw(11)
          << Num(Display(i, we.growth, u)) << " " << Unit(i, u) << "\n";
    }
  }
}

/// The section "Attribution of the divergences" of the text report.
void WriteAttributionText(std::ostream& out, UnitSystem u, const Attribution& a) {
  bool any = false;
  for (const std::optional<QuantityAttribution>& q : a.quantities) any = any || q.has_value();
  if (!any) return;
  out << "\nAttribution of the divergences (legacy rerun at DT1/2 = " << Num(a.legacy_dt1 / 2)
      << " s; step error when its max shrinks by >= " << Num(kStepErrorShrink)
      << ", a window's when it first exceeds inside one):\n";
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    if (!a.quantities[i]) continue;
    const QuantityAttribution& q = *a.quantities[i];
    out << "  " << std::left << std::setw(17) << Quantities()[i].key << std::right << " max "
        << Num(Display(i, q.max, u)) << " " << Unit(i, u);
    if (q.half_step_max) {
      out << ", at DT1/2 " << Num(Display(i, *q.half_step_max, u)) << " (x "
          << Num(*q.shrink, 3) << " smaller, observed order " << Num(std::log2(*q.shrink), 2)
          << ")";
    }
    if (q.window) {
      out << (q.follows_window ? ", first above threshold after window "
                               : ", first above threshold in window ")
          << *q.window + 1;
    }
    out << ": " << CauseName(q.cause);
    if (q.half_step_failed_at) {
      out << ": the half-step rerun failed at T = " << Num(*q.half_step_failed_at) << " s";
    }
    out << "\n";
  }
}

}  // namespace

std::string Verdict(const QuantityStats& s) {
  if (!s.applicable) return "n/a";
  return s.agrees() ? "agree" : "DIVERGE";
}

void WriteTextReport(std::ostream& out, const CompareContext& c, const Divergence& d,
                     const ExactErrors* exact, const Attribution* attribution) {
  const UnitSystem u = c.units;
  const double force = units::FromSi(1.0, Dimension::kForce, u);
  const std::string force_unit(units::UnitSymbol(Dimension::kForce, u));
  out << "drogue compare: " << c.title << "\n";
  out << "case " << c.case_path << ", T = 0 .. " << Time(c.t_end) << " s\n";
  out << "legacy:     1974 Euler angles, RK4, DT1 = " << Num(c.legacy_dt1) << " s; " << d.legacy_rows
      << " rows, ended at T = " << Time(c.legacy_t_end) << " s (" << c.legacy_end << ")\n";
  out << "reference:  quaternion " << c.reference_integrator << ", rtol = " << Num(c.reference_rtol)
      << ", atol = " << Num(c.reference_atol) << ", rows every "
      << Num(c.reference_output_interval) << " s; " << d.reference_rows << " rows, "
      << c.reference_steps << " steps (" << c.reference_end << ")\n";
  out << "compared:   " << d.t.size() << " rows at common times ("
      << d.legacy_rows - d.t.size() << " legacy rows past the reference end or off its grid skipped)\n\n";

  out << "Reference error (quaternion at rtol " << Num(c.reference_rtol) << " vs "
      << Num(c.loose_rtol) << " (x " << Num(d.reference_error ? d.reference_error->tolerance_ratio : 0)
      << "), and vs rows twice as dense (x 32/31); the larger is the estimate):\n";
  if (d.reference_error) {
    const auto est = d.reference_error->Estimate();
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
      if (!d.stats[i].applicable) continue;
      out << "  " << std::left << std::setw(17) << Quantities()[i].key << std::right
          << " loose-tight " << std::setw(10) << Num(Display(i, d.reference_error->loose_difference[i], u), 3)
          << "  grid " << std::setw(10) << Num(Display(i, d.reference_error->grid_difference[i], u), 3)
          << "  estimated " << std::setw(10) << Num(Display(i, est[i], u), 3) << " " << Unit(i, u)
          << "\n";
    }
  }
  out << "  -> reference error "
      << (d.reference_adequate() ? "is below 1% of every threshold and reported difference: OK"
                                 : "is NOT well below the differences reported: tighten --rtol")
      << "\n\n";

  out << "Divergence (legacy - reference)        max        RMS      t_max   threshold  first > thr  verdict\n";
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    const QuantityStats& s = d.stats[i];
    const Quantity q = static_cast<Quantity>(i);
    std::ostringstream name;
    name << Quantities()[i].key << " [" << Unit(i, u) << "]";
    out << "  " << std::left << std::setw(30) << name.str() << std::right;
    if (!s.applicable) {
      out << std::setw(10) << "-" << std::setw(11) << "-" << std::setw(11) << "-" << std::setw(12)
          << "-" << std::setw(13) << "-" << "  n/a (not in both runs)\n";
      continue;
    }
    std::string thr = Num(Display(i, s.threshold, u), 3);
    if (Quantities()[i].relative) {
      thr = Num(ThresholdForDisplay(q, s.threshold / s.scale, u), 3) + "%pk";
    }
    out << std::setw(10) << Num(Display(i, s.max, u), 4) << std::setw(11)
        << Num(Display(i, s.rms, u), 4) << std::setw(11) << Time(s.t_max) << std::setw(12) << thr
        << std::setw(13) << (s.t_exceed ? Time(*s.t_exceed) : std::string("never")) << "  "
        << Verdict(s) << "\n";
  }
  out << "\nFreeze windows of the legacy run (1 - |sin THEE| < EPSI): " << d.windows.size() << "\n";
  int k = 0;
  for (const WindowReport& w : d.windows) {
    ++k;
    out << "  window " << k << ": entry T = " << Time(w.window.t_enter) << " s, exit T = "
        << Time(w.window.t_exit) << " s (SUBR evaluations, " << w.window.frozen_evaluations
        << " held)\n";
    out << "    FROZEN column: ";
    if (w.row_enter) {
      out << "first frozen row T = " << Time(*w.row_enter) << " s, first row after T = "
          << (w.row_exit ? Time(*w.row_exit) : std::string("(run end)")) << " s\n";
    } else {
      out << "no output row inside the window\n";
    }
    out << "    true duration " << Num(w.window.true_exit - w.window.true_enter) << " s ("
        << Time(w.window.true_enter) << " .. " << Time(w.window.true_exit) << "), TNINY counted "
        << Num(w.window.tniny) << " s\n";
    out << "    error at T = " << Time(w.t_before) << " (before) -> T = " << Time(w.t_after)
        << " (exit), growth:\n";
    for (Quantity q : kWindowQuantities) {
      const std::size_t i = Index(q);
      const WindowErrors& e = w.errors[i];
      out << "      " << std::left << std::setw(11) << Quantities()[i].key << std::right
          << std::setw(11) << Num(Display(i, e.at_entry, u)) << " -> " << std::setw(11)
          << Num(Display(i, e.at_exit, u)) << "  growth " << std::setw(11)
          << Num(Display(i, e.growth, u)) << " " << Unit(i, u) << "\n";
    }
    out << "      peak TENS over the window: legacy " << Num(w.peak_tens_legacy * force, 6)
        << ", reference " << Num(w.peak_tens_reference * force, 6) << " " << force_unit
        << " (difference " << Num((w.peak_tens_legacy - w.peak_tens_reference) * force) << ")\n";
  }
  for (const auto& [a, b] : d.unmatched_frozen_spans) {
    out << "  WARNING: FROZEN rows T = " << Time(a) << " .. " << Time(b)
        << " s belong to no window of the run summary\n";
  }
  if (exact != nullptr) WriteExactText(out, u, d, *exact);
  if (attribution != nullptr) WriteAttributionText(out, u, *attribution);
  out << "\nlegacy TNINY " << Num(c.legacy_tniny) << " s (true time frozen "
      << Num(c.legacy_true_frozen) << " s); peak TENS legacy " << Num(c.legacy_peak_tens * force, 6)
      << " " << force_unit << " at T = " << Time(c.legacy_peak_tens_time) << ", reference "
      << Num(c.reference_peak_tens * force, 6) << " at T = " << Time(c.reference_peak_tens_time)
      << "\n\nVerdicts:\n";
  std::string diverging;
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    const QuantityStats& s = d.stats[i];
    out << "  " << std::left << std::setw(17) << Quantities()[i].key << std::right << " "
        << Verdict(s);
    if (s.applicable && !s.agrees()) {
      out << " (max " << Num(Display(i, s.max, u)) << " " << Unit(i, u) << " at T = "
          << Time(s.t_max) << ", first above threshold at T = " << Time(*s.t_exceed) << ")";
      diverging += (diverging.empty() ? "" : ", ") + std::string(Quantities()[i].key);
      if (attribution != nullptr && attribution->quantities[i]) {
        const std::string cause(CauseName(attribution->quantities[i]->cause));
        out << ": " << cause;
        diverging += ": " + cause;
      }
    }
    out << "\n";
  }
  out << "OVERALL: "
      << (d.agrees() ? "AGREE (every quantity within its threshold)"
                     : "DIVERGE (" + diverging + ")")
      << (d.windows.empty() ? "; no freeze window" : "; " + std::to_string(d.windows.size()) +
                                                         " freeze window(s)")
      << (d.reference_adequate() ? "" : "; WARNING: reference not tight enough") << "\n";
}

void WriteJsonReport(std::ostream& out, const CompareContext& c, const Divergence& d,
                     const ExactErrors* exact, const Attribution* attribution) {
  using nlohmann::json;
  const UnitSystem u = c.units;
  json j;
  j["case"] = {{"title", c.title}, {"path", c.case_path},
               {"units", u == UnitSystem::kMetric ? "metric" : "english"}, {"t_end_s", c.t_end}};
  j["legacy"] = {{"dt1_s", c.legacy_dt1},         {"rows", d.legacy_rows},
                 {"t_end_s", c.legacy_t_end},     {"end", c.legacy_end},
                 {"tniny_s", c.legacy_tniny},     {"true_frozen_s", c.legacy_true_frozen},
                 {"peak_tens_N", c.legacy_peak_tens}, {"peak_tens_time_s", c.legacy_peak_tens_time}};
  j["reference"] = {{"integrator", c.reference_integrator},
                    {"rtol", c.reference_rtol},
                    {"atol", c.reference_atol},
                    {"loose_rtol", c.loose_rtol},
                    {"loose_atol", c.loose_atol},
                    {"output_interval_s", c.reference_output_interval},
                    {"rows", d.reference_rows},
                    {"steps", c.reference_steps},
                    {"end", c.reference_end},
                    {"peak_tens_N", c.reference_peak_tens},
                    {"peak_tens_time_s", c.reference_peak_tens_time},
                    {"adequate", d.reference_adequate()}};
  j["compared_rows"] = d.t.size();
  json quantities = json::array();
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    const QuantityStats& s = d.stats[i];
    json q = {{"key", Quantities()[i].key},
              {"description", Quantities()[i].description},
              {"unit", Unit(i, u)},
              {"applicable", s.applicable},
              {"verdict", Verdict(s)}};
    if (s.applicable) {
      q["max"] = Display(i, s.max, u);
      q["rms"] = Display(i, s.rms, u);
      q["t_max_s"] = s.t_max;
      q["threshold"] = Display(i, s.threshold, u);
      if (Quantities()[i].relative) {
        q["threshold_fraction_of_peak"] = s.threshold / s.scale;
        q["reference_peak"] = Display(i, s.scale, u);
      }
      q["t_exceed_s"] = s.t_exceed ? json(*s.t_exceed) : json(nullptr);
      q["max_SI"] = s.max;
      q["rms_SI"] = s.rms;
      q["threshold_SI"] = s.threshold;
      if (d.reference_error) {
        q["reference_error_estimate"] = Display(i, d.reference_error->Estimate()[i], u);
        q["reference_loose_difference"] = Display(i, d.reference_error->loose_difference[i], u);
        q["reference_grid_difference"] = Display(i, d.reference_error->grid_difference[i], u);
      }
    }
    quantities.push_back(q);
  }
  j["quantities"] = quantities;
  json windows = json::array();
  for (const WindowReport& w : d.windows) {
    json jw = {{"t_enter_s", w.window.t_enter},
               {"t_exit_s", w.window.t_exit},
               {"true_enter_s", w.window.true_enter},
               {"true_exit_s", w.window.true_exit},
               {"true_duration_s", w.window.true_exit - w.window.true_enter},
               {"tniny_s", w.window.tniny},
               {"frozen_evaluations", w.window.frozen_evaluations},
               {"frozen_row_enter_s", w.row_enter ? json(*w.row_enter) : json(nullptr)},
               {"frozen_row_exit_s", w.row_exit ? json(*w.row_exit) : json(nullptr)},
               {"t_before_s", w.t_before},
               {"t_after_s", w.t_after},
               {"peak_tens_legacy", units::FromSi(w.peak_tens_legacy, Dimension::kForce, u)},
               {"peak_tens_reference", units::FromSi(w.peak_tens_reference, Dimension::kForce, u)}};
    json errors;
    for (Quantity q : kWindowQuantities) {
      const std::size_t i = Index(q);
      const WindowErrors& e = w.errors[i];
      errors[std::string(Quantities()[i].key)] = {{"unit", Unit(i, u)},
                                                  {"at_entry", Display(i, e.at_entry, u)},
                                                  {"at_exit", Display(i, e.at_exit, u)},
                                                  {"growth", Display(i, e.growth, u)}};
    }
    jw["errors"] = errors;
    windows.push_back(jw);
  }
  j["freeze_windows"] = windows;
  json unmatched = json::array();
  for (const auto& [a, b] : d.unmatched_frozen_spans) unmatched.push_back({a, b});
  j["unmatched_frozen_spans_s"] = unmatched;
  if (exact != nullptr) {
    const ExactErrors& e = *exact;
    json je = {{"path", e.path},
               {"frame", ExactFrameName(e.frame)},
               {"interpolation", ExactInterpolationName(e.interpolation)},
               {"rows_at_samples", e.rows_at_samples},
               {"rows_interpolated", e.rows_interpolated},
               {"rows_outside", e.rows_outside},
               {"interpolation_attitude_estimate", Display(Index(Quantity::kAttitude), e.attitude_estimate, u)},
               {"interpolation_body_rates_estimate", Display(Index(Quantity::kBodyRates), e.rate_estimate, u)}};
    json stats, ew = json::array();
    for (ExactSeries s : kExactSeries) {
      const std::size_t i = ExactIndex(s);
      const ExactStats& st = e.stats[static_cast<std::size_t>(s)];
      stats[std::string(ExactSeriesKey(s))] = {{"unit", Unit(i, u)},
                                               {"max", Display(i, st.max, u)},
                                               {"rms", Display(i, st.rms, u)},
                                               {"t_max_s", st.t_max},
                                               {"max_SI", st.max}};
    }
    for (std::size_t k = 0; k < e.windows.size(); ++k) {
      json jw;
      if (k < d.windows.size()) {
        jw["t_before_s"] = d.windows[k].t_before;
        jw["t_after_s"] = d.windows[k].t_after;
      }
      for (ExactSeries s : kExactSeries) {
        const std::size_t i = ExactIndex(s);
        const WindowErrors& we = e.windows[k][static_cast<std::size_t>(s)];
        jw[std::string(ExactSeriesKey(s))] = {{"unit", Unit(i, u)},
                                              {"at_entry", Display(i, we.at_entry, u)},
                                              {"at_exit", Display(i, we.at_exit, u)},
                                              {"growth", Display(i, we.growth, u)}};
      }
      ew.push_back(jw);
    }
    je["errors"] = stats;
    je["windows"] = ew;
    j["exact"] = je;
  }
  if (attribution != nullptr) {
    json ja = json::object();
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
      if (!attribution->quantities[i]) continue;
      const QuantityAttribution& q = *attribution->quantities[i];
      ja[std::string(Quantities()[i].key)] = {
          {"cause", CauseKey(q.cause)},
          {"unit", Unit(i, u)},
          {"max", Display(i, q.max, u)},
          {"half_step_max", q.half_step_max ? json(Display(i, *q.half_step_max, u)) : json(nullptr)},
          {"shrink", q.shrink && std::isfinite(*q.shrink) ? json(*q.shrink) : json(nullptr)},
          {"window", q.window ? json(*q.window + 1) : json(nullptr)},
          {"follows_window", q.follows_window},
          {"half_step_failed_at_s",
           q.half_step_failed_at ? json(*q.half_step_failed_at) : json(nullptr)}};
    }
    j["attribution"] = {{"legacy_dt1_s", attribution->legacy_dt1},
                        {"half_step_dt1_s", attribution->legacy_dt1 / 2},
                        {"step_error_shrink", kStepErrorShrink},
                        {"quantities", ja}};
  }
  j["verdict"] = d.agrees() ? "agree" : "diverge";
  // replace: a case or reference path that is not UTF-8 is written with U+FFFD, not a
  // json type_error (exit 1).
  out << j.dump(2, ' ', false, json::error_handler_t::replace) << "\n";
}

void WriteDifferencesCsv(std::ostream& out, UnitSystem system, const Divergence& d,
                         const ExactErrors* exact) {
  out << "T[s],FROZEN";
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    out << ',' << Quantities()[i].key << '[' << Unit(i, system) << ']';
  }
  if (exact != nullptr) {
    for (ExactSeries s : kExactSeries) {
      out << ",exact_" << ExactSeriesKey(s) << '[' << Unit(ExactIndex(s), system) << ']';
    }
    out << ",exact_interpolated";
  }
  out << '\n' << std::setprecision(10);
  for (std::size_t k = 0; k < d.t.size(); ++k) {
    out << d.t[k] << ',' << (d.frozen[k] ? 1 : 0);
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
      out << ',';
      const double v = d.stats[i].applicable ? d.d[i][k] : std::nan("");
      if (std::isfinite(v)) {
        out << Display(i, v, system);
      } else {
        out << "nan";
      }
    }
    if (exact != nullptr) {
      for (ExactSeries s : kExactSeries) {
        const double v = exact->series[static_cast<std::size_t>(s)][k];
        out << ',';
        if (std::isfinite(v)) {
          out << Display(ExactIndex(s), v, system);
        } else {
          out << "nan";
        }
      }
      out << ',' << (exact->interpolated[k] ? 1 : 0);
    }
    out << '\n';
  }
}

}  // namespace drogue::core::compare
