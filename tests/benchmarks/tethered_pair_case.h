#pragma once
/// @file
/// The bare tethered pair of the speed benchmark (data/benchmarks/tethered_pair.toml; SI, Z up): shared by
/// the benchmark and the tethered-system tests.

#include <cmath>

#include "core/quaternion/tethered_system.h"

namespace drogue::core::bench {

inline TetheredSystemParameters TetheredPairParameters() {
  TetheredSystemParameters p;
  p.forebody.mass = 65000.0;
  p.forebody.I_Bcm_B = Eigen::Vector3d(232000.0, 11577000.0, 11577000.0).asDiagonal();
  p.forebody.p_BoBcm_B = Eigen::Vector3d::Zero();  // the case gives points from the c.g.
  p.p_BoBt_B = Eigen::Vector3d(25.5, 0.0, 0.0);
  p.decelerator.mass = 400.0;
  p.decelerator.axial_inertia = 2400.0;
  p.decelerator.transverse_inertia = 51000.0;
  p.decelerator.confluence_distance = 19.5;
  p.g_I = Eigen::Vector3d(0.0, 0.0, -9.81);
  return p;
}

inline LinearTetherLaw TetheredPairTether() { return LinearTetherLaw{1.5e6, 1e4, 2.0}; }

inline TetheredStated TetheredPairInitialState() {
  using Idx = TetheredStateIndex;
  const double h = std::sqrt(0.5);
  TetheredStated x;
  x.segment<3>(Idx::kPx) << 0.0, 0.0, 3000.0;
  x.segment<3>(Idx::kVx) << 4.0, -1.5, -168.0;
  x.segment<4>(Idx::kQ0) << h, 0.0, -h, 0.0;  // body +x up
  x.segment<3>(Idx::kWx) << 0.05, 0.02, -0.03;
  x.segment<3>(Idx::kPpx) << 0.5, 0.2, 3047.5;
  x.segment<3>(Idx::kVpx) << 4.0, -1.5, -165.0;
  x.segment<4>(Idx::kQp0) << h, 0.0, h, 0.0;  // body +x down
  x.segment<3>(Idx::kWpx) << 0.2, 0.0, 0.1;
  return x;
}

}  // namespace drogue::core::bench
