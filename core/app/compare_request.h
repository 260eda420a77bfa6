#pragma once
/// @file
/// `drogue compare` / drogue.compare, once: the comparison's options as both front ends take
/// them, their checks (messages naming the option in the front end's spelling, OptionStyle)
/// and their translation into compare::ComparisonSettings; the overrides of the compared
/// case (its end time and freeze window).

#include <optional>
#include <string>
#include <vector>

#include "core/app/option_checks.h"
#include "core/compare/comparison.h"
#include "core/models/case.h"
#include "core/models/work_limits.h"

namespace drogue::core::app {

/// The options of one comparison (defaults: `drogue compare`'s).
struct CompareRequest {
  double rtol = 1e-10;          ///< reference DP5(4) relative tolerance
  double atol = 1e-10;          ///< reference DP5(4) absolute tolerance (SI state)
  double error_factor = 100.0;  ///< the error-estimate rerun is this much looser
  bool double_trig = false;     ///< legacy trigonometry in double precision
  std::optional<double> dt1;    ///< [s] legacy step override
  std::vector<std::string> thresholds;  ///< KEY=VALUE (report units)
  models::WorkLimits limits;            ///< each run's
  std::string euler = "continuous";  ///< the reference rows' Euler angles
  /// The reference's damping law: listing (like for like with legacy_euler) or roll-invariant.
  std::string decelerator_damping = "listing";
  std::optional<double> t_end;  ///< [s] compare up to here instead of TTT
  std::optional<double> epsi;   ///< [-] the legacy freeze window instead of the case's
};

/// `c` with request.t_end (after TO) and request.epsi (in (0, 1)) applied; InputError naming
/// the option and the value otherwise.
void ApplyCompareOverrides(const CompareRequest& request, models::Case* c, OptionStyle style);

/// The settings of the comparison of `c` (its units read the thresholds). Throws InputError
/// naming the first option out of its range or choices, or a bad threshold.
compare::ComparisonSettings ComparisonSettingsOf(const CompareRequest& request, const models::Case& c,
                                                 OptionStyle style);

}  // namespace drogue::core::app
