#pragma once
/// @file
/// The decelerator's Kirchhoff equations with the v–ω coupling block of its lateral added
/// mass (AddedMassTerms::coupling). The lateral added mass MPAS rides at the canopy c.m., a
/// distance d ahead of Po along X_pb; its kinetic energy ½·MPAS·[(v_y + d·ω_z)² +
/// (v_z − d·ω_y)²] gives, with c = MPAS·d, the impulse (decelerator axes, about Po)
///
///   P_B = M∘v_B + c·(ω × e_x) = M∘v_B + c·(0, ω_z, −ω_y),
///   H_B = J∘ω   + c·(e_x × v_B) = J∘ω + c·(0, −v_z, v_y),
///
/// (the c·d = MPAS·d² part of H_B is already in J's IYPB). The equations
///   d/dt P_B + ω × P_B = F_B,   d/dt H_B + ω × H_B + v_B × P_B = τ_B,
/// with d/dt(M ν) = M ν̇ + Ṁ ν (Ṁ, J̇, ċ zero unless the rates are on) separate into the
/// axial pair (v_x, ω_x) and two 2×2 blocks, (v_y, ω_z) and (v_z, ω_y), each with
/// determinant M_s·J_t − c² ≥ m·MPAS·d² > 0 (J_t ⊇ MPAS·d², M_s ⊇ m + MPAS): solved in
/// closed form (no pivoting: Jet-clean).

#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::models {

/// Impulse of body plus fluid, decelerator axes about Po.
template <typename T>
struct DeceleratorImpulse {
  Vector3<T> P_B;  ///< [kg m/s] linear
  Vector3<T> H_B;  ///< [kg m²/s] angular, about Po
};

/// The impulse for mass diagonal M [kg], inertia diagonal J [kg m²] about Po, coupling
/// c = MPAS·d [kg m], air-relative velocity v_B [m/s] and rates w [rad/s] (decelerator axes).
template <typename T>
DeceleratorImpulse<T> CalcDeceleratorImpulse(const Vector3<T>& M, const Vector3<T>& J,
                                             const T& c, const Vector3<T>& v_B,
                                             const Vector3<T>& w) {
  DeceleratorImpulse<T> h;
  h.P_B = M.cwiseProduct(v_B) + Vector3<T>(T(0.0), c * w.z(), -c * w.y());
  h.H_B = J.cwiseProduct(w) + Vector3<T>(T(0.0), -c * v_B.z(), c * v_B.y());
  return h;
}

/// v̇_B [m/s²] and ω̇ [rad/s²] of the decelerator, its axes.
template <typename T>
struct DeceleratorAccelerations {
  Vector3<T> vdot_B;
  Vector3<T> wdot;
};

/// Solves the coupled Kirchhoff equations above for the mass and inertia diagonals M, J and
/// their rates M_dot, J_dot, the coupling c and its rate c_dot, with the loads `total`
/// (force and torque about Po, decelerator axes).
template <typename T>
DeceleratorAccelerations<T> CalcCoupledDeceleratorAccelerations(
    const Vector3<T>& M, const Vector3<T>& M_dot, const Vector3<T>& J,
    const Vector3<T>& J_dot, const T& c, const T& c_dot, const Vector3<T>& v_B,
    const Vector3<T>& w, const ForceTorqueAboutCm<T>& total) {
  const DeceleratorImpulse<T> h = CalcDeceleratorImpulse(M, J, c, v_B, w);
  // The impulse's explicit time rate at fixed (v, ω): Ṁ∘v + ċ·(ω × e_x), J̇∘ω + ċ·(e_x × v).
  const DeceleratorImpulse<T> rate = CalcDeceleratorImpulse(M_dot, J_dot, c_dot, v_B, w);
  const Vector3<T> r_v = total.f_B - w.cross(h.P_B) - rate.P_B;
  const Vector3<T> r_w = total.tau_Bcm_B - w.cross(h.H_B) - v_B.cross(h.P_B) - rate.H_B;
  DeceleratorAccelerations<T> acc;
  acc.vdot_B.x() = r_v.x() / M.x();
  acc.wdot.x() = r_w.x() / J.x();
  // (v_y, ω_z): [M_y  c; c  J_z]·(v̇_y, ω̇_z) = (r_v.y, r_w.z).
  const T det_yz = M.y() * J.z() - c * c;
  acc.vdot_B.y() = (J.z() * r_v.y() - c * r_w.z()) / det_yz;
  acc.wdot.z() = (M.y() * r_w.z() - c * r_v.y()) / det_yz;
  // (v_z, ω_y): [M_z  −c; −c  J_y]·(v̇_z, ω̇_y) = (r_v.z, r_w.y).
  const T det_zy = M.z() * J.y() - c * c;
  acc.vdot_B.z() = (J.y() * r_v.z() + c * r_w.y()) / det_zy;
  acc.wdot.y() = (M.z() * r_w.y() + c * r_v.z()) / det_zy;
  return acc;
}

}  // namespace drogue::core::models
