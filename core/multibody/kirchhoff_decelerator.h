#pragma once
/// @file
/// The 1974 decelerator's equations of motion in Kirchhoff form, its axes, about its c.g. Po:
/// an axisymmetric rigid body (mass m, principal moments IXPB, IYPB) with the apparent mass
/// and inertias of the air it carries (core/models/added_mass.h, through ApparentMass). With
/// M = m + diag(MPL, MPS, MPS), J = diag(IXPB, IYPB, IYPB) + J_a and v_B its velocity
/// relative to the air:
///   M v̇_B = F_B − ω × (M v_B) − Ṁ v_B,
///   J ω̇   = τ_B − ω × (J ω) − v_B × (M v_B) − J̇ ω,
/// and the inertial c.g. acceleration is R_IP (v̇_B + ω × v_B). Gravity acts on the physical
/// mass only (it is in F_B). With the coupling block (ApparentMass::coupled) the impulse gains
/// its c terms and the 6×6 system is solved (core/models/coupled_added_mass.h).

#include <Eigen/Core>

#include "core/models/coupled_added_mass.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::multibody {

/// Apparent mass and inertia of the decelerator at one instant, decelerator axes.
template <typename T>
struct ApparentMass {
  T axial_mass{0.0};            ///< [kg] (1974: MPAL)
  T transverse_mass{0.0};       ///< [kg] (1974: MPAS)
  T axial_inertia{0.0};         ///< [kg m²] added to IXPB
  T transverse_inertia{0.0};    ///< [kg m²] added to IYPB
  /// In a wind (moving_air): the fluid's momentum moves with the air, so Kirchhoff's
  /// equations take the velocity of Po relative to it, v_air_P (P axes), and the air's own
  /// acceleration along the path, wind_rate_P = R_PI dw/dt [m/s²] (zero in a steady wind).
  bool moving_air = false;
  models::Vector3<T> v_air_P = models::Vector3<T>::Zero();
  models::Vector3<T> wind_rate_P = models::Vector3<T>::Zero();
  T axial_mass_rate{0.0};       ///< [kg/s]
  T transverse_mass_rate{0.0};  ///< [kg/s]
  T axial_inertia_rate{0.0};    ///< [kg m²/s]
  T transverse_inertia_rate{0.0};  ///< [kg m²/s]
  /// [kg m] MPAS·d, the lateral added mass times its distance d ahead of Po along X_pb: the
  /// v–ω coupling block of the mass matrix, P_B += c·(ω × e_x), H_B += c·(e_x × v_B). Read
  /// only when `coupled` (otherwise the matrix is diagonal, as the listing's).
  T lateral_moment{0.0};
  T lateral_moment_rate{0.0};  ///< [kg m/s] its time rate
  bool coupled = false;  ///< whether the coupling block is present
};

/// The rigid part of the 1974 decelerator: mass and principal moments about Po.
struct KirchhoffDecelerator {
  double mass = 1.0;                ///< [kg] (1974: XMP)
  double axial_inertia = 1.0;       ///< [kg m²] about X_pb (1974: IXPB at T0)
  double transverse_inertia = 1.0;  ///< [kg m²] about Y_pb = Z_pb (1974: IYPB at T0)
};

/// Writes the decelerator's 13 state rates at `xdot[o]` from its kinematics `dc`, the
/// resultant `total` about Po (its axes; gravity included) and its apparent mass `a`.
template <typename T, typename Derived>
void WriteKirchhoffDeceleratorDerivative(const KirchhoffDecelerator& d,
                                         const models::RigidBodyKinematics<T>& dc,
                                         const models::ForceTorqueAboutCm<T>& total,
                                         const ApparentMass<T>& a,
                                         Eigen::MatrixBase<Derived>* xdot, int o) {
  using RIdx = models::RigidBodyStateIndex;
  Eigen::MatrixBase<Derived>& out = *xdot;
  const models::DeceleratorKinematics<T> P = models::AsDecelerator(dc);
  out.template segment<3>(o + RIdx::kPx) = P.v_IPo_I;
  out.template segment<4>(o + RIdx::kQ0) = models::CalcQuaternionRate(P.q_IP, P.w_IP_P);
  const models::Vector3<T>& w = P.w_IP_P;
  // v_B: the Kirchhoff equations' velocity, relative to the fluid (v_IPo_P in still air).
  const models::Vector3<T> v_B = a.moving_air ? a.v_air_P : P.v_IPo_P();
  const models::Vector3<T> M(d.mass + a.axial_mass, d.mass + a.transverse_mass,
                     d.mass + a.transverse_mass);
  const models::Vector3<T> M_dot(a.axial_mass_rate, a.transverse_mass_rate, a.transverse_mass_rate);
  const models::Vector3<T> J(d.axial_inertia + a.axial_inertia,
                     d.transverse_inertia + a.transverse_inertia,
                     d.transverse_inertia + a.transverse_inertia);
  const models::Vector3<T> J_dot(a.axial_inertia_rate, a.transverse_inertia_rate,
                         a.transverse_inertia_rate);
  if (a.coupled) {
    // In a wind, as in the diagonal form below: the momentum m v + M_a (v − w) + c·(ω × e_x)
    // balanced in the air's frame, where the body's mass alone feels −m ẇ (at Po: no moment;
    // the air's own pressure gradient drives the carried air), and v̇ = R_IP (u̇ + ω × u) + ẇ.
    models::ForceTorqueAboutCm<T> loads = total;
    if (a.moving_air) loads.f_B -= d.mass * a.wind_rate_P;
    const models::DeceleratorAccelerations<T> acc = models::CalcCoupledDeceleratorAccelerations(
        M, M_dot, J, J_dot, a.lateral_moment, a.lateral_moment_rate, v_B, w, loads);
    models::Vector3<T> vdot_P = acc.vdot_B + w.cross(v_B);
    if (a.moving_air) vdot_P += a.wind_rate_P;
    out.template segment<3>(o + RIdx::kVx) = P.R_IP * vdot_P;
    out.template segment<3>(o + RIdx::kWx) = acc.wdot;
    return;
  }
  const models::Vector3<T> P_B = M.cwiseProduct(v_B);  // fluid + body momentum
  const models::Vector3<T> H_B = J.cwiseProduct(w);
  const models::Vector3<T> wdot =
      (total.tau_Bcm_B - w.cross(H_B) - v_B.cross(P_B) - J_dot.cwiseProduct(w))
          .cwiseQuotient(J);
  out.template segment<3>(o + RIdx::kWx) = wdot;
  if (!a.moving_air) {
    const models::Vector3<T> vdot_B =
        (total.f_B - w.cross(P_B) - M_dot.cwiseProduct(v_B)).cwiseQuotient(M);
    out.template segment<3>(o + RIdx::kVx) = P.R_IP * (vdot_B + w.cross(v_B));
  } else {
    // Momentum m v + M_a (v − w): with u = v − w in P axes, M u̇ = f − ω × (M u) − Ṁ u
    // − m ẇ_P, and the body's acceleration is R_IP (u̇ + ω × u) + ẇ.
    const models::Vector3<T> udot_B =
        (total.f_B - w.cross(P_B) - M_dot.cwiseProduct(v_B) - d.mass * a.wind_rate_P)
            .cwiseQuotient(M);
    out.template segment<3>(o + RIdx::kVx) = P.R_IP * (udot_B + w.cross(v_B) + a.wind_rate_P);
  }
}

}  // namespace drogue::core::multibody
