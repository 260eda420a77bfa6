#pragma once
/// @file
/// Bounds on the work of a run, checked against counts derived from the case before the run
/// starts (docs/reliability.md, "Limits"). The counts are computed in double and compared
/// before any conversion to an integer, so a case such as TTT = 1e300 or DT1 = 1e-300 is
/// refused with a message instead of overflowing a `long` (undefined behaviour).

#include <string>

namespace drogue::core::models {

/// Default bound on the integration steps of one run: 10⁸ steps take 3–8 minutes at the
/// measured 1.7–4.2 µs per step (docs/performance.md), far beyond every case in data/
/// (≤ 10⁵ steps) and still short enough that a mistyped TTT or DT1 fails at once.
inline constexpr double kDefaultMaxSteps = 1e8;

/// Default bound on the output rows of one run: 10⁷ rows are ~15 GB of CSV and, held by
/// `drogue compare`, ~10 GB of memory (~130 columns of 8 bytes), the most that is plausible on
/// one machine; every case in data/ writes ≤ 10⁵.
inline constexpr double kDefaultMaxRows = 1e7;

/// Default bound on the state-steps (integration steps × state size) of one sequence run, whose
/// step costs in proportion to its state (bodies, beads): 10⁹ take 3–10 minutes at the
/// measured 0.16–0.6 µs per state-step (risers of 200 and 1000 beads, docs/reliability.md),
/// far beyond data/sequences (≤ 3·10⁷), like kDefaultMaxSteps for the pair.
inline constexpr double kDefaultMaxWork = 1e9;

/// The largest limit honoured (`--max-steps`, `--max-rows` and `--max-work` refuse more): a `long` counts
/// it exactly, and 10¹⁵ steps would take decades.
inline constexpr double kMaxWorkLimit = 1e15;

/// How much work one run may do (`--max-steps`, `--max-rows`, `--max-work` raise them).
struct WorkLimits {
  double max_steps = kDefaultMaxSteps;  ///< [-] integration steps (accepted and rejected)
  double max_rows = kDefaultMaxRows;    ///< [-] output rows
  /// [-] steps × state size of a sequence run (its state grows with bodies and beads)
  double max_work = kDefaultMaxWork;
};

/// Relative slack of an output grid's last point: TTT written as a decimal multiple of the
/// interval (e.g. 0.5 = 50 × 0.01 with rounding) still gets its row.
inline constexpr double kGridSlack = 1e-9;

/// The number of whole output intervals from t0 to t_end, floor((t_end − t0)/interval +
/// kGridSlack), in double: 0 when t_end < t0, +inf or huge for extreme inputs (never
/// converted here). `interval` > 0.
double OutputIntervalCount(double t0, double t_end, double interval);

/// Throws InputError unless 0 ≤ count ≤ min(limit, kMaxWorkLimit) (NaN and inf included), naming what is
/// counted, the inputs it derives from, the limit and the option that raises it, e.g.
/// "the run needs 5e+302 output rows (TTT = 1e+300 s, T0 = 0 s, DT1·DTP = 0.01 s), more than
/// the limit of 1e+07: raise it with --max-rows".
void CheckWorkCount(double count, double limit, const std::string& what,
                    const std::string& inputs, const std::string& option);

/// A number for a message, with the shortest round-trip-ish form ("0.01", "1e+300").
std::string FormatCount(double value);

}  // namespace drogue::core::models
