#include "core/multibody/case_1974_run.h"

#include <algorithm>

#include "core/models/error.h"

using drogue::core::models::InflationMode;
using drogue::core::models::InflationParams;
using drogue::core::models::InflationState;
using drogue::core::models::RunError;
namespace inflation_internal = drogue::core::models::inflation_internal;
using drogue::core::models::kReefingBoundaryCount;

namespace drogue::core::multibody {

std::vector<double> Case1974InflationBreakpoints(const Model& model, const InflationState& s) {
  std::vector<double> out;
  if (!HasCase1974Inflation(model)) return out;
  const InflationParams& p = model.case_1974->model->inflation;
  if (p.mode == InflationMode::kTable) return p.table_time;
  for (int k = 0; k < kReefingBoundaryCount; ++k) out.push_back(p.start_time + p.stage_offset[k]);
  for (int stage = 1; stage <= 3; ++stage) {
    if (!s.latched[static_cast<std::size_t>(stage - 1)]) continue;
    try {
      const inflation_internal::StageTiming st = inflation_internal::CalcStageTiming(p, s, stage);
      out.push_back(st.tinf);
      out.push_back(st.toi);
      out.push_back(st.toir);
    } catch (const RunError&) {
      // An empty or ill-timed stage: it throws again where it matters, in the derivative.
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace drogue::core::multibody
