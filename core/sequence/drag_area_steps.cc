#include "core/sequence/drag_area_steps.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/models/error.h"

namespace drogue::core::multibody {

namespace {
bool HasDragArea(const Node& n) { return n.aero.kind == NodeAero::Kind::kDragArea; }
}  // namespace

std::vector<double> DragAreaKinks(const Model& model, double after_s, double before_s) {
  std::vector<double> kinks;
  for (const Node& n : model.nodes) {
    if (!HasDragArea(n)) continue;
    for (double k : n.aero.drag_area.Kinks()) {
      if (k > after_s && k < before_s) kinks.push_back(k);
    }
  }
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  return kinks;
}

double NextDragAreaChange(const Model& model, double after_s) {
  double next = std::numeric_limits<double>::infinity();
  for (const Node& n : model.nodes) {
    if (!HasDragArea(n)) continue;
    const DragAreaOpening& r = n.aero.drag_area;
    if (r.IsJump() && r.start_s > after_s) next = std::min(next, r.start_s);
    const double stage = n.aero.canopy.NextStageStart();
    if (stage > after_s) next = std::min(next, stage);
  }
  return next;
}

bool BeginDueStages(double t_s, const std::vector<NodeInitialState>& states, Model* model) {
  bool changed = false;
  for (std::size_t i = 0; i < model->nodes.size(); ++i) {
    Node& n = model->nodes[i];
    if (!HasDragArea(n)) continue;
    CanopyInflation& canopy = n.aero.canopy;
    const int k = canopy.StageAt(t_s);
    if (!canopy.scheduled() || k <= canopy.stage) continue;
    const CanopyStage& stage = canopy.stages[static_cast<std::size_t>(k)];
    const NodeInitialState& s = states[i];
    const double speed =
        model->environment.AirRelative(s.v_IBcm_I, s.p_IBcm_I.z()).norm();  // v at the stage start
    if (stage.fill_constant > 0.0 && !(speed > 0.0)) {
      std::ostringstream msg;
      msg.precision(12);
      msg << "canopy '" << n.name << "' begins stage " << k + 1 << " at T = " << t_s
          << " s at air speed " << speed
          << " m/s: its fill time n·D0/v (fill constant " << stage.fill_constant
          << ") is not finite";
      throw RunError(msg.str());
    }
    n.aero.drag_area =
        BeginStageOpening(stage, canopy.diameter_m, n.aero.drag_area.At(t_s), t_s, speed);
    canopy.stage = k;
    changed = true;
  }
  return changed;
}

bool SettleDragAreaJumps(double t_s, Model* model) {
  bool changed = false;
  for (Node& n : model->nodes) {
    DragAreaOpening& r = n.aero.drag_area;
    if (HasDragArea(n) && r.IsJump() && r.start_s <= t_s) {
      r.from_m2 = r.to_m2;
      changed = true;
    }
  }
  return changed;
}

bool SettleDragAreas(double t_s, const std::vector<NodeInitialState>& states, Model* model) {
  bool changed = SettleDragAreaJumps(t_s, model);
  if (BeginDueStages(t_s, states, model)) {
    SettleDragAreaJumps(t_s, model);
    changed = true;
  }
  return changed;
}

}  // namespace drogue::core::multibody
