#pragma once
/// @file
/// A lone decelerator for the apparent-mass tests: the benchmark pair's decelerator moving
/// alone in an ideal fluid at rest (no loads, no gravity, tether never taut) by the engine's
/// Kirchhoff equations (WriteKirchhoffDeceleratorDerivative, core/multibody/
/// kirchhoff_decelerator.h) with a test's apparent-mass model, and its initial state. The
/// state is the pair's 26 numbers (bench::PairStateIndex); the forebody, far away and
/// unloaded, moves freely.

#include <Eigen/Geometry>

#include "core/multibody/kirchhoff_decelerator.h"
#include "core/models/rigid_body_dynamics.h"
#include "tests/benchmarks/tethered_pair_case.h"

namespace drogue::core::test {

/// Constant apparent mass (a fully inflated canopy), for tests of the Kirchhoff terms.
struct ConstantApparentMass {
  double axial_mass{0.0}, transverse_mass{0.0}, axial_inertia{0.0}, transverse_inertia{0.0};
  template <typename T>
  multibody::ApparentMass<T> Calc(double) const {
    multibody::ApparentMass<T> a;
    a.axial_mass = T(axial_mass);
    a.transverse_mass = T(transverse_mass);
    a.axial_inertia = T(axial_inertia);
    a.transverse_inertia = T(transverse_inertia);
    return a;
  }
};

/// The decelerator alone with the apparent-mass model `AddedMass` (a type with
/// `template <typename T> ApparentMass<T> Calc(double t) const`).
template <class AddedMass>
class LoneDeceleratorSystem {
 public:
  using State = bench::PairState;
  explicit LoneDeceleratorSystem(const AddedMass& added)
      : parameters_(bench::TetheredPairParameters()), added_(added),
        forebody_(parameters_.forebody) {
    parameters_.g_I = Eigen::Vector3d::Zero();
  }
  const bench::PairParameters& parameters() const { return parameters_; }

  template <typename T>
  void CalcDerivative(double t, const Eigen::Matrix<T, bench::PairStateIndex::kSize, 1>& x,
                      Eigen::Matrix<T, bench::PairStateIndex::kSize, 1>* xdot) const {
    using Idx = bench::PairStateIndex;
    const models::ForceTorqueAboutCm<T> none;
    models::WriteRigidBodyDerivative(forebody_, models::UnpackRigidBody<T>(x, Idx::kForebody), none, xdot,
                             Idx::kForebody);
    multibody::KirchhoffDecelerator d;
    d.mass = parameters_.decelerator.mass;
    d.axial_inertia = parameters_.decelerator.axial_inertia;
    d.transverse_inertia = parameters_.decelerator.transverse_inertia;
    multibody::WriteKirchhoffDeceleratorDerivative(d, models::UnpackRigidBody<T>(x, Idx::kDecelerator), none,
                                        added_.template Calc<T>(t), xdot, Idx::kDecelerator);
  }
  void operator()(double t, const State& x, State& xdot) const { CalcDerivative(t, x, &xdot); }
  void Project(State* x) const {
    models::NormalizeQuaternionAt(x, bench::PairStateIndex::kForebody);
    models::NormalizeQuaternionAt(x, bench::PairStateIndex::kDecelerator);
  }

 private:
  bench::PairParameters parameters_;
  AddedMass added_;
  models::RigidBodyModel forebody_;
};

template <class AddedMass>
LoneDeceleratorSystem<AddedMass> LoneDecelerator(const AddedMass& added) {
  return LoneDeceleratorSystem<AddedMass>(added);
}

/// The pair's initial state with the decelerator at attitude q_IP, velocity v_P [m/s] (its
/// axes) and rates w_IP_P [rad/s]; the forebody is far away and irrelevant.
inline bench::PairState LoneDeceleratorState(const Eigen::Quaterniond& q_IP,
                                             const Eigen::Vector3d& v_P,
                                             const Eigen::Vector3d& w_IP_P) {
  using Idx = bench::PairStateIndex;
  bench::PairState x = bench::TetheredPairInitialState();
  x.segment<3>(Idx::kVpx) = q_IP.toRotationMatrix() * v_P;
  x(Idx::kQp0) = q_IP.w();
  x.segment<3>(Idx::kQp0 + 1) = q_IP.vec();
  x.segment<3>(Idx::kWpx) = w_IP_P;
  return x;
}

}  // namespace drogue::core::test
