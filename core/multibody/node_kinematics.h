#pragma once
/// @file
/// One node's kinematics unpacked from the flattened multibody state (StateLayout): a rigid
/// body's RigidBodyKinematics with R_BI formed once, or a point mass's position and velocity.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/multibody/multibody_model.h"
#include "core/multibody/state_layout.h"
#include "core/quaternion/rigid_body_dynamics.h"

namespace drogue::core::multibody {

/// Kinematics of one node at one evaluation.
template <typename T>
struct NodeKinematics {
  bool rigid = true;
  /// Rigid body: all of it; point mass: p_IBcm_I and v_IBcm_I only (the point's p, v).
  RigidBodyKinematics<T> body;
  Matrix3<T> R_BI;  ///< rigid body: R_IB transposed (inertial → body axes)

  /// [m] Position of the node point Q given p_BcmQ_B (a point mass is its own point).
  Vector3<T> PointPosition(const Eigen::Vector3d& p_BcmQ_B) const {
    if (!rigid) return body.p_IBcm_I;
    return body.PointPosition(Vector3<T>(p_BcmQ_B.template cast<T>()));
  }
  /// [m/s] Velocity of the node point Q given p_BcmQ_B.
  Vector3<T> PointVelocity(const Eigen::Vector3d& p_BcmQ_B) const {
    if (!rigid) return body.v_IBcm_I;
    return body.PointVelocity(Vector3<T>(p_BcmQ_B.template cast<T>()));
  }
  /// An inertial vector in the node's axes (body axes; a point mass's are inertial).
  Vector3<T> ToNodeAxes(const Vector3<T>& v_I) const {
    if (!rigid) return v_I;
    return R_BI * v_I;
  }
};

/// Unpacks node `node` of `model` from x (at layout.offset(node)).
template <typename T, typename Derived>
NodeKinematics<T> UnpackNode(const Model& model, const StateLayout& layout, int node,
                             const Eigen::MatrixBase<Derived>& x) {
  NodeKinematics<T> k;
  const int o = layout.offset(node);
  k.rigid = model.nodes[static_cast<std::size_t>(node)].kind == Node::Kind::kRigidBody;
  if (k.rigid) {
    k.body = UnpackRigidBody<T>(x, o);
    k.R_BI = k.body.R_IB.transpose();
  } else {
    k.body.p_IBcm_I = x.template segment<3>(o + PointMassStateIndex::kPx);
    k.body.v_IBcm_I = x.template segment<3>(o + PointMassStateIndex::kVx);
  }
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
