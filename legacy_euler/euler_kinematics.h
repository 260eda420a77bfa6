#pragma once
/// @file
/// The 1974 Euler sequence (report eq. 1–17): ψ about −Z, θ about −N, φ about X_b, and the
/// decelerator's (ψp, θp) with no roll. [C] (the listing's CC) maps inertial components to
/// body components; its transpose maps back.

#include <cmath>

#include <Eigen/Dense>

namespace drogue::legacy_euler {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

/// sin and cos as the listing evaluates them: SIN(SNGL(X)), i.e. in single precision when
/// `single_precision` (the 1974 default), else in double.
struct Trig74 {
  bool single_precision = true;
  double sin(double x) const {
    return single_precision ? static_cast<double>(std::sin(static_cast<float>(x))) : std::sin(x);
  }
  double cos(double x) const {
    return single_precision ? static_cast<double>(std::cos(static_cast<float>(x))) : std::cos(x);
  }
};

/// sin/cos of the three forebody Euler angles.
struct EulerSines {
  double spsi, cpsi, sthe, cthe, sphi, cphi;
};

/// sin/cos of the decelerator's two Euler angles.
struct EulerSinesP {
  double spsip, cpsip, sthep, cthep;
};

/// [C] of eq. (4): inertial → forebody body components (R_BI).
inline Matrix3 CalcC(const EulerSines& s) {
  Matrix3 c;
  c << s.cpsi * s.cthe, -s.spsi * s.cthe, s.sthe,
      -s.cpsi * s.sthe * s.sphi + s.spsi * s.cphi, s.spsi * s.sthe * s.sphi + s.cpsi * s.cphi,
      s.cthe * s.sphi,
      -s.cpsi * s.sthe * s.cphi - s.spsi * s.sphi, s.spsi * s.sthe * s.cphi - s.cpsi * s.sphi,
      s.cthe * s.cphi;
  return c;
}

/// [Cp] of eq. (6): inertial → decelerator body components (R_PI).
inline Matrix3 CalcCp(const EulerSinesP& s) {
  Matrix3 c;
  c << s.cpsip * s.cthep, -s.spsip * s.cthep, s.sthep,
      s.spsip, s.cpsip, 0.0,
      -s.cpsip * s.sthep, s.spsip * s.sthep, s.cthep;
  return c;
}

/// ∂[Cp]/∂ψp.
inline Matrix3 CalcDCpDpsi(const EulerSinesP& s) {
  Matrix3 c;
  c << -s.spsip * s.cthep, -s.cpsip * s.cthep, 0.0,
      s.cpsip, -s.spsip, 0.0,
      s.spsip * s.sthep, s.cpsip * s.sthep, 0.0;
  return c;
}

/// ∂[Cp]/∂θp.
inline Matrix3 CalcDCpDtheta(const EulerSinesP& s) {
  Matrix3 c;
  c << -s.cpsip * s.sthep, s.spsip * s.sthep, s.cthep,
      0.0, 0.0, 0.0,
      -s.cpsip * s.cthep, s.spsip * s.cthep, -s.sthep;
  return c;
}

/// E of eq. (12)–(14): ω_B = E (ψ̇, θ̇, φ̇).
inline Matrix3 CalcE(const EulerSines& s) {
  Matrix3 e;
  e << -s.sthe, 0.0, 1.0,
      -s.cthe * s.sphi, -s.cphi, 0.0,
      -s.cthe * s.cphi, s.sphi, 0.0;
  return e;
}

/// Ė (ψ̇, θ̇, φ̇): the part of ω̇_B that does not depend on the Euler accelerations.
inline Vector3 CalcEdotTimesRates(const EulerSines& s, const Vector3& rates) {
  const double psid = rates.x(), thed = rates.y(), phid = rates.z();
  return Vector3(-psid * s.cthe * thed,
                 psid * s.sthe * thed * s.sphi - psid * s.cthe * s.cphi * phid +
                     thed * s.sphi * phid,
                 psid * s.sthe * thed * s.cphi + psid * s.cthe * s.sphi * phid +
                     thed * s.cphi * phid);
}

/// Euler rates from body rates (inverse of eq. 12–14; the listing's initialisation).
/// Singular at cos θ = 0, where the 1974 program cannot start.
inline Vector3 EulerRatesFromBodyRates(const EulerSines& s, const Vector3& w_B) {
  const double psid = -(w_B.y() * s.sphi + w_B.z() * s.cphi) / s.cthe;
  const double thed = -w_B.y() * s.cphi + w_B.z() * s.sphi;
  const double phid = w_B.x() + psid * s.sthe;
  return Vector3(psid, thed, phid);
}

}  // namespace drogue::legacy_euler
