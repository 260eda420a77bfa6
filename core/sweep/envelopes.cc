#include "core/sweep/envelopes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/io/case_fields.h"
#include "core/models/error.h"
#include "core/models/work_limits.h"
#include "core/quaternion/quaternion_model.h"
#include "core/sweep/statistics.h"

using drogue::core::models::Case;
using drogue::core::models::CheckWorkCount;
using drogue::core::models::FormatCount;
using drogue::core::models::InputError;
using drogue::core::output::OutputColumns;
using drogue::core::models::OutputIntervalCount;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::RunStep;
namespace col = drogue::core::output::col;
using drogue::core::models::kDefaultMaxRows;
using drogue::core::models::kGridSlack;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A row is on grid point k when within this fraction of the spacing of it: far above the
/// rounding of t accumulated over a run (~1e-13 s), far below the spacing.
constexpr double kOnGridFraction = 1e-6;

}  // namespace

std::vector<std::size_t> DefaultEnvelopeColumns() {
  return {col::TENS, col::THEE, col::OMXBE, col::OMYBE, col::OMZBE};
}

std::size_t EnvelopeGrid::IndexOf(double t) const {
  const double k = std::round((t - t0) / interval);
  if (!(k >= 0) || k >= static_cast<double>(points)) return points;
  if (std::abs(t - (t0 + k * interval)) > kOnGridFraction * interval) return points;
  return static_cast<std::size_t>(k);
}

EnvelopeGrid GridOf(const Case& base) {
  EnvelopeGrid g;
  g.t0 = base.control.t0;
  g.interval = RunStep(base) * std::max(1.0, std::round(base.control.dtp));  // OPDT's DT1 too
  // The runs' own row count (OutputIntervalCount), checked before it sizes every sample's trace.
  const double n = OutputIntervalCount(g.t0, base.control.ttt, g.interval);
  CheckWorkCount(n + 1, kDefaultMaxRows, "envelope grid points",
                 "TTT = " + FormatCount(base.control.ttt) + " s, T0 = " + FormatCount(g.t0) +
                     " s, DT1·DTP = " + FormatCount(g.interval) + " s",
                 "--no-envelopes");
  const bool before_t0 = (base.control.ttt - g.t0) / g.interval + kGridSlack < 0;  // no point
  g.points = before_t0 ? 0 : static_cast<std::size_t>(n) + 1;
  return g;
}

EnvelopeTrace::EnvelopeTrace(const EnvelopeGrid& grid, const std::vector<std::size_t>& columns)
    : grid_(grid), columns_(columns), values_(grid.points * columns.size(), kNaN) {}

EnvelopeTrace::EnvelopeTrace(const EnvelopeGrid& grid, const std::vector<std::size_t>& columns,
                             std::vector<double> values)
    : grid_(grid), columns_(columns), values_(std::move(values)) {
  if (!values_.empty() && values_.size() != grid.points * columns.size()) {
    throw InputError("envelope trace of " + std::to_string(values_.size()) + " values: expected " +
                     std::to_string(grid.points * columns.size()) + " (" +
                     std::to_string(grid.points) + " points x " + std::to_string(columns.size()) +
                     " columns)");
  }
}

void EnvelopeTrace::Observe(const OutputRow& row) {
  const std::size_t k = grid_.IndexOf(row[col::T]);
  if (k == grid_.points) return;
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    values_[k * columns_.size() + j] = row[columns_[j]];
  }
}

void EnvelopeTrace::ObserveValues(double t, const std::vector<double>& values) {
  const std::size_t k = grid_.IndexOf(t);
  if (k == grid_.points) return;
  for (std::size_t j = 0; j < columns_.size() && j < values.size(); ++j) {
    values_[k * columns_.size() + j] = values[j];
  }
}

Envelopes CalcEnvelopes(const EnvelopeGrid& grid, const std::vector<std::size_t>& columns,
                        const std::vector<const EnvelopeTrace*>& traces) {
  Envelopes e;
  e.grid = grid;
  e.count.assign(grid.points, 0);
  const std::size_t nc = columns.size();
  for (std::size_t j = 0; j < nc; ++j) {
    EnvelopeBand b;
    b.column = columns[j];
    b.min.assign(grid.points, kNaN);
    b.p50 = b.p99 = b.max = b.min;
    e.bands.push_back(std::move(b));
  }
  std::vector<double> at;
  at.reserve(traces.size());
  for (std::size_t k = 0; k < grid.points; ++k) {
    for (std::size_t j = 0; j < nc; ++j) {
      at.clear();
      for (const EnvelopeTrace* t : traces) {
        if (t->values().empty()) continue;
        const double v = t->values()[k * nc + j];
        if (std::isfinite(v)) at.push_back(v);
      }
      if (j == 0) e.count[k] = at.size();
      if (at.empty()) continue;
      std::sort(at.begin(), at.end());
      EnvelopeBand& b = e.bands[j];
      b.min[k] = at.front();
      b.max[k] = at.back();
      b.p50[k] = Percentile(at, 0.50);
      b.p99[k] = Percentile(at, 0.99);
    }
  }
  return e;
}

void WriteEnvelopesCsv(std::ostream& out, const Envelopes& e,
                       const std::vector<EnvelopeColumnInfo>& columns, units::UnitSystem system) {
  if (columns.size() != e.bands.size()) {
    throw InputError("envelopes: " + std::to_string(columns.size()) + " column names for " +
                     std::to_string(e.bands.size()) + " bands");
  }
  out << "T,n";
  for (const EnvelopeColumnInfo& c : columns) {
    for (const char* s : {"_min", "_P50", "_P99", "_max"}) out << ',' << c.name << s;
  }
  out << '\n';
  const auto number = [](double v) { return std::isfinite(v) ? io::FormatNumber(v) : std::string(); };
  for (std::size_t k = 0; k < e.grid.points; ++k) {
    out << io::FormatNumber(e.grid.t0 + static_cast<double>(k) * e.grid.interval) << ','
        << e.count[k];
    for (std::size_t j = 0; j < e.bands.size(); ++j) {
      const EnvelopeBand& b = e.bands[j];
      for (const std::vector<double>* v : {&b.min, &b.p50, &b.p99, &b.max}) {
        out << ',' << number(units::FromSi((*v)[k], columns[j].dimension, system));
      }
    }
    out << '\n';
  }
}

void WriteEnvelopesCsv(std::ostream& out, const Envelopes& e, units::UnitSystem system) {
  std::vector<EnvelopeColumnInfo> columns;
  for (const EnvelopeBand& b : e.bands) {
    columns.push_back({std::string(OutputColumns()[b.column].name), OutputColumns()[b.column].dimension});
  }
  WriteEnvelopesCsv(out, e, columns, system);
}

}  // namespace drogue::core::sweep
