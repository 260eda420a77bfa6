#pragma once
/// @file
/// Time envelopes of chosen output columns over a sweep's samples: at every point of a
/// common time grid — the base case's output rows, T0 + k·DT1·DTP up to its TTT — the
/// minimum, maximum, P50 and P99 (type 7, statistics.h) of each column over the samples
/// that have a row there. A sample that ends early (altitude, a failure) contributes only
/// where it has rows; a sample whose rows fall off the grid (a dispersed DT1, DTP or TO)
/// contributes only at the rows that land on it. Each point carries its sample count.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/output/output_schema.h"

namespace drogue::core::sweep {

/// The columns enveloped by default: TENS, THEE and the forebody's body rates.
std::vector<std::size_t> DefaultEnvelopeColumns();

/// The common grid: t0, spacing and point count.
struct EnvelopeGrid {
  double t0 = 0;
  double interval = 0;  ///< [s] DT1·DTP of the base case
  std::size_t points = 0;
  /// The grid index of time t, or points when t is not on the grid.
  std::size_t IndexOf(double t) const;
};

/// The grid of a base case (its rows, as RunQuaternion and RunLegacy write them).
EnvelopeGrid GridOf(const models::Case& base);

/// One sample's values of the columns at the grid points (NaN where it has no row):
/// values[k · columns + j] is column j at point k.
class EnvelopeTrace {
 public:
  EnvelopeTrace() = default;
  EnvelopeTrace(const EnvelopeGrid& grid, const std::vector<std::size_t>& columns);
  /// A trace with the values another process recorded (a distributed sweep's chunk): empty,
  /// or grid.points · columns.size() values (InputError otherwise).
  EnvelopeTrace(const EnvelopeGrid& grid, const std::vector<std::size_t>& columns,
                std::vector<double> values);
  /// Takes one output row (SI, radians).
  void Observe(const output::OutputRow& row);
  /// Takes the columns' values at time t (one per column, SI): a row of another kind of run
  /// (a sequence's, sequence_envelopes.h). A later call at the same grid point replaces it.
  void ObserveValues(double t, const std::vector<double>& values);
  const std::vector<double>& values() const { return values_; }

 private:
  EnvelopeGrid grid_;
  std::vector<std::size_t> columns_;
  std::vector<double> values_;
};

/// The bands of one column at every grid point (SI).
struct EnvelopeBand {
  std::size_t column = 0;
  std::vector<double> min, p50, p99, max;
};

/// The envelopes of the traces (empty traces are skipped).
struct Envelopes {
  EnvelopeGrid grid;
  std::vector<std::size_t> count;  ///< samples with a value at each point
  std::vector<EnvelopeBand> bands;
};

/// Computes the bands from the samples' traces (each over the same grid and columns).
Envelopes CalcEnvelopes(const EnvelopeGrid& grid, const std::vector<std::size_t>& columns,
                        const std::vector<const EnvelopeTrace*>& traces);

/// An enveloped column as envelopes.csv names it, and its dimension.
struct EnvelopeColumnInfo {
  std::string name;
  models::units::Dimension dimension = models::units::Dimension::kNone;
};

/// envelopes.csv: T, n, then per column <NAME>_min, <NAME>_P50, <NAME>_P99, <NAME>_max in
/// the case's units (angles in degrees); empty where no sample has a value. `columns` names
/// each band (in e.bands' order).
void WriteEnvelopesCsv(std::ostream& out, const Envelopes& e,
                       const std::vector<EnvelopeColumnInfo>& columns, models::units::UnitSystem system);
/// As above for the output row's columns (bands' column: an OutputColumns() index).
void WriteEnvelopesCsv(std::ostream& out, const Envelopes& e, models::units::UnitSystem system);

}  // namespace drogue::core::sweep
