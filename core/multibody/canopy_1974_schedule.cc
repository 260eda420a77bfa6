#include "core/multibody/canopy_1974_schedule.h"

#include <limits>

#include "core/models/error.h"

using drogue::core::models::InflationParams;
using drogue::core::models::InputError;
using drogue::core::models::MakeDeceleratorMassModel;
using drogue::core::models::ValidateInflationParams;
using drogue::core::models::kReefingBoundaryCount;

namespace drogue::core::multibody {

std::optional<Canopy1974Refusal> BuildStages1974(CanopyInflation* canopy, double initial_m2) {
  Canopy1974& l = *canopy->law_1974;
  const InflationParams& p = l.schedule;
  try {
    ValidateInflationParams(p);  // the pair's own checks of the schedule
  } catch (const InputError& e) {
    return Canopy1974Refusal{"law", e.what()};
  }
  l.porosity = p.porosity;
  l.line_stretch_drag_area_m2 = l.drag_coefficient * p.stage_area[0];
  canopy->stages.clear();
  if (p.stage_offset[0] > 0.0) {  // SPR0 from line stretch until TR0
    CanopyStage before;
    before.drag_area_m2 = l.drag_coefficient * p.stage_area[0];
    before.cutter_time_s = p.stage_offset[0];
    canopy->stages.push_back(before);
  }
  bool ended = false, inflating = false;
  for (int k = 1; k < kReefingBoundaryCount; ++k) {
    if (!(p.stage_offset[k] > p.stage_offset[k - 1])) {
      ended = true;
      continue;
    }
    if (ended) {
      const std::string i = std::to_string(k);
      return Canopy1974Refusal{"TR" + i, "stage " + i +
                               " follows an empty stage (its SPRL would be an area the canopy never reached)"};
    }
    CanopyStage stage;
    stage.drag_area_m2 = l.drag_coefficient * p.stage_area[k];
    stage.cutter_time_s = p.stage_offset[k];
    stage.overinflation_1974 = p.overinflation[k - 1];
    canopy->stages.push_back(stage);
    inflating = true;
  }
  if (!inflating) return Canopy1974Refusal{"TR1", "leaves no stage to inflate (TR1 must exceed TR0)"};
  canopy->stages.back().cutter_time_s = std::numeric_limits<double>::infinity();
  if (initial_m2 > canopy->stages.back().drag_area_m2) {
    return Canopy1974Refusal{"initial_drag_area", "exceeds the full-open CdS, CCAP0 × the last stage's SPR"};
  }
  if (l.mass_model) {
    try {
      l.mass_model = MakeDeceleratorMassModel(l.mass_model->params);
    } catch (const InputError& e) {
      return Canopy1974Refusal{"OPAM", e.what()};
    }
  }
  return std::nullopt;
}

}  // namespace drogue::core::multibody
