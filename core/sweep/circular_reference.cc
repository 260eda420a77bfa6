#include "core/sweep/circular_reference.h"

#include <cmath>
#include <exception>

#include "core/quaternion/quaternion_simulation.h"

using drogue::core::models::Case;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RowColumns;
using drogue::core::quaternion::RunQuaternion;

namespace drogue::core::sweep {

MetricValues BaseCaseMetrics(const Case& base) {
  MetricValues none;
  none.fill(std::nan(""));
  try {
    QuaternionOptions options;
    options.row_columns = RowColumns::kStateAndLoads;  // the metrics read loads and attitude
    MetricsAccumulator acc;
    const quaternion::RunSummary s =
        RunQuaternion(base, options, [&](const OutputRow& row) { acc.Observe(row); });
    return s.reason == quaternion::EndReason::kError ? none : acc.values();
  } catch (const std::exception&) {  // a base the model cannot build: no reference
    return none;
  }
}

}  // namespace drogue::core::sweep
