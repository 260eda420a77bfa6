#pragma once
/// @file
/// Time envelopes of a recovery-sequence sweep (envelopes.h's bands, on a sequence's rows):
/// the grid is the base case's output grid, t0 + k·output_interval up to t_end (the rows
/// RunSequence writes as kGrid); the columns are the altitude of the first initial body's
/// c.g. ("NODE.z", as in the sequence CSV), then the tension of every link the base can have
/// (the links of its peak_tension metrics, sequence_metrics.h: a riser's the largest of its
/// segments at that row), named "LINK.T". A link absent from a row's phase gives no value
/// there, so each point's bands are over the samples in which the link existed at that time;
/// the count n is of the samples with the first body at the point (envelopes.h counts by the
/// first column), which is every sample with a row there unless an event removed that body. A grid time that is also an event
/// time holds the event's second row (the new phase's loads). A sample whose dispersed
/// t0 or output interval moves its rows off the base's grid contributes only where they land.

#include <string>
#include <vector>

#include "core/sequence/sequence_case.h"
#include "core/sequence/sequence_runner.h"
#include "core/sweep/envelopes.h"
#include "core/sweep/sequence_metrics.h"

namespace drogue::core::sweep {

/// The enveloped columns of a sequence sweep and where each row's values come from.
class SequenceEnvelopeSet {
 public:
  SequenceEnvelopeSet() = default;
  /// From the metrics of the base (their link metrics, their altitude node).
  explicit SequenceEnvelopeSet(const SequenceMetricSet& metrics);
  /// Names (NODE.z, LINK.T …) and dimensions, in band order.
  const std::vector<EnvelopeColumnInfo>& columns() const { return columns_; }
  /// Column ids as EnvelopeTrace takes them (0 … n−1).
  std::vector<std::size_t> ColumnIds() const;
  /// One row's values, one per column (NaN where the link or node is absent).
  std::vector<double> ValuesOf(const sequence::SequenceRow& row) const;

 private:
  SequenceMetricSet metrics_;  ///< a copy: the set travels with the prepared sweep
  std::vector<EnvelopeColumnInfo> columns_;
  std::vector<int> link_metric_;  ///< per tension column, its peak_tension metric index
};

/// The output grid of `base` (checked against the default row limit, as GridOf).
EnvelopeGrid SequenceGridOf(const sequence::SequenceCase& base);

}  // namespace drogue::core::sweep
