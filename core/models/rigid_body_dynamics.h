#pragma once
/// @file
/// Newton–Euler equations of one rigid body about its centre of mass, with a unit-quaternion
/// attitude, templated on the scalar so that ceres::Jet<double, N> yields exact Jacobians.
///
/// Conventions (docs/conventions.md §1):
/// - q_IB maps body components to inertial ones, v_I = R_IB v_B; scalar first (Q0..Q3) only
///   where the state is flattened.
/// - w_IB_B is B's angular velocity in I, expressed in B.
/// - The inertia tensor about the c.g. follows the 1974 report: its kinetic energy carries
///   −[Iyz ωy ωz + Ixz ωx ωz + Ixy ωx ωy], so the tensor is
///   [[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]] (see InertiaTensorFrom1974()).
///
/// The per-body state is 13 numbers, element order fixed by RigidBodyStateIndex.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/Cholesky>

#include "core/models/scalar_part.h"

namespace drogue::core::models {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// Element order of one rigid body's flattened state (13 numbers).
struct RigidBodyStateIndex {
  static constexpr int kPx = 0;   ///< p_IBcm_I x [m]: c.g. position from the inertial origin
  static constexpr int kVx = 3;   ///< v_IBcm_I x [m/s]: c.g. velocity in I
  static constexpr int kQ0 = 6;   ///< q_IB scalar part; kQ0+1..3 = vector part (x, y, z)
  static constexpr int kWx = 10;  ///< w_IB_B x [rad/s]
  static constexpr int kSize = 13;
};

template <typename T>
using RigidBodyState = Eigen::Matrix<T, RigidBodyStateIndex::kSize, 1>;

/// The 1974 inertia tensor about the c.g. from moments and products (report convention:
/// products enter with a minus sign). [kg m²]
inline Eigen::Matrix3d InertiaTensorFrom1974(double ixx, double iyy, double izz, double ixy,
                                             double ixz, double iyz) {
  Eigen::Matrix3d I;
  I << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
  return I;
}

/// Immutable mass properties of one rigid body.
struct RigidBodyParameters {
  double mass{1.0};                                      ///< [kg] (1974: XM / XMP)
  Eigen::Matrix3d I_Bcm_B{Eigen::Matrix3d::Identity()};  ///< [kg m²] inertia about c.g., body axes
  Eigen::Vector3d p_BoBcm_B{Eigen::Vector3d::Zero()};    ///< [m] c.g. from reference point O
                                                         ///< (1974: XBAR, YBAR, ZBAR)
};

/// Mass properties with the derived quantities the derivative needs, computed once
/// (Pinocchio's model/data split: this is the immutable model).
class RigidBodyModel {
 public:
  RigidBodyModel() : RigidBodyModel(RigidBodyParameters{}) {}
  explicit RigidBodyModel(const RigidBodyParameters& parameters)
      : parameters_(parameters),
        // The inertia is constant and symmetric positive definite: its inverse is formed once
        // from an LDLT solve (not a per-call inversion), so the hot path is one 3×3 product.
        I_inverse_(parameters.I_Bcm_B.ldlt().solve(Eigen::Matrix3d::Identity())) {}
  const RigidBodyParameters& parameters() const { return parameters_; }
  double mass() const { return parameters_.mass; }
  const Eigen::Matrix3d& I_Bcm_B() const { return parameters_.I_Bcm_B; }
  const Eigen::Matrix3d& I_Bcm_B_inverse() const { return I_inverse_; }
  const Eigen::Vector3d& p_BoBcm_B() const { return parameters_.p_BoBcm_B; }

 private:
  RigidBodyParameters parameters_;
  Eigen::Matrix3d I_inverse_;
};

/// A load on a body: a force applied at a body-fixed point Q plus a free couple, both in body
/// axes. Q is measured from the body's reference point (O for the forebody, the c.g. Po for
/// the decelerator). As in RigidBodyKinematics, B names whichever body the load acts on and Bo
/// its reference point: for the decelerator p_BoQ_B reads p_PoQ_P.
template <typename T>
struct BodyLoad {
  Vector3<T> f_B{Vector3<T>::Zero()};        ///< [N] force at Q, body axes
  Vector3<T> tau_B{Vector3<T>::Zero()};      ///< [N m] free couple, body axes
  Eigen::Vector3d p_BoQ_B{Eigen::Vector3d::Zero()};  ///< [m] application point from Bo
};

/// Sum of forces and moment about the c.g., the form the equations of motion take.
template <typename T>
struct ForceTorqueAboutCm {
  Vector3<T> f_B{Vector3<T>::Zero()};        ///< [N] resultant force, body axes
  Vector3<T> tau_Bcm_B{Vector3<T>::Zero()};  ///< [N m] moment about the c.g., body axes

  /// Adds a force f_B applied at a point Q with p_BcmQ_B from the c.g.
  template <typename Vf, typename Vp>
  void AddForceAt(const Vf& f, const Vp& p_BcmQ_B) {
    f_B += f;
    tau_Bcm_B += p_BcmQ_B.cross(f);
  }
  /// Adds a BodyLoad whose point is measured from Bo, given p_BoBcm_B.
  void Add(const BodyLoad<T>& load, const Eigen::Vector3d& p_BoBcm_B) {
    const Vector3<T> p_BcmQ_B = (load.p_BoQ_B - p_BoBcm_B).template cast<T>();
    AddForceAt(load.f_B, p_BcmQ_B);
    tau_Bcm_B += load.tau_B;
  }
};

/// R_IB of a quaternion that need not be exactly unit: R = rotation of q/|q|, using the
/// homogeneous form (entries divided by |q|²) so no square root is taken. The integrators
/// renormalize q after every step and stage values stay within O(h) of unit length, so
/// |q|² ≥ 0.25 always holds and the division is safe.
template <typename T>
Matrix3<T> RotationMatrixFromQuaternion(const Eigen::Quaternion<T>& q) {
  const T n = q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z();
  const T s = T(2.0) / n;
  const T xx = s * q.x() * q.x(), yy = s * q.y() * q.y(), zz = s * q.z() * q.z();
  const T xy = s * q.x() * q.y(), xz = s * q.x() * q.z(), yz = s * q.y() * q.z();
  const T wx = s * q.w() * q.x(), wy = s * q.w() * q.y(), wz = s * q.w() * q.z();
  Matrix3<T> R;
  R << T(1.0) - (yy + zz), xy - wz, xz + wy,
       xy + wz, T(1.0) - (xx + zz), yz - wx,
       xz - wy, yz + wx, T(1.0) - (xx + yy);
  return R;
}

/// Quaternion kinematics q̇_IB = ½ q_IB ⊗ (0, w_IB_B), returned as (Q0..Q3) scalar first.
template <typename T>
Eigen::Matrix<T, 4, 1> CalcQuaternionRate(const Eigen::Quaternion<T>& q_IB,
                                          const Vector3<T>& w_IB_B) {
  Eigen::Matrix<T, 4, 1> qdot;
  const T h(0.5);
  qdot(0) = -h * (q_IB.x() * w_IB_B.x() + q_IB.y() * w_IB_B.y() + q_IB.z() * w_IB_B.z());
  qdot(1) = h * (q_IB.w() * w_IB_B.x() + q_IB.y() * w_IB_B.z() - q_IB.z() * w_IB_B.y());
  qdot(2) = h * (q_IB.w() * w_IB_B.y() + q_IB.z() * w_IB_B.x() - q_IB.x() * w_IB_B.z());
  qdot(3) = h * (q_IB.w() * w_IB_B.z() + q_IB.x() * w_IB_B.y() - q_IB.y() * w_IB_B.x());
  return qdot;
}

/// Euler's equation about the c.g.: ẇ_IB_B = I⁻¹ (τ − ω × I ω).
template <typename T>
Vector3<T> CalcAngularAcceleration(const RigidBodyModel& model, const Vector3<T>& w_IB_B,
                                   const Vector3<T>& tau_Bcm_B) {
  const Vector3<T> h_B = model.I_Bcm_B() * w_IB_B;  // angular momentum about c.g., body axes
  const Vector3<T> rhs = tau_Bcm_B - w_IB_B.cross(h_B);
  return model.I_Bcm_B_inverse() * rhs;
}

/// Euler's equation in principal axes by division, ω̇ = (τ − ω × (J ∘ ω)) ./ J, with the
/// principal moments J [kg m²]: the form of the 1974 pair's plain decelerator
/// and of a multibody node with principal_axes_division, which must agree
/// bit for bit (CalcAngularAcceleration's product with the inverse rounds differently).
template <typename T>
Vector3<T> CalcPrincipalAngularAcceleration(const Eigen::Vector3d& J, const Vector3<T>& w_IB_B,
                                            const Vector3<T>& tau_Bcm_B) {
  const Vector3<T> h = J.cwiseProduct(w_IB_B).template cast<T>();
  const Vector3<T> rhs = tau_Bcm_B - w_IB_B.cross(h);
  return rhs.cwiseQuotient(J.template cast<T>());
}

/// Kinematic quantities of one body unpacked from its 13-state (computed once per call).
template <typename T>
struct RigidBodyKinematics {
  Vector3<T> p_IBcm_I;        ///< [m]
  Vector3<T> v_IBcm_I;        ///< [m/s]
  Eigen::Quaternion<T> q_IB;  ///< as stored (unit to integration accuracy)
  Matrix3<T> R_IB;            ///< rotation of q_IB/|q_IB|
  Vector3<T> w_IB_B;          ///< [rad/s]

  /// Position of a body point Q given p_BcmQ_B (from the c.g.), inertial.
  template <typename V>
  Vector3<T> PointPosition(const V& p_BcmQ_B) const {
    return p_IBcm_I + R_IB * p_BcmQ_B;
  }
  /// Velocity of a body point Q given p_BcmQ_B (from the c.g.), inertial.
  template <typename V>
  Vector3<T> PointVelocity(const V& p_BcmQ_B) const {
    return v_IBcm_I + R_IB * w_IB_B.cross(p_BcmQ_B);
  }
};

/// The decelerator's kinematics under its own names (docs/conventions.md §3: frame P, c.g. Po).
/// RigidBodyKinematics calls the body it describes B, whichever body that is; this is a view
/// of one unpacked at CaseMultibodyIndex::kDeceleratorState (references: nothing is copied, and
/// the kinematics viewed must outlive it).
template <typename T>
struct DeceleratorKinematics {
  const Vector3<T>& p_IPo_I;          ///< [m] the c.g. Po
  const Vector3<T>& v_IPo_I;          ///< [m/s]
  const Eigen::Quaternion<T>& q_IP;   ///< as stored
  const Matrix3<T>& R_IP;             ///< rotation of q_IP/|q_IP|
  const Vector3<T>& w_IP_P;           ///< [rad/s]
  /// [m/s] Po's velocity in decelerator axes, R_PI v_IPo_I (its x: the 1974 XPBD).
  Vector3<T> v_IPo_P() const { return R_IP.transpose() * v_IPo_I; }
};

template <typename T>
DeceleratorKinematics<T> AsDecelerator(const RigidBodyKinematics<T>& k) {
  return {k.p_IBcm_I, k.v_IBcm_I, k.q_IB, k.R_IB, k.w_IB_B};
}
template <typename T>
DeceleratorKinematics<T> AsDecelerator(const RigidBodyKinematics<T>&&) = delete;  // dangling

/// Unpacks the 13 state elements starting at `x[offset]` into *k (in place: no copy of the
/// kinematics).
template <typename T, typename Derived>
void UnpackRigidBodyInto(const Eigen::MatrixBase<Derived>& x, int offset,
                         RigidBodyKinematics<T>* k) {
  using Idx = RigidBodyStateIndex;
  k->p_IBcm_I = x.template segment<3>(offset + Idx::kPx);
  k->v_IBcm_I = x.template segment<3>(offset + Idx::kVx);
  k->q_IB = Eigen::Quaternion<T>(x(offset + Idx::kQ0), x(offset + Idx::kQ0 + 1),
                                 x(offset + Idx::kQ0 + 2), x(offset + Idx::kQ0 + 3));
  k->R_IB = RotationMatrixFromQuaternion(k->q_IB);
  k->w_IB_B = x.template segment<3>(offset + Idx::kWx);
}

/// The 13 state elements starting at `x[offset]`, unpacked.
template <typename T, typename Derived>
RigidBodyKinematics<T> UnpackRigidBody(const Eigen::MatrixBase<Derived>& x, int offset) {
  RigidBodyKinematics<T> k;
  UnpackRigidBodyInto(x, offset, &k);
  return k;
}

/// Writes ẋ of one rigid body (13 elements at `xdot[offset]`) given its kinematics and the
/// resultant force/moment about the c.g. in body axes (gravity included by the caller).
template <typename T, typename Derived>
void WriteRigidBodyDerivative(const RigidBodyModel& model, const RigidBodyKinematics<T>& k,
                              const ForceTorqueAboutCm<T>& loads,
                              Eigen::MatrixBase<Derived>* xdot, int offset) {
  using Idx = RigidBodyStateIndex;
  Eigen::MatrixBase<Derived>& d = *xdot;
  d.template segment<3>(offset + Idx::kPx) = k.v_IBcm_I;
  d.template segment<3>(offset + Idx::kVx) = (k.R_IB * loads.f_B) / model.mass();
  d.template segment<4>(offset + Idx::kQ0) = CalcQuaternionRate(k.q_IB, k.w_IB_B);
  d.template segment<3>(offset + Idx::kWx) =
      CalcAngularAcceleration(model, k.w_IB_B, loads.tau_Bcm_B);
}

/// As above with the mass properties at T (a sensitivity run's Jets: mass, I_Bcm_B and its
/// inverse), in the same operations: with their values a RigidBodyModel's, the same digits.
template <typename T, typename Derived>
void WriteRigidBodyDerivative(const T& mass, const Matrix3<T>& I_Bcm_B,
                              const Matrix3<T>& I_Bcm_B_inverse, const RigidBodyKinematics<T>& k,
                              const ForceTorqueAboutCm<T>& loads,
                              Eigen::MatrixBase<Derived>* xdot, int offset) {
  using Idx = RigidBodyStateIndex;
  Eigen::MatrixBase<Derived>& d = *xdot;
  d.template segment<3>(offset + Idx::kPx) = k.v_IBcm_I;
  d.template segment<3>(offset + Idx::kVx) = (k.R_IB * loads.f_B) / mass;
  d.template segment<4>(offset + Idx::kQ0) = CalcQuaternionRate(k.q_IB, k.w_IB_B);
  const Vector3<T> h_B = I_Bcm_B * k.w_IB_B;  // as CalcAngularAcceleration
  const Vector3<T> rhs = loads.tau_Bcm_B - k.w_IB_B.cross(h_B);
  d.template segment<3>(offset + Idx::kWx) = I_Bcm_B_inverse * rhs;
}

/// Renormalizes the quaternion stored at `x[offset + kQ0]` (projection onto |q| = 1 after an
/// integration step; see core/numerics/integrators.h for why projection was chosen), for any
/// scalar (a ceres::Jet state's derivatives are projected with it).
template <typename Derived>
void NormalizeQuaternionAt(Eigen::MatrixBase<Derived>* x, int offset) {
  using std::sqrt;
  using Scalar = typename Derived::Scalar;
  auto q = x->template segment<4>(offset + RigidBodyStateIndex::kQ0);
  const Scalar n2 = q.squaredNorm();
  // guard: a zero quaternion is left for the caller to reject
  if (ScalarPart(n2) > 0.0) q /= sqrt(n2);
}

}  // namespace drogue::core::models
