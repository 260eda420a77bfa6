#pragma once
/// @file
/// Where each node's states sit in the flattened state of a multibody::Model: nodes in
/// order, a rigid body's 13 (p, v, q, ω: RigidBodyStateIndex), a point mass's 6 (p, v).

#include <vector>

#include "core/multibody/multibody_model.h"

namespace drogue::core::multibody {

/// Element order of a point mass's 6 states.
struct PointMassStateIndex {
  static constexpr int kPx = 0;  ///< p_IQ_I x [m]
  static constexpr int kVx = 3;  ///< v_IQ_I x [m/s]
  static constexpr int kSize = 6;
};

/// Offsets of the nodes of one model in its flattened state.
class StateLayout {
 public:
  explicit StateLayout(const Model& model) {
    offsets_.reserve(model.nodes.size());
    for (const Node& n : model.nodes) {
      offsets_.push_back(size_);
      size_ += n.kind == Node::Kind::kRigidBody ? 13 : PointMassStateIndex::kSize;
    }
  }
  /// Total number of states.
  int size() const { return size_; }
  /// First state index of node `node`.
  int offset(int node) const { return offsets_[static_cast<std::size_t>(node)]; }

 private:
  std::vector<int> offsets_;
  int size_ = 0;
};

}  // namespace drogue::core::multibody
