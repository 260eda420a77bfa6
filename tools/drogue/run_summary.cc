#include "tools/drogue/run_summary.h"

#include <iomanip>

#include "core/models/units.h"

namespace drogue::tools {

void PrintRunSummary(std::ostream& out, const core::models::Case& c,
                     const legacy_euler::RunSummary& s) {
  using core::models::units::Dimension;
  const auto force = core::models::units::UnitSymbol(Dimension::kForce, c.units);
  const double tens = core::models::units::FromSi(s.peak_tens, Dimension::kForce, c.units);
  const char* reason = s.reason == legacy_euler::EndReason::kTime       ? "time T > TTT"
                       : s.reason == legacy_euler::EndReason::kAltitude ? "altitude Z < HHH"
                                                                        : "error";
  out << "case: " << c.title << '\n'
      << "end: " << reason << " at T = " << s.t_end << " s after " << s.steps
      << " steps, " << s.rows << " output rows (DT1 = " << s.dt1 << " s)\n";
  if (!s.error.empty()) out << "error: " << s.error << '\n';
  out << "peak TENS: " << std::fixed << std::setprecision(0) << tens << ' ' << force
      << " at T = " << std::setprecision(4) << s.peak_tens_time << " s\n"
      << std::defaultfloat << "TNINY (as the listing counts it): " << s.tniny
      << " s; true time in the freeze window: " << s.true_frozen_time << " s; frozen steps: "
      << s.frozen_steps << '\n';
  for (const auto& w : s.windows) {
    out << "  freeze window: SUBR " << w.t_enter << " .. " << w.t_exit << " s, true "
        << w.true_enter << " .. " << w.true_exit << " s, TNINY += " << w.tniny << " s\n";
  }
  if (s.clamping.empty()) {
    out << "table-edge clamping: none\n";
  } else {
    for (const auto& line : s.clamping) out << "table-edge clamping: " << line << '\n';
  }
}

void PrintQuaternionRunSummary(std::ostream& out, const core::models::Case& c,
                               const core::quaternion::RunSummary& s) {
  using core::models::units::Dimension;
  const auto force = core::models::units::UnitSymbol(Dimension::kForce, c.units);
  const double tens = core::models::units::FromSi(s.peak_tens, Dimension::kForce, c.units);
  const char* reason = s.reason == core::quaternion::EndReason::kTime       ? "time T = TTT"
                       : s.reason == core::quaternion::EndReason::kAltitude ? "altitude Z < HHH"
                                                                          : "error";
  out << "case: " << c.title << '\n'
      << "model: quaternion, " << s.integrator;
  if (s.dt > 0) out << " (h = " << s.dt << " s)";
  out << "\nend: " << reason << " at T = " << s.t_end << " s after " << s.steps
      << " steps (" << s.rejected_steps << " rejected, " << s.rhs_evaluations
      << " evaluations), " << s.rows << " output rows every " << s.output_interval << " s\n";
  if (!s.error.empty()) out << "error: " << s.error << '\n';
  out << "peak TENS (at output rows): " << std::fixed << std::setprecision(0) << tens << ' '
      << force << " at T = " << std::setprecision(4) << s.peak_tens_time << " s\n"
      << std::defaultfloat;
  if (s.clamping.empty()) {
    out << "table-edge clamping: none\n";
  } else {
    for (const auto& line : s.clamping) out << "table-edge clamping: " << line << '\n';
  }
}

}  // namespace drogue::tools
