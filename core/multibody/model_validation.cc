#include "core/multibody/model_validation.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/models/error.h"
#include "core/models/gravity.h"

using drogue::core::models::GravityData;
using drogue::core::models::InputError;
using drogue::core::models::ValidateGravity;

namespace drogue::core::multibody {
namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& field,
                       const std::string& value, const std::string& requirement) {
  throw InputError(where + ": " + field + " = " + value + " (" + requirement + ")");
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string NodeWhere(const Model& model, std::size_t i) {
  return "node " + std::to_string(i) + " \"" + model.nodes[i].name + "\"";
}

void ValidateDragArea(const DragAreaOpening& r, const std::string& where) {
  if (!(r.from_m2 >= 0.0)) Fail(where, "aero.drag_area.from_m2", Num(r.from_m2), "must be >= 0");
  if (!(r.to_m2 >= 0.0)) Fail(where, "aero.drag_area.to_m2", Num(r.to_m2), "must be >= 0");
  if (!(r.fill_s >= 0.0)) Fail(where, "aero.drag_area.fill_s", Num(r.fill_s), "must be >= 0");
  if (!std::isfinite(r.start_s)) {
    Fail(where, "aero.drag_area.start_s", Num(r.start_s), "must be finite");
  }
  if (!(r.exponent > 0.0) || !std::isfinite(r.exponent)) {
    Fail(where, "aero.drag_area.exponent", Num(r.exponent), "must be > 0 and finite");
  }
  if (!(r.overinflation >= 1.0) || !std::isfinite(r.overinflation)) {
    Fail(where, "aero.drag_area.overinflation", Num(r.overinflation), "must be >= 1 and finite");
  }
  if (r.overinflation > 1.0 && !(r.overinflation_fraction > 0.0 && r.overinflation_fraction < 1.0)) {
    Fail(where, "aero.drag_area.overinflation_fraction", Num(r.overinflation_fraction),
         "must be in (0, 1) with overinflation > 1: the peak lies within the fill time");
  }
}

// The schedule's stages: each value as DragAreaOpening needs it, cutter times from line
// stretch (finite, ≥ 0; the last stage's +inf), a diameter wherever a fill constant is used.
void ValidateCanopy(const CanopyInflation& c, const std::string& where) {
  if (!(c.apparent_mass_coefficient >= 0.0) || !std::isfinite(c.apparent_mass_coefficient)) {
    Fail(where, "aero.canopy.apparent_mass_coefficient", Num(c.apparent_mass_coefficient),
         "must be >= 0 and finite");
  }
  if (c.apparent_mass_coefficient > 0.0 && !c.scheduled()) {
    Fail(where, "aero.canopy.apparent_mass_coefficient", Num(c.apparent_mass_coefficient),
         "needs the canopy's stages: its volume follows CdS/CdS_full");
  }
  if (!c.scheduled()) return;
  if ((c.law == CanopyInflation::Law::k1974) != c.law_1974.has_value()) {
    Fail(where, "aero.canopy.law_1974", c.law_1974 ? "engaged" : "empty",
         "must be engaged exactly when the canopy's law is the 1974 one");
  }
  if (c.law_1974) {
    // TFI = K·√(ΔS)·POROS/XPBDI with ΔS = ΔCdS/CCAP0 (canopy_inflation.h).
    const Canopy1974& l = *c.law_1974;
    const std::pair<const char*, double> positive[] = {{"drag_coefficient", l.drag_coefficient},
                                                       {"porosity", l.porosity},
                                                       {"fill_time_constant", l.fill_time_constant}};
    for (const auto& [name, value] : positive) {
      if (!(value > 0.0) || !std::isfinite(value)) {
        Fail(where, std::string("aero.canopy.law_1974.") + name, Num(value), "must be > 0 and finite");
      }
    }
    for (std::size_t k = 0; k < c.stages.size(); ++k) {
      const double pct = c.stages[k].overinflation_1974;
      if (!(pct >= 0.0) || !std::isfinite(pct)) {
        Fail(where, "aero.canopy.stages[" + std::to_string(k) + "].overinflation_1974", Num(pct),
             "must be >= 0 and finite");
      }
    }
  }
  if (c.has_apparent_mass() && !c.law_1974) {
    // m_a = k_a·ρ·(π/6)·(0.638·D0)³·(CdS/CdS_full)^(3/2) (canopy_apparent_mass.h).
    if (!(c.diameter_m > 0.0) || !std::isfinite(c.diameter_m)) {
      Fail(where, "aero.canopy.diameter_m", Num(c.diameter_m),
           "must be > 0 and finite: the apparent mass's volume is that of 0.638·D0");
    }
    if (!(c.stages.back().drag_area_m2 > 0.0)) {
      Fail(where, "aero.canopy.stages[" + std::to_string(c.stages.size() - 1) + "].drag_area_m2",
           Num(c.stages.back().drag_area_m2),
           "must be > 0 with an apparent mass: the volume scales as (CdS/CdS_full)^(3/2)");
    }
  }
  for (std::size_t k = 0; k < c.stages.size(); ++k) {
    const CanopyStage& s = c.stages[k];
    const std::string field = "aero.canopy.stages[" + std::to_string(k) + "].";
    DragAreaOpening o;
    o.to_m2 = s.drag_area_m2;
    o.exponent = s.exponent;
    o.overinflation = s.overinflation;
    o.overinflation_fraction = s.overinflation_fraction;
    ValidateDragArea(o, where + " (" + field + ")");
    if (c.has_apparent_mass() && s.fill_constant > 0.0 && s.exponent < 1.0) {
      // dCdS/dt ∝ τ^(e−1) is unbounded at the stage's start, and so is ṁ_a.
      Fail(where, field + "exponent", Num(s.exponent),
           "must be >= 1 with an apparent mass: the opening's rate, and so dm_a/dt, is "
           "unbounded at the stage's start below 1");
    }
    if (!(s.fill_constant >= 0.0) || !std::isfinite(s.fill_constant)) {
      Fail(where, field + "fill_constant", Num(s.fill_constant), "must be >= 0 and finite");
    }
    if (s.fill_constant > 0.0 && (!(c.diameter_m > 0.0) || !std::isfinite(c.diameter_m))) {
      Fail(where, "aero.canopy.diameter_m", Num(c.diameter_m),
           "must be > 0 and finite: a fill time n·D0/v needs the nominal diameter");
    }
    const bool last = k + 1 == c.stages.size();
    if (last ? s.cutter_time_s != std::numeric_limits<double>::infinity()
             : !(s.cutter_time_s >= 0.0 && std::isfinite(s.cutter_time_s))) {
      Fail(where, field + "cutter_time_s", Num(s.cutter_time_s),
           last ? "must be +inf: the last stage is the full-open one, no cutter ends it"
                : "must be >= 0 and finite (from line stretch)");
    }
  }
}

void ValidateNode(const Model& model, std::size_t i) {
  const Node& n = model.nodes[i];
  const std::string where = NodeWhere(model, i);
  if (!(n.mass_kg > 0.0) || !std::isfinite(n.mass_kg)) {
    Fail(where, "mass_kg", Num(n.mass_kg), "must be > 0 and finite");
  }
  const bool rigid = n.kind == Node::Kind::kRigidBody;
  if (rigid) {
    const Eigen::Matrix3d& I = n.I_Bcm_B;
    if (!I.allFinite() || (I - I.transpose()).cwiseAbs().maxCoeff() >
                              1e-12 * I.cwiseAbs().maxCoeff()) {
      std::ostringstream s;
      s << I.format(Eigen::IOFormat(17, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]"));
      Fail(where, "I_Bcm_B", s.str(), "must be symmetric");
    }
    const Eigen::LLT<Eigen::Matrix3d> llt(I);
    if (llt.info() != Eigen::Success) {
      Fail(where, "I_Bcm_B", "eigenvalues " + Num(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
                                                    I, Eigen::EigenvaluesOnly)
                                                    .eigenvalues()
                                                    .minCoeff()) +
                                 " (smallest)",
           "must be positive definite");
    }
    if (n.principal_axes_division && !I.isDiagonal(0.0)) {
      Fail(where, "principal_axes_division", "true", "needs a diagonal I_Bcm_B");
    }
  }
  const NodeAero& a = n.aero;
  if (a.kind != NodeAero::Kind::kDragArea && a.canopy.apparent_mass_coefficient != 0.0) {
    Fail(where, "aero.canopy.apparent_mass_coefficient", Num(a.canopy.apparent_mass_coefficient),
         "is a drag-area canopy's only");
  }
  switch (a.kind) {
    case NodeAero::Kind::kNone:
      break;
    case NodeAero::Kind::kDragArea:
      ValidateDragArea(a.drag_area, where);
      ValidateCanopy(a.canopy, where);
      break;
    case NodeAero::Kind::kRiserCrossflow:
      if (!(a.crossflow_area_m2 >= 0.0)) {
        Fail(where, "aero.crossflow_area_m2", Num(a.crossflow_area_m2), "must be >= 0");
      }
      for (int s = 0; s < 2; ++s) {
        const int l = a.tangent_links[s];
        if (l < 0 || l >= static_cast<int>(model.links.size())) {
          Fail(where, "aero.tangent_links[" + std::to_string(s) + "]", std::to_string(l),
               "must name one of the " + std::to_string(model.links.size()) + " links");
        }
        const Link& link = model.links[static_cast<std::size_t>(l)];
        if (link.a.node != static_cast<int>(i) && link.b.node != static_cast<int>(i)) {
          Fail(where, "aero.tangent_links[" + std::to_string(s) + "]", std::to_string(l),
               "the link must end on this node");
        }
      }
      break;
    case NodeAero::Kind::kForebodyTables:
      if (!rigid) Fail(where, "aero.kind", "forebody tables", "only a rigid body has them");
      if (!a.forebody.tables) Fail(where, "aero.forebody.tables", "none", "must be given");
      break;
    case NodeAero::Kind::kForebody1974:
    case NodeAero::Kind::kDecelerator1974: {
      const int self = static_cast<int>(i);
      const bool bound = model.case_1974 && (a.kind == NodeAero::Kind::kForebody1974
                                                 ? model.case_1974->forebody == self
                                                 : model.case_1974->decelerator == self);
      if (!rigid || !bound) {
        Fail(where, "aero.kind", "1974 pair law", "needs model.case_1974 naming this rigid body");
      }
      break;
    }
  }
  if (n.kirchhoff && !(a.kind == NodeAero::Kind::kDecelerator1974)) {
    Fail(where, "kirchhoff", "engaged", "only the 1974 decelerator (aero.kind) moves so");
  }
}

void ValidateEnd(const Model& model, const LinkEnd& end, const std::string& where,
                 const std::string& field) {
  const int n = static_cast<int>(model.nodes.size());
  if (end.node < 0 || end.node >= n) {
    Fail(where, field + ".node", std::to_string(end.node),
         "must be a node index in [0, " + std::to_string(n) + ")");
  }
  if (!end.p_BcmQ_B.allFinite()) Fail(where, field + ".p_BcmQ_B", "non-finite", "must be finite");
  const Node& node = model.nodes[static_cast<std::size_t>(end.node)];
  if (node.kind == Node::Kind::kPointMass && !end.p_BcmQ_B.isZero(0.0)) {
    Fail(where, field + ".p_BcmQ_B", "non-zero", "a point mass's attachment is the point");
  }
}

}  // namespace

void ValidateLinkLaw(const LinkLaw& law, const std::string& where) {
  if (!(law.rest_length_m > 0.0) || !std::isfinite(law.rest_length_m)) {
    Fail(where, "law.rest_length_m", Num(law.rest_length_m), "must be > 0 and finite");
  }
  if (!(law.damping_Ns_per_m >= 0.0) || !std::isfinite(law.damping_Ns_per_m)) {
    Fail(where, "law.damping_Ns_per_m", Num(law.damping_Ns_per_m), "must be >= 0 and finite");
  }
  if (law.form == LinkLaw::Form::kCase1974) return;  // the case's law, checked when read
  if (law.form == LinkLaw::Form::kLinear) {
    if (!(law.stiffness_N_per_m >= 0.0) || !std::isfinite(law.stiffness_N_per_m)) {
      Fail(where, "law.stiffness_N_per_m", Num(law.stiffness_N_per_m),
           "must be >= 0 and finite");
    }
    return;
  }
  const auto& e = law.strain;
  const auto& f = law.load_N;
  if (e.size() != f.size()) {
    Fail(where, "law.strain / law.load_N", std::to_string(e.size()) + " / " +
                                               std::to_string(f.size()) + " points",
         "must have as many points");
  }
  if (e.size() < 2) Fail(where, "law.strain", std::to_string(e.size()) + " points", "needs >= 2");
  if (e[0] != 0.0) Fail(where, "law.strain[0]", Num(e[0]), "must be 0");
  if (f[0] != 0.0) Fail(where, "law.load_N[0]", Num(f[0]), "must be 0");
  for (std::size_t i = 1; i < e.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (!(e[i] > e[i - 1]) || !std::isfinite(e[i])) {
      Fail(where, "law.strain" + at, Num(e[i]), "must be finite and > the previous point's");
    }
    if (!(f[i] > f[i - 1]) || !std::isfinite(f[i])) {
      Fail(where, "law.load_N" + at, Num(f[i]), "must be finite and > the previous point's");
    }
  }
}

void ValidateModel(const Model& model) {
  // g = 0 (no gravity: free flight, the conservation checks) is a model, not an input typo.
  const bool no_gravity =
      model.gravity.law == GravityData::Law::kConstant && model.gravity.g == 0.0;
  if (!no_gravity) ValidateGravity(model.gravity, "gravity");
  std::set<std::string> names;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const std::string& name = model.nodes[i].name;
    if (name.empty()) Fail(NodeWhere(model, i), "name", "\"\"", "must not be empty");
    if (!names.insert(name).second) Fail(NodeWhere(model, i), "name", name, "must be unique");
  }
  names.clear();
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const Link& link = model.links[l];
    const std::string where = "link " + std::to_string(l) + " \"" + link.name + "\"";
    if (link.name.empty()) Fail(where, "name", "\"\"", "must not be empty");
    if (!names.insert(link.name).second) Fail(where, "name", link.name, "must be unique");
    ValidateEnd(model, link.a, where, "a");
    ValidateEnd(model, link.b, where, "b");
    if (link.a.node == link.b.node) {
      Fail(where, "b.node", std::to_string(link.b.node), "must differ from a.node");
    }
    ValidateLinkLaw(link.law, where);
    if (link.law.form == LinkLaw::Form::kCase1974 &&
        !(model.case_1974 && model.case_1974->decelerator >= 0)) {
      Fail(where, "law.form", "1974 tether", "needs model.case_1974 with a decelerator");
    }
  }
  for (std::size_t i = 0; i < model.nodes.size(); ++i) ValidateNode(model, i);
}

}  // namespace drogue::core::multibody
