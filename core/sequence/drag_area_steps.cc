#include "core/sequence/drag_area_steps.h"

#include <algorithm>
#include <limits>

namespace drogue::core::multibody {

namespace {
bool IsJump(const DragAreaRamp& r) { return r.fill_s <= 0.0 && r.from_m2 != r.to_m2; }
}  // namespace

std::vector<double> DragAreaKinks(const Model& model, double after_s, double before_s) {
  std::vector<double> kinks;
  for (const Node& n : model.nodes) {
    if (n.aero.kind != NodeAero::Kind::kDragArea) continue;
    const DragAreaRamp& r = n.aero.drag_area;
    if (!(r.fill_s > 0.0) || r.from_m2 == r.to_m2) continue;
    for (double k : {r.start_s, r.start_s + r.fill_s}) {
      if (k > after_s && k < before_s) kinks.push_back(k);
    }
  }
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  return kinks;
}

double NextDragAreaJump(const Model& model, double after_s) {
  double next = std::numeric_limits<double>::infinity();
  for (const Node& n : model.nodes) {
    const DragAreaRamp& r = n.aero.drag_area;
    if (n.aero.kind == NodeAero::Kind::kDragArea && IsJump(r) && r.start_s > after_s) {
      next = std::min(next, r.start_s);
    }
  }
  return next;
}

bool SettleDragAreaJumps(double t_s, Model* model) {
  bool changed = false;
  for (Node& n : model->nodes) {
    DragAreaRamp& r = n.aero.drag_area;
    if (n.aero.kind == NodeAero::Kind::kDragArea && IsJump(r) && r.start_s <= t_s) {
      r.from_m2 = r.to_m2;
      changed = true;
    }
  }
  return changed;
}

}  // namespace drogue::core::multibody
