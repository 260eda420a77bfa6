#pragma once
/// @file
/// The bare tethered pair of the speed benchmark (data/benchmarks/tethered_pair.toml; SI, Z up):
/// its parameters, its tether and its initial state, and the pair as a multibody::Model
/// (PairModel: the booster and the chute as rigid bodies, the tether as one kLinear link),
/// shared by the benchmarks and the pair tests.

#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "core/multibody/multibody_model.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::bench {

/// Element order of the pair's 26 states (node 0 the booster, node 1 the chute, 13 each).
struct PairStateIndex {
  static constexpr int kForebody = 0;
  static constexpr int kDecelerator = models::RigidBodyStateIndex::kSize;
  static constexpr int kSize = 2 * models::RigidBodyStateIndex::kSize;
  static constexpr int kPx = kForebody + models::RigidBodyStateIndex::kPx;
  static constexpr int kVx = kForebody + models::RigidBodyStateIndex::kVx;
  static constexpr int kQ0 = kForebody + models::RigidBodyStateIndex::kQ0;
  static constexpr int kWx = kForebody + models::RigidBodyStateIndex::kWx;
  static constexpr int kPpx = kDecelerator + models::RigidBodyStateIndex::kPx;
  static constexpr int kVpx = kDecelerator + models::RigidBodyStateIndex::kVx;
  static constexpr int kQp0 = kDecelerator + models::RigidBodyStateIndex::kQ0;
  static constexpr int kWpx = kDecelerator + models::RigidBodyStateIndex::kWx;
};
template <typename T>
using PairStateOf = Eigen::Matrix<T, PairStateIndex::kSize, 1>;
using PairState = PairStateOf<double>;

/// A decelerator given as a general rigid body: full inertia, attachment anywhere.
struct GeneralDecelerator {
  Eigen::Matrix3d I_Po_P{Eigen::Matrix3d::Identity()};  ///< [kg m²] about its c.g. Po
  Eigen::Vector3d p_PoPc_P{Eigen::Vector3d::Zero()};    ///< [m] tether attachment from Po
};

/// The pair's constant data (the 1974 axisymmetric decelerator, or a general one).
struct PairParameters {
  models::RigidBodyParameters forebody;                       ///< p_BoBcm_B from O
  Eigen::Vector3d p_BoBt_B{Eigen::Vector3d::Zero()};  ///< [m] tether attachment from O
  struct {
    double mass = 1.0;                ///< [kg]
    double axial_inertia = 1.0;       ///< [kg m²] about X_pb
    double transverse_inertia = 1.0;  ///< [kg m²] about Y_pb = Z_pb
    double confluence_distance = 0.0; ///< [m] Po to Pc along X_pb
    std::optional<GeneralDecelerator> general;
  } decelerator;
  Eigen::Vector3d g_I{0.0, 0.0, -9.80665};  ///< [m/s²] uniform gravity (along Z only)
};

/// T = k (L − L0) + c L̇ (a multibody kLinear link).
struct LinearTether {
  double stiffness = 0.0;    ///< [N/m]
  double damping = 0.0;      ///< [N s/m]
  double rest_length = 1.0;  ///< [m]
};

inline PairParameters TetheredPairParameters() {
  PairParameters p;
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

inline LinearTether TetheredPairTether() { return LinearTether{1.5e6, 1e4, 2.0}; }

inline PairState TetheredPairInitialState() {
  using Idx = PairStateIndex;
  const double h = std::sqrt(0.5);
  PairState x;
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

/// The pair of `p` with tether `law` as a multibody model: the axisymmetric decelerator
/// divides by its principal moments (as the 1974 decelerator without apparent mass), a
/// general one moves as a general rigid body.
inline multibody::Model PairModel(const PairParameters& p, const LinearTether& law) {
  using namespace multibody;
  multibody::Model m;
  multibody::Node booster;
  booster.name = "booster";
  booster.mass_kg = p.forebody.mass;
  booster.I_Bcm_B = p.forebody.I_Bcm_B;
  multibody::Node chute;
  chute.name = "chute";
  chute.mass_kg = p.decelerator.mass;
  Eigen::Vector3d p_PoPc_P(p.decelerator.confluence_distance, 0.0, 0.0);
  if (p.decelerator.general) {
    chute.I_Bcm_B = p.decelerator.general->I_Po_P;
    p_PoPc_P = p.decelerator.general->p_PoPc_P;
  } else {
    chute.I_Bcm_B = Eigen::Vector3d(p.decelerator.axial_inertia, p.decelerator.transverse_inertia,
                                    p.decelerator.transverse_inertia)
                        .asDiagonal();
    chute.principal_axes_division = true;
  }
  m.nodes = {booster, chute};
  multibody::Link tether;
  tether.name = "tether";
  tether.a = multibody::LinkEnd{0, p.p_BoBt_B - p.forebody.p_BoBcm_B};
  tether.b = multibody::LinkEnd{1, p_PoPc_P};
  tether.law.form = multibody::LinkLaw::Form::kLinear;
  tether.law.stiffness_N_per_m = law.stiffness;
  tether.law.damping_Ns_per_m = law.damping;
  tether.law.rest_length_m = law.rest_length;
  m.links = {tether};
  // The pair's g_I = (0, 0, −g).
  m.gravity.law = models::GravityData::Law::kConstant;
  m.gravity.g = -p.g_I.z();
  return m;
}

}  // namespace drogue::core::bench
