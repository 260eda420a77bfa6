#include "core/sweep/sequence_envelopes.h"

#include <cmath>
#include <limits>

#include "core/models/work_limits.h"
#include "core/multibody/state_layout.h"

using drogue::core::models::CheckWorkCount;
using drogue::core::models::FormatCount;
using drogue::core::models::OutputIntervalCount;
using drogue::core::models::kDefaultMaxRows;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kPeakPrefix = "peak_tension.";

/// The state index of a node's c.g. altitude (state_layout.h: position first).
constexpr int kAltitudeState = 2;

}  // namespace

SequenceEnvelopeSet::SequenceEnvelopeSet(const SequenceMetricSet& metrics) : metrics_(metrics) {
  // The altitude first: envelopes.h counts a point's samples by the first column, and the
  // first body exists at every row of a run (until an event removes it), a link need not.
  if (!metrics.altitude_node().empty()) {
    columns_.push_back({metrics.altitude_node() + ".z", units::Dimension::kLength});
  }
  const std::string prefix(kPeakPrefix);
  const std::vector<SequenceMetricInfo>& m = metrics.metrics();
  for (std::size_t i = 0; i < m.size(); ++i) {
    // A link's overall peak (not its per-phase peaks, "peak_tension.LINK@PHASE").
    if (m[i].name.compare(0, prefix.size(), prefix) != 0 || m[i].name.find('@') != std::string::npos) continue;
    columns_.push_back({m[i].name.substr(prefix.size()) + ".T", units::Dimension::kForce});
    link_metric_.push_back(static_cast<int>(i));
  }
}

std::vector<std::size_t> SequenceEnvelopeSet::ColumnIds() const {
  std::vector<std::size_t> ids(columns_.size());
  for (std::size_t j = 0; j < ids.size(); ++j) ids[j] = j;
  return ids;
}

std::vector<double> SequenceEnvelopeSet::ValuesOf(const sequence::SequenceRow& row) const {
  std::vector<double> values(columns_.size(), kNaN);
  const mb::Model& model = row.system->model();
  const std::size_t first_link = columns_.size() - link_metric_.size();  // after the altitude
  if (first_link == 1) {
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
      if (model.nodes[n].name != metrics_.altitude_node()) continue;
      values[0] = (*row.x)[row.system->layout().offset(static_cast<int>(n)) + kAltitudeState];
      break;
    }
  }
  for (std::size_t i = 0; i < row.links.size() && i < model.links.size(); ++i) {
    const int m = metrics_.LinkMetric(model.links[i].name);
    for (std::size_t j = 0; j < link_metric_.size(); ++j) {
      if (link_metric_[j] != m) continue;
      const double tension = row.links[i].tension_N;
      double& v = values[first_link + j];
      // A riser's segments: the largest at this row.
      if (std::isnan(v) || tension > v) v = tension;
    }
  }
  return values;
}

EnvelopeGrid SequenceGridOf(const sequence::SequenceCase& base) {
  EnvelopeGrid g;
  g.t0 = base.t0_s;
  g.interval = base.output_interval_s;
  const double n = OutputIntervalCount(g.t0, base.t_end_s, g.interval);
  CheckWorkCount(n + 1, kDefaultMaxRows, "envelope grid points",
                 "t_end = " + FormatCount(base.t_end_s) + " s, t0 = " + FormatCount(g.t0) +
                     " s, output_interval = " + FormatCount(g.interval) + " s",
                 "--no-envelopes");
  g.points = base.t_end_s < g.t0 ? 0 : static_cast<std::size_t>(n) + 1;
  return g;
}

}  // namespace drogue::core::sweep
