#include "core/multibody/riser.h"

#include <string>

#include "core/models/error.h"
#include "core/multibody/node_kinematics.h"
#include "core/multibody/model_validation.h"

using drogue::core::models::InputError;

namespace drogue::core::multibody {
namespace {

std::string Where(const Riser& riser) { return "riser \"" + riser.name + "\""; }

void CheckEnd(const Model& model, const Riser& riser, const LinkEnd& end,
              const std::string& field) {
  if (end.node < 0 || end.node >= static_cast<int>(model.nodes.size())) {
    throw InputError(Where(riser) + ": " + field + ".node = " + std::to_string(end.node) +
                     " (must be a node index in [0, " + std::to_string(model.nodes.size()) +
                     "))");
  }
}

// [m] and [m/s] of an end's attachment point from its node's initial state.
void EndPoint(const Model& model, const LinkEnd& end,
              const std::vector<NodeInitialState>& states, Eigen::Vector3d* p_I,
              Eigen::Vector3d* v_I) {
  const auto i = static_cast<std::size_t>(end.node);
  CalcPointMotion(model.nodes[i], states[i], end.p_BcmQ_B, p_I, v_I);
}

}  // namespace

std::string RiserBeadName(const std::string& riser, int i) {
  return riser + "/bead" + std::to_string(i);
}
std::string RiserSegmentName(const std::string& riser, int j) {
  return riser + "/seg" + std::to_string(j);
}

ExpandedRiser ExpandRiser(const Riser& riser, Model* model) {
  const std::string where = Where(riser);
  const int n = riser.bead_count;
  if (n < 0) {
    throw InputError(where + ": bead_count = " + std::to_string(n) + " (must be >= 0)");
  }
  const double mu = riser.mass_per_length_kg_per_m;
  if (!(mu >= 0.0) || (n > 0 && !(mu > 0.0))) {
    throw InputError(where + ": mass_per_length_kg_per_m = " + std::to_string(mu) +
                     " (must be > 0 with beads, >= 0 without)");
  }
  if (!(riser.drag_coefficient >= 0.0)) {
    throw InputError(where + ": drag_coefficient = " + std::to_string(riser.drag_coefficient) +
                     " (must be >= 0)");
  }
  if (!(riser.diameter_m >= 0.0)) {
    throw InputError(where + ": diameter_m = " + std::to_string(riser.diameter_m) +
                     " (must be >= 0)");
  }
  ValidateLinkLaw(riser.law, where);
  CheckEnd(*model, riser, riser.a, "a");
  CheckEnd(*model, riser, riser.b, "b");

  ExpandedRiser out;
  if (n == 0) {
    out.links.push_back(static_cast<int>(model->links.size()));
    model->links.push_back(Link{riser.name, riser.a, riser.b, riser.law});
    return out;
  }
  const double parts = static_cast<double>(n + 1);
  const double segment_length = riser.law.rest_length_m / parts;
  LinkLaw segment = riser.law;
  segment.rest_length_m = segment_length;
  segment.damping_Ns_per_m = riser.law.damping_Ns_per_m * parts;
  segment.stiffness_N_per_m = riser.law.stiffness_N_per_m * parts;
  const int first_bead = static_cast<int>(model->nodes.size());
  const int first_link = static_cast<int>(model->links.size());
  const bool drag = riser.drag_coefficient > 0.0 && riser.diameter_m > 0.0;
  for (int i = 1; i <= n; ++i) {
    Node bead;
    bead.name = RiserBeadName(riser.name, i);
    bead.kind = Node::Kind::kPointMass;
    bead.mass_kg = mu * segment_length;
    if (drag) {
      bead.aero.kind = NodeAero::Kind::kRiserCrossflow;
      bead.aero.crossflow_area_m2 = riser.drag_coefficient * riser.diameter_m * segment_length;
      bead.aero.tangent_links[0] = first_link + i - 1;  // the segment toward end a
      bead.aero.tangent_links[1] = first_link + i;      // and toward end b
    }
    out.beads.push_back(first_bead + i - 1);
    model->nodes.push_back(std::move(bead));
  }
  for (int j = 1; j <= n + 1; ++j) {
    Link link;
    link.name = RiserSegmentName(riser.name, j);
    link.a = j == 1 ? riser.a : LinkEnd{first_bead + j - 2, Eigen::Vector3d::Zero()};
    link.b = j == n + 1 ? riser.b : LinkEnd{first_bead + j - 1, Eigen::Vector3d::Zero()};
    link.law = segment;
    out.links.push_back(static_cast<int>(model->links.size()));
    model->links.push_back(std::move(link));
  }
  return out;
}

void PlaceRiserBeads(const Model& model, const Riser& riser, const ExpandedRiser& expanded,
                     std::vector<NodeInitialState>* states) {
  if (states->size() < model.nodes.size()) states->resize(model.nodes.size());
  Eigen::Vector3d p_a, v_a, p_b, v_b;
  EndPoint(model, riser.a, *states, &p_a, &v_a);
  EndPoint(model, riser.b, *states, &p_b, &v_b);
  const double parts = static_cast<double>(expanded.beads.size() + 1);
  for (std::size_t i = 0; i < expanded.beads.size(); ++i) {
    const double s = static_cast<double>(i + 1) / parts;
    NodeInitialState& bead = (*states)[static_cast<std::size_t>(expanded.beads[i])];
    bead = NodeInitialState{};
    bead.p_IBcm_I = p_a + s * (p_b - p_a);
    bead.v_IBcm_I = v_a + s * (v_b - v_a);
  }
}

}  // namespace drogue::core::multibody
