#pragma once
/// @file
/// Exact Jacobians of the full-physics quaternion right-hand side of a Case
/// (core/quaternion/quaternion_model.h) through ceres::Jet, and the modes of its tangent-space Jacobian.
///
/// Spaces (docs/conventions.md §5):
/// - raw: ∂ẋ/∂x, n × n with n = 26 (pair) or 13 (forebody alone), each quaternion as its four
///   components Q0..Q3 (the multibody state's order, CaseMultibodyIndex);
/// - tangent: m × m with m = 24 or 12; per body, in this order, δp_I (3), δv_I (3), δθ_B (3),
///   δω_B (3), the attitude perturbed on the right, q = q̄ ⊗ exp(δθ/2). The attitude rows are
///   δθ̇ = 2·vec(q⁻¹ ⊗ q̇)(x̄ ⊕ δ) − ω̄ − ω̄ × δθ (to first order; derivation in
///   CalcTangentJacobian), so for this model's q̇ = ½ q ⊗ ω they read δθ̇ = δω − ω̄ × δθ.
///   Modes and eigenvalues are taken here.
///
/// All evaluations read the inflation latch of the run state given (run.inflation: e.g. a
/// run's RunSummary::final_inflation_state), record table-edge clamping in
/// run.clamp, and use the time t given: during growth (t < TINF) SP, SPD, MPAL … follow t.

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/multibody/multibody_system.h"
#include "core/quaternion/quaternion_model.h"

namespace drogue::core::quaternion {

using multibody::VectorX;

/// Elements of the tangent space per body: δp, δv, δθ, δω.
inline constexpr int kTangentPerBody = 12;

/// The state size (26 or 13) and tangent size (24 or 12) of the model.
int StateSize(const multibody::QuaternionModel& m);
int TangentSize(const multibody::QuaternionModel& m);

/// ẋ = f(t, x; p) of the case for any scalar T, x in the raw layout (StateSize elements).
/// With p = CaseParametersOf(m) and T = double it is the derivative RunQuaternion integrates.
template <typename T>
multibody::VectorX<T> CalcCaseDerivative(const multibody::QuaternionModel& m, QuaternionRunState& run, double t,
                              const multibody::VectorX<T>& x, const multibody::CaseParameters<T>& p) {
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(m, run));
  multibody::VectorX<T> out;
  system.CalcDerivative(t, x, p, &out);
  return out;
}

/// ẋ at the case's parameters, double.
Eigen::VectorXd CalcCaseDerivative(const multibody::QuaternionModel& m, QuaternionRunState& run, double t,
                                   const Eigen::VectorXd& x);

/// ∂ẋ/∂x, raw space (n × n), exact (ceres::Jet).
Eigen::MatrixXd CalcRawStateJacobian(const multibody::QuaternionModel& m, QuaternionRunState& run, double t,
                                     const Eigen::VectorXd& x);

/// ∂ẋ/∂p (n × kCaseParameterCount; columns tether_stiffness_scale, tether_damping_ratio) at p,
/// exact. Only the v̇ and ω̇ rows can be non-zero, so it is also ∂δ̇/∂p in the tangent space.
Eigen::MatrixXd CalcParameterJacobian(const multibody::QuaternionModel& m, QuaternionRunState& run,
                                      double t, const Eigen::VectorXd& x,
                                      const multibody::CaseParameters<double>& p);

/// x̄ ⊕ δ: positions, velocities and rates add; each attitude q̄ ⊗ (1, δθ/2)/√(1 + |δθ|²/4),
/// which agrees with q̄ ⊗ exp(δθ/2) to first order (all a first derivative sees) and needs no
/// guard at δθ = 0. x̄ raw (n), δ tangent (m).
template <typename T>
multibody::VectorX<T> RetractState(const Eigen::VectorXd& x_bar, const multibody::VectorX<T>& delta) {
  using std::sqrt;
  using RIdx = models::RigidBodyStateIndex;
  const int bodies = static_cast<int>(x_bar.size()) / RIdx::kSize;
  multibody::VectorX<T> y(x_bar.size());
  for (int b = 0; b < bodies; ++b) {
    const int o = b * RIdx::kSize, d = b * kTangentPerBody;
    for (int i = 0; i < 3; ++i) {
      y(o + RIdx::kPx + i) = x_bar(o + RIdx::kPx + i) + delta(d + i);
      y(o + RIdx::kVx + i) = x_bar(o + RIdx::kVx + i) + delta(d + 3 + i);
      y(o + RIdx::kWx + i) = x_bar(o + RIdx::kWx + i) + delta(d + 9 + i);
    }
    const Eigen::Quaternion<T> q_bar(T(x_bar(o + RIdx::kQ0)), T(x_bar(o + RIdx::kQ0 + 1)),
                                     T(x_bar(o + RIdx::kQ0 + 2)), T(x_bar(o + RIdx::kQ0 + 3)));
    const T h0 = 0.5 * delta(d + 6), h1 = 0.5 * delta(d + 7), h2 = 0.5 * delta(d + 8);
    const T inv_norm = 1.0 / sqrt(1.0 + h0 * h0 + h1 * h1 + h2 * h2);
    const Eigen::Quaternion<T> e(inv_norm, h0 * inv_norm, h1 * inv_norm, h2 * inv_norm);
    const Eigen::Quaternion<T> q = q_bar * e;
    y(o + RIdx::kQ0) = q.w();
    y(o + RIdx::kQ0 + 1) = q.x();
    y(o + RIdx::kQ0 + 2) = q.y();
    y(o + RIdx::kQ0 + 3) = q.z();
  }
  return y;
}

/// The tangent rate τ(y) of ẋ at a raw state y: per body (ṗ, v̇, 2·vec(q⁻¹ ⊗ q̇), ω̇) (m
/// elements). The attitude part is the body rate the derivative's q̇ encodes.
template <typename T>
multibody::VectorX<T> TangentRate(const multibody::VectorX<T>& y, const multibody::VectorX<T>& ydot) {
  using RIdx = models::RigidBodyStateIndex;
  const int bodies = static_cast<int>(y.size()) / RIdx::kSize;
  multibody::VectorX<T> tau(bodies * kTangentPerBody);
  for (int b = 0; b < bodies; ++b) {
    const int o = b * RIdx::kSize, d = b * kTangentPerBody;
    for (int i = 0; i < 3; ++i) {
      tau(d + i) = ydot(o + RIdx::kPx + i);
      tau(d + 3 + i) = ydot(o + RIdx::kVx + i);
      tau(d + 9 + i) = ydot(o + RIdx::kWx + i);
    }
    const Eigen::Quaternion<T> q(y(o + RIdx::kQ0), y(o + RIdx::kQ0 + 1), y(o + RIdx::kQ0 + 2),
                                 y(o + RIdx::kQ0 + 3));
    const Eigen::Quaternion<T> qdot(ydot(o + RIdx::kQ0), ydot(o + RIdx::kQ0 + 1),
                                    ydot(o + RIdx::kQ0 + 2), ydot(o + RIdx::kQ0 + 3));
    // q⁻¹ = q*/|q|²; |q|² ≥ ~1 for any state the integrator produces (projected to unit).
    const T n2 = q.squaredNorm();
    const Eigen::Quaternion<T> r = q.conjugate() * qdot;
    tau(d + 6) = 2.0 * r.x() / n2;
    tau(d + 7) = 2.0 * r.y() / n2;
    tau(d + 8) = 2.0 * r.z() / n2;
  }
  return tau;
}

/// The tangent-space Jacobian A (m × m) at (t, x̄): δ̇ = A δ for the frozen-time linearization
/// about x̄ (x̄ raw, unit quaternions), exact (ceres::Jet).
Eigen::MatrixXd CalcTangentJacobian(const multibody::QuaternionModel& m, QuaternionRunState& run, double t,
                                    const Eigen::VectorXd& x);

/// One eigenvalue of a tangent Jacobian; an oscillatory pair is reported once (Im λ > 0).
struct Mode {
  double real = 0;           ///< [1/s] Re λ
  double imag = 0;           ///< [rad/s] Im λ (≥ 0)
  double frequency = 0;      ///< [Hz] damped frequency Im λ / 2π
  double natural_frequency = 0;  ///< [Hz] |λ| / 2π
  double damping_ratio = 0;  ///< [-] −Re λ / |λ| (0 for λ = 0)
  bool oscillatory = false;  ///< Im λ > 0
  /// [-] |u · δp_BtPc| / |δp_BtPc| of the eigenvector: 1 when the mode only stretches the
  /// tether, 0 when the confluence point moves across the line (or not at all) relative to
  /// the attachment. NaN when no tether geometry was given.
  double tether_stretch_share = std::numeric_limits<double>::quiet_NaN();
};

/// The tether line in the tangent space at a pair state: G = ∂p_BtPc_I/∂δ (3 × 24) [m per
/// tangent unit] and the unit vector u = p_BtPc_I/L.
struct TetherLineJacobian {
  Eigen::Matrix<double, 3, Eigen::Dynamic> G;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double length = 0;  ///< [m] L
};

/// Throws std::invalid_argument for a model without decelerator; exact (ceres::Jet). The
/// geometry alone: it reads no run state.
TetherLineJacobian CalcTetherLineJacobian(const multibody::QuaternionModel& m, const Eigen::VectorXd& x);

/// Eigenvalues of A as modes: oscillatory pairs first, by increasing frequency, then the real
/// eigenvalues by increasing Re λ. An eigenvalue counts as oscillatory when
/// Im λ > kOscillatoryImagTolerance·max(1, |λ|) (rounding leaves real eigenvalues of a real
/// matrix with |Im λ| ~ ε·‖A‖; 1e-9 relative is far above that and far below any physical
/// damped frequency of interest).
inline constexpr double kOscillatoryImagTolerance = 1e-9;
/// With `tether`, each mode's tether_stretch_share is filled from its eigenvector.
std::vector<Mode> CalcModes(const Eigen::MatrixXd& A, const TetherLineJacobian* tether = nullptr);

}  // namespace drogue::core::quaternion
