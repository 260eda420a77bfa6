#include "core/sequence/drag_area_steps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/models/error.h"
#include "core/multibody/canopy_apparent_mass.h"

using drogue::core::multibody::BeginStageOpening;
using drogue::core::multibody::CalcCanopyAirMass;
using drogue::core::multibody::CanopyInflation;
using drogue::core::multibody::CanopyStage;
using drogue::core::multibody::DragAreaOpening;
using drogue::core::multibody::LowerDragArea1974;
using drogue::core::multibody::Model;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::models::RunError;

namespace drogue::core::sequence {

namespace {
// [s] Kinks of apparent-mass canopies this close are one: a symmetric cluster's canopies
// reach theirs apart only by the rounding of n·D0/v (a few ulps of t, under the DP5(4)
// min_step of 1e-14 s, so a segment between them could not be integrated); each is rebased
// at the first, which shifts its CdS history by ≤ 1e-12 s.
constexpr double kKinkSlack_s = 1e-12;
bool AtKink(double t_s, double kink) { return std::abs(t_s - kink) <= kKinkSlack_s; }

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
  if (r->overinflation_1974 > 0.0 && r->fill_s > 0.0 && AtKink(t_s, r->start_s + r->fill_s)) {
    *r = r->OverinflationTriangle1974();  // the 1974 growth's end: its overinflation follows
    r->start_s = t_s;
    return true;
  }
  const std::vector<double> kinks = r->Kinks();
  if (kinks.size() == 3 && AtKink(t_s, kinks[1])) {  // the overinflation peak
    DragAreaOpening line;
    line.from_m2 = r->overinflation * r->to_m2;
    line.to_m2 = r->to_m2;
    line.start_s = t_s;
    line.fill_s = kinks[2] - t_s;
    *r = line;
    return true;
  }
  if (!kinks.empty() && AtKink(t_s, kinks.back())) {  // the end of the fill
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
        if (k > after_s + kKinkSlack_s) next = std::min(next, k);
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
    if (canopy.law == CanopyInflation::Law::k1974) {
      if (!(speed > 0.0)) {
        std::ostringstream msg;
        msg.precision(12);
        msg << "canopy '" << n.name << "' begins 1974 stage " << k + 1 << " at T = " << t_s
            << " s at air speed " << speed << " m/s: its fill time TFI = K*sqrt(dS)*POROS/XPBDI is not finite";
        throw RunError(msg.str());
      }
      const std::vector<double> kinks = n.aero.drag_area.Kinks();
      if (!kinks.empty() && kinks.back() > t_s) {
        // The listing's "TRU GIVES NEGATIVE TIME ON REEFED STAGE": a stage must have filled
        // and overinflated before the next begins (its SPRL is the previous SPRU).
        std::ostringstream msg;
        msg.precision(12);
        msg << "canopy '" << n.name << "' begins 1974 stage " << k + 1 << " at T = " << t_s
            << " s before its previous stage has filled and overinflated (at T = " << kinks.back()
            << " s): the 1974 TRU GIVES NEGATIVE TIME ON REEFED STAGE";
        throw RunError(msg.str());
      }
    }
    // The 1974 stage grows from its SPRL (at line stretch the bag's CdS steps to CCAP0·SPR0).
    const double from = canopy.law == CanopyInflation::Law::k1974 ? LowerDragArea1974(canopy, k)
                                                                    : n.aero.drag_area.At(t_s);
    n.aero.drag_area = BeginStageOpening(canopy, stage, from, t_s, speed);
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

}  // namespace drogue::core::sequence
