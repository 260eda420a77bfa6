#include "core/sequence/drag_area_steps.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/models/error.h"
#include "core/multibody/canopy_apparent_mass.h"

namespace drogue::core::multibody {

namespace {
bool HasDragArea(const Node& n) { return n.aero.kind == NodeAero::Kind::kDragArea; }
bool HasApparentMass(const Node& n) { return HasDragArea(n) && n.aero.canopy.has_apparent_mass(); }

// [kg] m_a of an apparent-mass canopy at t_s in its state s.
double AirMassAt(const Node& n, const Model& model, double t_s, const NodeInitialState& s) {
  const double rho = model.environment.Atmosphere(s.p_IBcm_I.z()).density;
  return CalcCanopyAirMass(n.aero, t_s, rho, 0.0).mass;
}

// An apparent-mass canopy's opening at its kink t_s continued as the piece that follows it
// (the peak → steady line, or the steady CdS), begun at t_s, so that DragAreaOpening::Rate
// takes that piece's slope from t_s on. Whether it changed.
bool RebaseAtKink(double t_s, DragAreaOpening* r) {
  const std::vector<double> kinks = r->Kinks();
  if (kinks.size() == 3 && t_s == kinks[1]) {  // the overinflation peak
    DragAreaOpening line;
    line.from_m2 = r->overinflation * r->to_m2;
    line.to_m2 = r->to_m2;
    line.start_s = t_s;
    line.fill_s = kinks[2] - t_s;
    *r = line;
    return true;
  }
  if (!kinks.empty() && t_s == kinks.back()) {  // the end of the fill
    *r = DragAreaOpening{r->to_m2, r->to_m2, t_s, 0.0};
    return true;
  }
  return false;
}
}  // namespace

std::vector<double> DragAreaKinks(const Model& model, double after_s, double before_s) {
  std::vector<double> kinks;
  for (const Node& n : model.nodes) {
    if (!HasDragArea(n) || HasApparentMass(n)) continue;  // those end segments instead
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
    if (HasApparentMass(n)) {
      for (double k : r.Kinks()) {
        if (k > after_s) next = std::min(next, k);
      }
    }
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

bool SettleDragAreas(double t_s, std::vector<NodeInitialState>* states, Model* model) {
  std::vector<double> air_before(model->nodes.size(), 0.0);
  for (std::size_t i = 0; i < model->nodes.size(); ++i) {
    const Node& n = model->nodes[i];
    if (HasApparentMass(n)) air_before[i] = AirMassAt(n, *model, t_s, (*states)[i]);
  }
  bool changed = SettleDragAreaJumps(t_s, model);
  if (BeginDueStages(t_s, *states, model)) {
    SettleDragAreaJumps(t_s, model);
    changed = true;
  }
  for (std::size_t i = 0; i < model->nodes.size(); ++i) {
    Node& n = model->nodes[i];
    if (!HasApparentMass(n)) continue;
    changed = RebaseAtKink(t_s, &n.aero.drag_area) || changed;
    // A jump of CdS entrains its air at once: canopy + air keep their momentum,
    // (m + m_a⁻)·u⁻ = (m + m_a⁺)·u⁺ (u air-relative; the wind's own momentum unchanged).
    const double air_after = AirMassAt(n, *model, t_s, (*states)[i]);
    if (air_after != air_before[i]) {
      NodeInitialState& s = (*states)[i];
      const Eigen::Vector3d u = model->environment.AirRelative(s.v_IBcm_I, s.p_IBcm_I.z());
      s.v_IBcm_I += u * ((n.mass_kg + air_before[i]) / (n.mass_kg + air_after) - 1.0);
      changed = true;
    }
  }
  return changed;
}

}  // namespace drogue::core::multibody
