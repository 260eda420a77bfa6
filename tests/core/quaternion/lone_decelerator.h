#pragma once
/// @file
/// A lone decelerator for the apparent-mass tests: the benchmark pair without gravity and
/// with a tether that is never taut, so the decelerator moves alone in an ideal fluid at
/// rest (no loads), and its initial state.

#include <Eigen/Geometry>

#include "core/quaternion/tethered_system.h"
#include "tests/benchmarks/tethered_pair_case.h"

namespace drogue::core::test {

/// The pair system with the apparent-mass model `added`, no gravity, tether never taut.
template <class AddedMass>
TetheredSystem<LinearTetherLaw, NoExternalLoads, AddedMass> LoneDecelerator(
    const AddedMass& added) {
  TetheredSystemParameters p = bench::TetheredPairParameters();
  p.g_I = Eigen::Vector3d::Zero();
  LinearTetherLaw law = bench::TetheredPairTether();
  law.rest_length = 1e6;  // never taut
  return TetheredSystem<LinearTetherLaw, NoExternalLoads, AddedMass>(p, law, NoExternalLoads{},
                                                                      added);
}

/// The pair's initial state with the decelerator at attitude q_IP, velocity v_P [m/s] (its
/// axes) and rates w_IP_P [rad/s]; the forebody is far away and irrelevant.
inline TetheredStated LoneDeceleratorState(const Eigen::Quaterniond& q_IP,
                                           const Eigen::Vector3d& v_P,
                                           const Eigen::Vector3d& w_IP_P) {
  using Idx = TetheredStateIndex;
  TetheredStated x = bench::TetheredPairInitialState();
  x.segment<3>(Idx::kVpx) = q_IP.toRotationMatrix() * v_P;
  x(Idx::kQp0) = q_IP.w();
  x.segment<3>(Idx::kQp0 + 1) = q_IP.vec();
  x.segment<3>(Idx::kWpx) = w_IP_P;
  return x;
}

}  // namespace drogue::core::test
