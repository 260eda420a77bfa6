#pragma once
/// @file
/// The 1974 kinematics (report eq. 1–17), the one copy both formulations, the comparison and
/// the exact references use: the Euler sequence ψ about −Z, θ about −N, φ about X_b of the
/// forebody and the decelerator's (ψp, θp) with no roll; [C] = R_BI (eq. 4, the listing's CC),
/// [Cp] = R_PI (eq. 6, CCP), E (eq. 12–14: ω_B = E (ψ̇, θ̇, φ̇)), Ė·u, the decelerator's body
/// rates (eq. 15–17), the inverse maps, and the extraction of the angles from R_BI with its
/// convention at θ = ±90° (gimbal lock).
///
/// The matrices take sines and cosines, not angles, so that the caller chooses how they are
/// evaluated: the legacy port as the listing (SIN(SNGL(X)), Trig74), everything else with
/// std::sin/cos (or ceres' Jet overloads: the functions of sines are templated on the scalar).

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace drogue::core::models {

/// sin and cos as the 1974 listing evaluates them: SIN(SNGL(X)), i.e. in single precision
/// when `single_precision` (the 1974 default), else in double. For double only.
struct Trig74 {
  bool single_precision = true;
  double sin(double x) const {
    return single_precision ? static_cast<double>(std::sin(static_cast<float>(x))) : std::sin(x);
  }
  double cos(double x) const {
    return single_precision ? static_cast<double>(std::cos(static_cast<float>(x))) : std::cos(x);
  }
};

/// sin/cos of the three forebody Euler angles (1974: SPSI, CPSI, STHE, CTHE, SPHI, CPHI).
template <typename T>
struct EulerSines1974 {
  T spsi, cpsi, sthe, cthe, sphi, cphi;
};

/// sin/cos of the decelerator's two Euler angles (1974: SPSIP, CPSIP, STHEP, CTHEP).
template <typename T>
struct EulerSinesP1974 {
  T spsip, cpsip, sthep, cthep;
};

/// Sines of (ψ, θ, φ) [rad] with std::sin/cos (ceres' overloads for a Jet, by ADL).
template <typename T>
EulerSines1974<T> SinesOf1974(const T& psi, const T& theta, const T& phi) {
  using std::cos;
  using std::sin;
  return {sin(psi), cos(psi), sin(theta), cos(theta), sin(phi), cos(phi)};
}

/// Sines of (ψ, θ, φ) [rad] as the listing evaluates them (`trig`).
inline EulerSines1974<double> SinesOf1974(double psi, double theta, double phi,
                                          const Trig74& trig) {
  return {trig.sin(psi), trig.cos(psi), trig.sin(theta),
          trig.cos(theta), trig.sin(phi), trig.cos(phi)};
}

/// Sines of the decelerator's (ψp, θp) [rad] with std::sin/cos.
template <typename T>
EulerSinesP1974<T> SinesOfP1974(const T& psi_p, const T& theta_p) {
  using std::cos;
  using std::sin;
  return {sin(psi_p), cos(psi_p), sin(theta_p), cos(theta_p)};
}

/// Sines of the decelerator's (ψp, θp) [rad] as the listing evaluates them (`trig`).
inline EulerSinesP1974<double> SinesOfP1974(double psi_p, double theta_p, const Trig74& trig) {
  return {trig.sin(psi_p), trig.cos(psi_p), trig.sin(theta_p), trig.cos(theta_p)};
}

/// [C] of eq. (4): inertial → forebody body components (R_BI).
template <typename T>
Eigen::Matrix<T, 3, 3> CalcC(const EulerSines1974<T>& s) {
  Eigen::Matrix<T, 3, 3> c;
  c << s.cpsi * s.cthe, -s.spsi * s.cthe, s.sthe,
      -s.cpsi * s.sthe * s.sphi + s.spsi * s.cphi, s.spsi * s.sthe * s.sphi + s.cpsi * s.cphi,
      s.cthe * s.sphi,
      -s.cpsi * s.sthe * s.cphi - s.spsi * s.sphi, s.spsi * s.sthe * s.cphi - s.cpsi * s.sphi,
      s.cthe * s.cphi;
  return c;
}

/// [Cp] of eq. (6): inertial → decelerator body components (R_PI). Its first row is the
/// decelerator's X axis in inertial axes.
template <typename T>
Eigen::Matrix<T, 3, 3> CalcCp(const EulerSinesP1974<T>& s) {
  Eigen::Matrix<T, 3, 3> c;
  c << s.cpsip * s.cthep, -s.spsip * s.cthep, s.sthep,
      s.spsip, s.cpsip, T(0.0),
      -s.cpsip * s.sthep, s.spsip * s.sthep, s.cthep;
  return c;
}

/// ∂[Cp]/∂ψp.
template <typename T>
Eigen::Matrix<T, 3, 3> CalcDCpDpsi(const EulerSinesP1974<T>& s) {
  Eigen::Matrix<T, 3, 3> c;
  c << -s.spsip * s.cthep, -s.cpsip * s.cthep, T(0.0),
      s.cpsip, -s.spsip, T(0.0),
      s.spsip * s.sthep, s.cpsip * s.sthep, T(0.0);
  return c;
}

/// ∂[Cp]/∂θp.
template <typename T>
Eigen::Matrix<T, 3, 3> CalcDCpDtheta(const EulerSinesP1974<T>& s) {
  Eigen::Matrix<T, 3, 3> c;
  c << -s.cpsip * s.sthep, s.spsip * s.sthep, s.cthep,
      T(0.0), T(0.0), T(0.0),
      -s.cpsip * s.cthep, s.spsip * s.cthep, -s.sthep;
  return c;
}

/// E of eq. (12)–(14): w_IB_B = E (ψ̇, θ̇, φ̇). Its transpose maps body torques to the
/// generalized torques of the Euler coordinates (eq. 139–141).
template <typename T>
Eigen::Matrix<T, 3, 3> CalcE(const EulerSines1974<T>& s) {
  Eigen::Matrix<T, 3, 3> e;
  e << -s.sthe, T(0.0), T(1.0),
      -s.cthe * s.sphi, -s.cphi, T(0.0),
      -s.cthe * s.cphi, s.sphi, T(0.0);
  return e;
}

/// Generalized torques Eᵀ τ of a body-axis torque tau_B about O [N·m]: (Qψ, Qθ, Qφ) of
/// eq. (139)–(141).
template <typename T>
Eigen::Matrix<T, 3, 1> GeneralizedTorques(const EulerSines1974<T>& s,
                                          const Eigen::Matrix<T, 3, 1>& tau_B) {
  return CalcE(s).transpose() * tau_B;
}

/// Ė (ψ̇, θ̇, φ̇): the part of ω̇_B that does not depend on the Euler accelerations,
/// ω̇_B = E ü + Ė u with u = `rates` [rad/s].
template <typename T>
Eigen::Matrix<T, 3, 1> CalcEdotTimesRates(const EulerSines1974<T>& s,
                                          const Eigen::Matrix<T, 3, 1>& rates) {
  const T psid = rates.x(), thed = rates.y(), phid = rates.z();
  return Eigen::Matrix<T, 3, 1>(
      -psid * s.cthe * thed,
      psid * s.sthe * thed * s.sphi - psid * s.cthe * s.cphi * phid + thed * s.sphi * phid,
      psid * s.sthe * thed * s.cphi + psid * s.cthe * s.sphi * phid + thed * s.cphi * phid);
}

/// Euler rates from body rates w_IB_B [rad/s] (E⁻¹, the listing's initialisation). Singular
/// at cos θ = 0, where the 1974 program cannot start; see EulerRatesFromBodyRates1974 for
/// the convention at gimbal lock.
template <typename T>
Eigen::Matrix<T, 3, 1> EulerRatesFromBodyRates(const EulerSines1974<T>& s,
                                               const Eigen::Matrix<T, 3, 1>& w_IB_B) {
  const T psid = -(w_IB_B.y() * s.sphi + w_IB_B.z() * s.cphi) / s.cthe;
  const T thed = -w_IB_B.y() * s.cphi + w_IB_B.z() * s.sphi;
  const T phid = w_IB_B.x() + psid * s.sthe;
  return Eigen::Matrix<T, 3, 1>(psid, thed, phid);
}

/// The decelerator's body rates w_IP_P = (−ψ̇p sθp, −θ̇p, −ψ̇p cθp) (eq. 15–17, no roll).
template <typename T>
Eigen::Matrix<T, 3, 1> DeceleratorBodyRates(const EulerSinesP1974<T>& s, const T& psi_p_dot,
                                            const T& theta_p_dot) {
  return Eigen::Matrix<T, 3, 1>(-psi_p_dot * s.sthep, -theta_p_dot, -psi_p_dot * s.cthep);
}

// ---------------------------------------------------------------------------------------
// Angles ↔ attitude (double: the output rows, initial states and comparisons).
// ---------------------------------------------------------------------------------------

/// The 1974 Euler angles (ψ, θ, φ) [rad] of eq. 1–4.
struct EulerAngles1974 {
  double psi = 0, theta = 0, phi = 0;
};

/// Cosine of θ below which the extraction treats the attitude as θ = ±90° (gimbal lock):
/// there ψ and φ are not unique; the convention is φ = 0 and ψ from C21, C22. Chosen at
/// 1e-10 (an angle of 1e-10 rad from vertical): above it atan2 of C11, C12 (or C23, C33),
/// which are cos θ times a unit vector, keeps ~6 significant digits.
inline constexpr double kGimbalLockCosine = 1e-10;

/// Sines of the angles with std::sin/cos.
inline EulerSines1974<double> SinesOf1974(const EulerAngles1974& a) {
  return SinesOf1974(a.psi, a.theta, a.phi);
}

/// [C] of eq. (4) (R_BI: inertial components to body components) from the 1974 angles.
inline Eigen::Matrix3d RotationBIFrom1974(const EulerAngles1974& angles) {
  return CalcC(SinesOf1974(angles));
}

/// The 1974 angles from R_BI = [C]: θ = asin(C13), ψ = atan2(−C12, C11),
/// φ = atan2(C23, C33); at gimbal lock (cos θ < kGimbalLockCosine) φ = 0 and
/// ψ = atan2(C21, C22) (θ = +90°: C21 = sin(ψ−φ); θ = −90°: sin(ψ+φ)).
inline EulerAngles1974 ExtractEulerAngles1974(const Eigen::Matrix3d& R_BI) {
  EulerAngles1974 a;
  a.theta = std::asin(std::clamp(R_BI(0, 2), -1.0, 1.0));
  if (std::hypot(R_BI(0, 0), R_BI(0, 1)) < kGimbalLockCosine) {
    a.phi = 0.0;
    a.psi = std::atan2(R_BI(1, 0), R_BI(1, 1));
  } else {
    a.psi = std::atan2(-R_BI(0, 1), R_BI(0, 0));
    a.phi = std::atan2(R_BI(1, 2), R_BI(2, 2));
  }
  return a;
}

/// `angle` shifted by whole turns to lie within π of `near`; untouched (bit for bit, the
/// sign of a zero included) when no turn is needed.
inline double NearestTurn(double angle, double near) {
  constexpr double kTurn = 2.0 * 3.14159265358979323846;
  const double turns = std::round((angle - near) / kTurn);
  return turns == 0.0 ? angle : angle - kTurn * turns;
}

/// The 1974 angles of R_BI on the branch nearest `near` (the previous output row's, or the
/// case's initial angles): of the two solutions (ψ, θ, φ) and (ψ + π, π − θ, φ + π), each
/// angle shifted by whole turns to within π of near's, the one with the smaller sum of
/// squared differences. So θ passes ±90° continuously, as the legacy's integrated θ does,
/// and ψ, φ are unwrapped. At gimbal lock only ψ ∓ φ is defined: φ stays at near's φ.
inline EulerAngles1974 ExtractEulerAnglesNear1974(const Eigen::Matrix3d& R_BI,
                                                  const EulerAngles1974& near) {
  constexpr double kPi = 3.14159265358979323846;
  EulerAngles1974 a = ExtractEulerAngles1974(R_BI);
  if (std::hypot(R_BI(0, 0), R_BI(0, 1)) < kGimbalLockCosine) {
    // θ = +90°: ψ − φ is the extracted ψ; θ = −90°: ψ + φ is.
    a.phi = near.phi;
    a.psi += a.theta > 0 ? near.phi : -near.phi;
    a.psi = NearestTurn(a.psi, near.psi);
    a.theta = NearestTurn(a.theta, near.theta);
    return a;
  }
  const auto place = [&](double psi, double theta, double phi, double* cost) {
    EulerAngles1974 b{NearestTurn(psi, near.psi), NearestTurn(theta, near.theta),
                      NearestTurn(phi, near.phi)};
    const double dpsi = b.psi - near.psi, dthe = b.theta - near.theta, dphi = b.phi - near.phi;
    *cost = dpsi * dpsi + dthe * dthe + dphi * dphi;
    return b;
  };
  double cost_a = 0, cost_b = 0;
  const EulerAngles1974 first = place(a.psi, a.theta, a.phi, &cost_a);
  const EulerAngles1974 second = place(a.psi + kPi, kPi - a.theta, a.phi + kPi, &cost_b);
  return cost_b < cost_a ? second : first;
}

/// Euler rates (ψ̇, θ̇, φ̇) [rad/s] from body rates w_IB_B, with the sines `s` of the angles
/// ExtractEulerAngles1974 gave; at gimbal lock its convention φ ≡ 0 gives φ̇ = 0,
/// ψ̇ = −ω_x sin θ (θ̇ is regular there).
inline Eigen::Vector3d EulerRatesFromBodyRates1974(const EulerSines1974<double>& s,
                                                   const Eigen::Vector3d& w_IB_B) {
  if (std::abs(s.cthe) < kGimbalLockCosine) {
    return Eigen::Vector3d(-w_IB_B.x() * s.sthe, -w_IB_B.y() * s.cphi + w_IB_B.z() * s.sphi,
                           0.0);
  }
  return EulerRatesFromBodyRates(s, w_IB_B);
}

/// As above, from the angles (sines by std::sin/cos).
inline Eigen::Vector3d EulerRatesFromBodyRates1974(const EulerAngles1974& angles,
                                                   const Eigen::Vector3d& w_IB_B) {
  return EulerRatesFromBodyRates1974(SinesOf1974(angles), w_IB_B);
}

/// The decelerator's 1974 angles (ψp, θp) [rad].
struct DeceleratorAngles1974 {
  double psi_p = 0, theta_p = 0;
};

/// (ψp, θp) from the decelerator's X axis in inertial axes, x_P_I = R_IP e_x = the first
/// row of [Cp] = (cψp cθp, −sψp cθp, sθp).
inline DeceleratorAngles1974 ExtractDeceleratorAngles1974(const Eigen::Vector3d& x_P_I) {
  DeceleratorAngles1974 a;
  a.theta_p = std::asin(std::clamp(x_P_I.z(), -1.0, 1.0));
  a.psi_p = std::atan2(-x_P_I.y(), x_P_I.x());
  return a;
}

/// (ψp, θp) on the branch nearest `near`, as ExtractEulerAnglesNear1974: of (ψp, θp) and
/// (ψp + π, π − θp), each shifted by whole turns to within π of near's, the nearer; at the
/// vertical (ψp undefined) ψp stays at near's.
inline DeceleratorAngles1974 ExtractDeceleratorAnglesNear1974(const Eigen::Vector3d& x_P_I,
                                                              const DeceleratorAngles1974& near) {
  constexpr double kPi = 3.14159265358979323846;
  const DeceleratorAngles1974 a = ExtractDeceleratorAngles1974(x_P_I);
  if (std::hypot(x_P_I.x(), x_P_I.y()) < kGimbalLockCosine) {
    return {near.psi_p, NearestTurn(a.theta_p, near.theta_p)};
  }
  const DeceleratorAngles1974 first{NearestTurn(a.psi_p, near.psi_p),
                                    NearestTurn(a.theta_p, near.theta_p)};
  const DeceleratorAngles1974 second{NearestTurn(a.psi_p + kPi, near.psi_p),
                                     NearestTurn(kPi - a.theta_p, near.theta_p)};
  const auto cost = [&](const DeceleratorAngles1974& b) {
    const double dpsi = b.psi_p - near.psi_p, dthe = b.theta_p - near.theta_p;
    return dpsi * dpsi + dthe * dthe;
  };
  return cost(second) < cost(first) ? second : first;
}

/// (ψ̇p, θ̇p) [rad/s] from the axis and its rate x_P_dot_I = R_IP (w_IP_P × e_x); NaN at
/// gimbal lock (cos θp < kGimbalLockCosine), where ψ̇p is undefined.
inline Eigen::Vector2d DeceleratorRatesFromAxis1974(const Eigen::Vector3d& x_P_I,
                                                    const Eigen::Vector3d& x_P_dot_I) {
  const double horizontal2 = x_P_I.x() * x_P_I.x() + x_P_I.y() * x_P_I.y();
  if (!(horizontal2 > kGimbalLockCosine * kGimbalLockCosine)) {
    return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return Eigen::Vector2d((x_P_I.y() * x_P_dot_I.x() - x_P_I.x() * x_P_dot_I.y()) / horizontal2,
                         x_P_dot_I.z() / std::sqrt(horizontal2));
}

}  // namespace drogue::core::models
