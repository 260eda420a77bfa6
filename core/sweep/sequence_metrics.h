#pragma once
/// @file
/// Per-sample metrics of a recovery-sequence run (issue 14), accumulated from the rows of
/// RunSequence as they stream (no row is kept). The metrics are named from the base case,
/// so every sample has the same list whatever fired in it. Values are SI.
///
/// Definitions (rows: RunSequence's — the output grid, the two rows at each event, the end):
/// - peak_tension.LINK, t_peak_tension.LINK: for every link of the case (the initial ones
///   and those events add, in the case's order) and every riser (the largest over its
///   segments "RISER/seg<j>", or the massless link of a riser without beads), the largest
///   tension found on the integration (SequenceResult::peaks: every step, refined on the
///   dense output, not the output rows) and its time; NaN when the link never existed (an
///   event that adds it did not fire);
/// - peak_tension.LINK@PHASE, t_peak_tension.LINK@PHASE: the same link's (riser's) peak
///   within one phase and its time, PHASE "start"
///   or the event that began it (a phase begun by events fired at one instant counts for
///   each), for every phase in which the base case, its events applied in listed order, has
///   the link; NaN when that phase did not occur or the link was not in it in the sample (a
///   reefing cutter's phase NODE.cutterK counts for the events' phase it split);
/// - peak_aero.BODY, t_peak_aero.BODY, peak_body_load.BODY, t_peak_body_load.BODY: every
///   body's (riser beads excepted) peak |aerodynamic force| and |body load| (every external
///   load but its weight) on the integration (SequencePeaks) and their times;
/// - t_event.EVENT: every event's located time (SequenceResult::events), NaN when it did not
///   fire;
/// - t_end: the run's last time; Z_end: the altitude of the first initial body's c.g. at
///   the last row (NaN when an event removed it).

#include <map>
#include <string>
#include <vector>

#include "core/models/units.h"
#include "core/sequence/sequence_case.h"
#include "core/sequence/sequence_runner.h"

namespace drogue::core::sweep {

/// A sequence metric's name and dimension.
struct SequenceMetricInfo {
  std::string name;  ///< "peak_tension.riser", "t_event.drogue_release", "t_end"
  models::units::Dimension dimension;
};

/// The metrics of a sequence sweep, named from its base case.
class SequenceMetricSet {
 public:
  SequenceMetricSet() = default;
  explicit SequenceMetricSet(const sequence::SequenceCase& base);
  /// In report order: per link peak and time, per event time, t_end, Z_end.
  const std::vector<SequenceMetricInfo>& metrics() const { return metrics_; }
  /// The link metric a row's link (by its name in the phase's model) belongs to: the index
  /// of its peak_tension metric, or −1 for a link the base does not name.
  int LinkMetric(const std::string& link_name) const;
  /// The index of peak_tension.OWNER@PHASE for a link of owner OWNER (as LinkMetric) in
  /// the phase begun by `phase` ("start" or an event), or −1.
  int LinkPhaseMetric(const std::string& link_name, const std::string& phase) const;
  /// The index of peak_aero.BODY (peak_body_load.BODY is 2 after it), or −1.
  int BodyMetric(const std::string& body) const;
  /// The index of t_event.EVENT, or −1.
  int EventMetric(const std::string& event) const;
  int end_time_metric() const { return end_time_; }
  int end_altitude_metric() const { return end_altitude_; }
  /// The body whose altitude Z_end is ("" for a case without initial bodies).
  const std::string& altitude_node() const { return altitude_node_; }

 private:
  std::vector<SequenceMetricInfo> metrics_;
  std::map<std::string, int> links_;   ///< link or riser name → peak_tension index
  std::map<std::string, int> events_;  ///< event name → t_event index
  std::map<std::string, int> link_phases_;  ///< "OWNER@PHASE" → peak_tension index
  std::map<std::string, int> bodies_;  ///< body name → peak_aero index
  int end_time_ = -1, end_altitude_ = -1;
  std::string altitude_node_;
};

/// One sequence run's metric values (SI); NaN where undefined.
using SequenceMetricValues = std::vector<double>;

/// Accumulates a run's metrics over its rows, then its result.
class SequenceMetricsAccumulator {
 public:
  explicit SequenceMetricsAccumulator(const SequenceMetricSet& set);
  /// Takes one row, in time order (the end altitude and time).
  void Observe(const sequence::SequenceRow& row);
  /// Takes the run's result (the link peaks, event times, end time).
  void Finish(const sequence::SequenceResult& result);
  const SequenceMetricValues& values() const { return values_; }

 private:
  const SequenceMetricSet* set_;
  SequenceMetricValues values_;
};

}  // namespace drogue::core::sweep
