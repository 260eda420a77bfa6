#include "core/sequence/phase_state.h"

using drogue::core::multibody::Model;

namespace drogue::core::sequence {

int FindNode(const Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int FindLink(const Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    if (model.links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Vector3d FromPresentCg(const PhaseState& phase, const std::string& node,
                              const Eigen::Vector3d& p_BrefQ_B) {
  const auto shift = phase.p_BrefBcm_B.find(node);
  return shift == phase.p_BrefBcm_B.end() ? p_BrefQ_B : Eigen::Vector3d(p_BrefQ_B - shift->second);
}

int FindRiser(const PhaseState& phase, const std::string& name) {
  for (std::size_t i = 0; i < phase.risers.size(); ++i) {
    if (phase.risers[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace drogue::core::sequence
