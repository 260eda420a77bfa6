#pragma once
/// @file
/// One node's kinematics unpacked from the flattened multibody state (StateLayout): a rigid
/// body's RigidBodyKinematics with R_BI formed once, or a point mass's position and velocity.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/multibody/multibody_model.h"
#include "core/multibody/state_layout.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::multibody {

/// Kinematics of one node at one evaluation.
template <typename T>
struct NodeKinematics {
  bool rigid = true;
  /// Rigid body: all of it; point mass: p_IBcm_I and v_IBcm_I only (the point's p, v).
  models::RigidBodyKinematics<T> body;
  models::Matrix3<T> R_BI;  ///< rigid body: R_IB transposed (inertial → body axes)

  /// [m] Position of the node point Q given p_BcmQ_B (a point mass is its own point).
  models::Vector3<T> PointPosition(const Eigen::Vector3d& p_BcmQ_B) const {
    if (!rigid) return body.p_IBcm_I;
    return body.PointPosition(models::Vector3<T>(p_BcmQ_B.template cast<T>()));
  }
  /// [m/s] Velocity of the node point Q given p_BcmQ_B.
  models::Vector3<T> PointVelocity(const Eigen::Vector3d& p_BcmQ_B) const {
    if (!rigid) return body.v_IBcm_I;
    return body.PointVelocity(models::Vector3<T>(p_BcmQ_B.template cast<T>()));
  }
  /// An inertial vector in the node's axes (body axes; a point mass's are inertial).
  models::Vector3<T> ToNodeAxes(const models::Vector3<T>& v_I) const {
    if (!rigid) return v_I;
    return R_BI * v_I;
  }
};

/// The kinematics of a node known to be a rigid body (the 1974 pair's evaluation in arrays,
/// multibody_internal::FixedEvaluation): the same values, without the point-mass branches.
template <typename T>
struct RigidNodeKinematics : NodeKinematics<T> {
  models::Vector3<T> PointPosition(const Eigen::Vector3d& p_BcmQ_B) const {
    return this->body.PointPosition(models::Vector3<T>(p_BcmQ_B.template cast<T>()));
  }
  models::Vector3<T> PointVelocity(const Eigen::Vector3d& p_BcmQ_B) const {
    return this->body.PointVelocity(models::Vector3<T>(p_BcmQ_B.template cast<T>()));
  }
  models::Vector3<T> ToNodeAxes(const models::Vector3<T>& v_I) const { return this->R_BI * v_I; }
};

/// Unpacks the rigid body whose 13 states start at x[offset] into *k.
template <typename T, typename Derived>
void UnpackRigidNodeInto(int offset, const Eigen::MatrixBase<Derived>& x, NodeKinematics<T>* k) {
  k->rigid = true;
  models::UnpackRigidBodyInto(x, offset, &k->body);
  k->R_BI = k->body.R_IB.transpose();
}

/// Unpacks node `node` of `model` from x (at layout.offset(node)) into *k (every field a
/// node of its kind reads overwritten).
template <typename T, typename Derived>
void UnpackNodeInto(const Model& model, const StateLayout& layout, int node,
                    const Eigen::MatrixBase<Derived>& x, NodeKinematics<T>* k) {
  const int o = layout.offset(node);
  k->rigid = model.nodes[static_cast<std::size_t>(node)].kind == Node::Kind::kRigidBody;
  if (k->rigid) {
    UnpackRigidNodeInto(o, x, k);
  } else {
    k->body.p_IBcm_I = x.template segment<3>(o + PointMassStateIndex::kPx);
    k->body.v_IBcm_I = x.template segment<3>(o + PointMassStateIndex::kVx);
  }
}

/// Node `node` of `model` unpacked from x (UnpackNodeInto).
template <typename T, typename Derived>
NodeKinematics<T> UnpackNode(const Model& model, const StateLayout& layout, int node,
                             const Eigen::MatrixBase<Derived>& x) {
  NodeKinematics<T> k;
  UnpackNodeInto(model, layout, node, x, &k);
  return k;
}

/// [m], [m/s] Position and velocity of the point Q of `node` (p_BcmQ_B from its c.g., node
/// axes; a point mass is its own point) in the per-node state `s`, inertial. The quaternion
/// is normalized first: a state carried across phases is unit only to rounding.
inline void CalcPointMotion(const Node& node, const NodeInitialState& s,
                            const Eigen::Vector3d& p_BcmQ_B, Eigen::Vector3d* p_IQ_I,
                            Eigen::Vector3d* v_IQ_I) {
  if (node.kind == Node::Kind::kPointMass) {
    *p_IQ_I = s.p_IBcm_I;
    *v_IQ_I = s.v_IBcm_I;
    return;
  }
  const Eigen::Matrix3d R_IB = s.q_IB.normalized().toRotationMatrix();
  *p_IQ_I = s.p_IBcm_I + R_IB * p_BcmQ_B;
  *v_IQ_I = s.v_IBcm_I + R_IB * s.w_IB_B.cross(p_BcmQ_B);
}

}  // namespace drogue::core::multibody
