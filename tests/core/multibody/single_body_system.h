#pragma once
/// @file
/// A single rigid body for the rigid-body tests: core/models/rigid_body_dynamics.h's
/// equations (the ones every multibody rigid body moves by) with a test's loads type
///   template <typename T>
///   void CalcLoads(double t, const RigidBodyKinematics<T>& body,
///                  const RigidBodyKinematics<T>* unused /* nullptr */,
///                  BodyLoad<T>* load, BodyLoad<T>* unused_load) const;
/// (a force at a point from Bo plus a couple, body axes) and uniform gravity g_I.

#include <Eigen/Core>

#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::test {

using RigidBodyStated = models::RigidBodyState<double>;

/// No loads beyond gravity (vacuum).
struct NoExternalLoads {
  template <typename T>
  void CalcLoads(double, const models::RigidBodyKinematics<T>&, const models::RigidBodyKinematics<T>*,
                 models::BodyLoad<T>*, models::BodyLoad<T>*) const {}
};

/// One rigid body under gravity and a test's loads, moved by the engine's rigid-body
/// equations (WriteRigidBodyDerivative): the NESC single-body check cases and the
/// rigid-body tests.
template <class Loads = NoExternalLoads>
class SingleBodySystem {
 public:
  using State = RigidBodyStated;
  static constexpr int kSize = models::RigidBodyStateIndex::kSize;

  SingleBodySystem(const models::RigidBodyParameters& body, const Eigen::Vector3d& g_I,
                   const Loads& loads = Loads{})
      : body_(body), g_I_(g_I), loads_(loads) {}

  const models::RigidBodyModel& body() const { return body_; }

  template <typename T>
  void CalcDerivative(double t, const models::RigidBodyState<T>& x, models::RigidBodyState<T>* xdot) const {
    const models::RigidBodyKinematics<T> k = models::UnpackRigidBody<T>(x, 0);
    models::BodyLoad<T> load, unused;
    loads_.CalcLoads(t, k, static_cast<const models::RigidBodyKinematics<T>*>(nullptr), &load, &unused);
    models::ForceTorqueAboutCm<T> total;
    total.f_B = k.R_IB.transpose() * (body_.mass() * g_I_).template cast<T>();
    total.Add(load, body_.p_BoBcm_B());
    models::WriteRigidBodyDerivative(body_, k, total, xdot, 0);
  }

  void operator()(double t, const State& x, State& xdot) const { CalcDerivative(t, x, &xdot); }
  void Project(State* x) const { models::NormalizeQuaternionAt(x, 0); }

  /// Rotational kinetic energy ½ ωᵀ I ω [J].
  double CalcRotationalEnergy(const State& x) const {
    const Eigen::Vector3d w = x.segment<3>(models::RigidBodyStateIndex::kWx);
    return 0.5 * w.dot(body_.I_Bcm_B() * w);
  }
  /// Angular momentum about the c.g., inertial axes [kg m²/s].
  Eigen::Vector3d CalcAngularMomentumAboutCm(const State& x) const {
    const auto k = models::UnpackRigidBody<double>(x, 0);
    return k.R_IB * (body_.I_Bcm_B() * k.w_IB_B);
  }

 private:
  models::RigidBodyModel body_;
  Eigen::Vector3d g_I_;
  Loads loads_;
};


}  // namespace drogue::core::test
