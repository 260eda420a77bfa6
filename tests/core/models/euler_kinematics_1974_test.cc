#include "core/models/euler_kinematics_1974.h"

#include <Eigen/Geometry>
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using drogue::core::models::CalcC;
using drogue::core::models::CalcCp;
using drogue::core::models::CalcDCpDpsi;
using drogue::core::models::CalcDCpDtheta;
using drogue::core::models::CalcE;
using drogue::core::models::CalcEdotTimesRates;
using drogue::core::models::DeceleratorAngles1974;
using drogue::core::models::DeceleratorBodyRates;
using drogue::core::models::DeceleratorRatesFromAxis1974;
using drogue::core::models::EulerAngles1974;
using drogue::core::models::EulerRatesFromBodyRates;
using drogue::core::models::EulerRatesFromBodyRates1974;
using drogue::core::models::EulerSines1974;
using drogue::core::models::EulerSinesP1974;
using drogue::core::models::ExtractDeceleratorAngles1974;
using drogue::core::models::ExtractDeceleratorAnglesNear1974;
using drogue::core::models::ExtractEulerAngles1974;
using drogue::core::models::ExtractEulerAnglesNear1974;
using drogue::core::models::GeneralizedTorques;
using drogue::core::models::RotationBIFrom1974;
using drogue::core::models::SinesOf1974;
using drogue::core::models::SinesOfP1974;
using drogue::core::models::Trig74;

namespace drogue::core {
namespace {

using Jet = ceres::Jet<double, 1>;

/// Round-off of 3×3 products of unit-size sines: a few ulps.
constexpr double kIdentity = 1e-14;
/// Step of the central differences in time [s] with O(1) rates: truncation h² ≈ 1e-10,
/// round-off ε/h ≈ 1e-11.
constexpr double kStep = 1e-5;
/// What the central differences agree to with that step (truncation plus round-off).
constexpr double kCentralDifference = 1e-8;

const std::vector<EulerAngles1974>& Attitudes() {
  static const std::vector<EulerAngles1974> a = {
      {0.4, -1.2, -2.1}, {2.9, 0.3, 1.1}, {-0.7, 1.45, 0.2}, {1.3, -0.05, -3.0}};
  return a;
}

const Eigen::Vector3d kRates(0.8, -1.3, 2.1);  // (ψ̇, θ̇, φ̇) [rad/s]

Eigen::Vector3d Unskew(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

EulerAngles1974 Along(const EulerAngles1974& a, const Eigen::Vector3d& u, double t) {
  return {a.psi + u.x() * t, a.theta + u.y() * t, a.phi + u.z() * t};
}

TEST(EulerKinematics1974, CIsOrthonormalWithDeterminantOne) {
  for (const EulerAngles1974& a : Attitudes()) {
    const Eigen::Matrix3d c = RotationBIFrom1974(a);
    EXPECT_LT((c * c.transpose() - Eigen::Matrix3d::Identity()).norm(), kIdentity);
    EXPECT_NEAR(c.determinant(), 1.0, kIdentity);
    const Eigen::Matrix3d cp = CalcCp(SinesOfP1974(a.psi, a.theta));
    EXPECT_LT((cp * cp.transpose() - Eigen::Matrix3d::Identity()).norm(), kIdentity);
    EXPECT_NEAR(cp.determinant(), 1.0, kIdentity);
  }
}

TEST(EulerKinematics1974, CIsTheReportSequence) {
  // ψ about −Z, then θ about −N (the new Y), then φ about X_b: R_BI = Rx(φ)ᵀ Ry(−θ)ᵀ Rz(−ψ)ᵀ.
  for (const EulerAngles1974& a : Attitudes()) {
    const Eigen::Matrix3d R_IB =
        (Eigen::AngleAxisd(-a.psi, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-a.theta, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(a.phi, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    EXPECT_LT((RotationBIFrom1974(a) - R_IB.transpose()).norm(), kIdentity);
  }
}

TEST(EulerKinematics1974, ETimesEulerRatesIsTheBodyRateOfC) {
  // Ċ = −[ω_B]× C for C = R_BI, so ω_B = unskew(−Ċ Cᵀ) with Ċ by a central difference.
  for (const EulerAngles1974& a : Attitudes()) {
    const Eigen::Matrix3d c_dot = (RotationBIFrom1974(Along(a, kRates, kStep)) -
                                   RotationBIFrom1974(Along(a, kRates, -kStep))) /
                                  (2.0 * kStep);
    const Eigen::Vector3d w_fd = Unskew(-c_dot * RotationBIFrom1974(a).transpose());
    const Eigen::Vector3d w_B = CalcE(SinesOf1974(a)) * kRates;
    EXPECT_LT((w_B - w_fd).norm(), kCentralDifference) << a.theta;
    // The inverse map recovers the Euler rates.
    EXPECT_LT((EulerRatesFromBodyRates(SinesOf1974(a), w_B) - kRates).norm(), 1e-12);
    EXPECT_LT((EulerRatesFromBodyRates1974(a, w_B) - kRates).norm(), 1e-12);
  }
}

TEST(EulerKinematics1974, EdotTimesRatesIsTheTimeDerivativeOfE) {
  // Along ψ, θ, φ moving at the constant rates u, d/dt (E u) = Ė u.
  for (const EulerAngles1974& a : Attitudes()) {
    const Eigen::Vector3d fd = (CalcE(SinesOf1974(Along(a, kRates, kStep))) * kRates -
                                CalcE(SinesOf1974(Along(a, kRates, -kStep))) * kRates) /
                               (2.0 * kStep);
    const Eigen::Vector3d edot_u = CalcEdotTimesRates(SinesOf1974(a), kRates);
    EXPECT_LT((edot_u - fd).norm(), kCentralDifference) << a.theta;
    EXPECT_GT(edot_u.norm(), 0.1);  // not trivially zero
  }
}

TEST(EulerKinematics1974, DeceleratorMatricesAndRates) {
  for (const EulerAngles1974& a : Attitudes()) {
    const double psi_p = a.psi, theta_p = a.theta;
    const double psi_p_dot = kRates.x(), theta_p_dot = kRates.y();
    const auto cp = [&](double t) {
      return Eigen::Matrix3d(CalcCp(SinesOfP1974(psi_p + psi_p_dot * t,
                                                 theta_p + theta_p_dot * t)));
    };
    const EulerSinesP1974<double> s = SinesOfP1974(psi_p, theta_p);
    const Eigen::Matrix3d dpsi = (CalcCp(SinesOfP1974(psi_p + kStep, theta_p)) -
                                  CalcCp(SinesOfP1974(psi_p - kStep, theta_p))) / (2.0 * kStep);
    const Eigen::Matrix3d dthe = (CalcCp(SinesOfP1974(psi_p, theta_p + kStep)) -
                                  CalcCp(SinesOfP1974(psi_p, theta_p - kStep))) / (2.0 * kStep);
    EXPECT_LT((CalcDCpDpsi(s) - dpsi).norm(), kCentralDifference);
    EXPECT_LT((CalcDCpDtheta(s) - dthe).norm(), kCentralDifference);
    // w_IP_P = unskew(−Ċp Cpᵀ) (eq. 15–17).
    const Eigen::Matrix3d cp_dot = (cp(kStep) - cp(-kStep)) / (2.0 * kStep);
    const Eigen::Vector3d w_fd = Unskew(-cp_dot * cp(0.0).transpose());
    EXPECT_LT((DeceleratorBodyRates(s, psi_p_dot, theta_p_dot) - w_fd).norm(),
              kCentralDifference);
    // The axis and its rate give the angles and rates back.
    const Eigen::Vector3d x_P = cp(0.0).row(0).transpose();
    const Eigen::Vector3d x_P_dot = cp_dot.row(0).transpose();
    const DeceleratorAngles1974 back = ExtractDeceleratorAngles1974(x_P);
    EXPECT_NEAR(std::remainder(back.psi_p - psi_p, 2.0 * M_PI), 0.0, 1e-12);
    EXPECT_NEAR(back.theta_p, theta_p, 1e-12);
    const Eigen::Vector2d rates = DeceleratorRatesFromAxis1974(x_P, x_P_dot);
    EXPECT_NEAR(rates.x(), psi_p_dot, kCentralDifference);
    EXPECT_NEAR(rates.y(), theta_p_dot, kCentralDifference);
  }
}

TEST(EulerKinematics1974, GeneralizedTorquesArePowerConjugate) {
  // Qᵀ u = τ · ω: the generalized torques do the body torque's work along the Euler rates.
  const Eigen::Vector3d tau_B(3.0, -1.0, 0.5);
  for (const EulerAngles1974& a : Attitudes()) {
    const EulerSines1974<double> s = SinesOf1974(a);
    EXPECT_NEAR(GeneralizedTorques(s, tau_B).dot(kRates), tau_B.dot(CalcE(s) * kRates), 1e-13);
  }
}

TEST(EulerKinematics1974, ExtractionRoundTripsAndLocksAtVertical) {
  constexpr double kRoundTrip = 1e-13;  // a few ulps of O(1) angles through sin/cos/atan2
  for (double theta : {-1.2, -0.3, 0.0, 0.7, 1.5}) {
    const EulerAngles1974 in{0.4, theta, -2.1};
    const EulerAngles1974 out = ExtractEulerAngles1974(RotationBIFrom1974(in));
    EXPECT_NEAR(out.psi, in.psi, kRoundTrip);
    EXPECT_NEAR(out.theta, in.theta, 1e-12);  // asin near ±1 loses digits (θ = 1.5)
    EXPECT_NEAR(out.phi, in.phi, kRoundTrip);
  }
  // θ = ±90°: only ψ ∓ φ is defined; the convention reports φ = 0 and keeps the attitude.
  for (double sign : {1.0, -1.0}) {
    const EulerAngles1974 in{0.9, sign * M_PI / 2, 0.3};
    const Eigen::Matrix3d c = RotationBIFrom1974(in);
    const EulerAngles1974 lock = ExtractEulerAngles1974(c);
    EXPECT_NEAR(lock.theta, sign * M_PI / 2, 1e-7);  // asin(1 − ε): √ε resolution
    EXPECT_EQ(lock.phi, 0.0);
    EXPECT_NEAR(lock.psi, sign > 0 ? 0.6 : 1.2, kRoundTrip);
    EXPECT_LT((RotationBIFrom1974(lock) - c).norm(), kIdentity);
  }
  // Near ±90° (cos θ from 1e-12 to 1e-4, on both sides of kGimbalLockCosine) the angles are
  // ill-conditioned but the attitude they describe is kept, to the resolution of
  // θ = asin(C13) near ±1: sin θ = 1 − cos²θ/2 rounds to 1 for cos θ < √ε, so θ is off by
  // up to √(2ε) ≈ 2.1e-8 rad (and C by that times √2).
  constexpr double kAsinNearVertical = 3.5e-8;
  for (double sign : {1.0, -1.0}) {
    for (double offset : {1e-12, 1e-10, 1e-8, 1e-6, 1e-4}) {
      const Eigen::Matrix3d c = RotationBIFrom1974({0.9, sign * (M_PI / 2 - offset), 0.3});
      const Eigen::Matrix3d back = RotationBIFrom1974(ExtractEulerAngles1974(c));
      EXPECT_LT((back - c).norm(), kAsinNearVertical) << sign << " " << offset;
    }
  }
}

// A pitch-over through θ = 90° and on to 180° and beyond (the sample's booster passes
// vertical twice): the principal extraction turns θ back at 90° and jumps ψ, φ by 180°; the
// branch nearest the previous row follows the generating angles, unwrapped past ±180°, in
// any yaw and roll, and always describes the same attitude.
TEST(EulerKinematics1974, NearestBranchFollowsThePitchOverAndUnwraps) {
  constexpr double kRoundTrip = 1e-12;  // as above; θ near ±90° is held to kNearVertical
  constexpr double kNearVertical = 5e-8;  // asin(C13) near ±1 (see above)
  for (const EulerAngles1974 start : {EulerAngles1974{0.0, 0.0, 0.0},
                                      EulerAngles1974{0.4, -0.2, 1.1},
                                      EulerAngles1974{3.0, 0.1, -3.0}}) {
    EulerAngles1974 near = start;
    bool principal_jumped = false;
    for (int k = 1; k <= 400; ++k) {
      // θ from start to start + 4 rad (through +90° and past 180°), ψ, φ drifting past ±π.
      const EulerAngles1974 in{start.psi + 0.004 * k, start.theta + 0.01 * k,
                               start.phi - 0.006 * k};
      const Eigen::Matrix3d c = RotationBIFrom1974(in);
      const EulerAngles1974 out = ExtractEulerAnglesNear1974(c, near);
      const double tol = std::abs(std::cos(in.theta)) < 1e-3 ? 1e-4 : kRoundTrip * 10;
      EXPECT_NEAR(out.theta, in.theta, std::max(tol, kNearVertical)) << k;
      EXPECT_NEAR(out.psi, in.psi, tol) << k;
      EXPECT_NEAR(out.phi, in.phi, tol) << k;
      EXPECT_LT((RotationBIFrom1974(out) - c).norm(), kNearVertical) << k;
      const EulerAngles1974 p = ExtractEulerAngles1974(c);
      if (std::abs(p.theta - in.theta) > 1.0) principal_jumped = true;
      near = out;
    }
    EXPECT_TRUE(principal_jumped);  // the case the nearest branch is for
  }
  // At gimbal lock φ stays at the previous row's and ψ carries ψ ∓ φ.
  for (double sign : {1.0, -1.0}) {
    const EulerAngles1974 in{0.9, sign * M_PI / 2, 0.3};
    const Eigen::Matrix3d c = RotationBIFrom1974(in);
    const EulerAngles1974 out = ExtractEulerAnglesNear1974(c, {0.85, sign * 1.5, 0.3});
    EXPECT_EQ(out.phi, 0.3);
    EXPECT_NEAR(out.psi, 0.9, kRoundTrip);
    EXPECT_LT((RotationBIFrom1974(out) - c).norm(), kIdentity);
  }
  // The decelerator's two angles: θp from 275° (the sample's start) on through 180°.
  DeceleratorAngles1974 near{0.0, 275.0 * M_PI / 180};
  for (int k = 0; k <= 300; ++k) {
    const DeceleratorAngles1974 in{0.2 - 0.002 * k, near.theta_p - 0.0};
    const double theta_p = 275.0 * M_PI / 180 - 0.01 * k;
    const Eigen::Vector3d x_P = CalcCp(SinesOfP1974(in.psi_p, theta_p)).row(0).transpose();
    const DeceleratorAngles1974 out = ExtractDeceleratorAnglesNear1974(x_P, near);
    const double tol = std::abs(std::cos(theta_p)) < 1e-3 ? 1e-4 : kRoundTrip * 10;
    EXPECT_NEAR(out.theta_p, theta_p, std::max(tol, kNearVertical)) << k;
    EXPECT_NEAR(out.psi_p, in.psi_p, tol) << k;
    near = out;
  }
}

TEST(EulerKinematics1974, RatesAtGimbalLockFollowTheConvention) {
  // At θ = 90° with φ ≡ 0, E (ψ̇, θ̇, 0) = (−ψ̇, −θ̇, 0): body rates (ω_x, ω_y, 0) come back.
  const Eigen::Vector3d w(0.7, -0.4, 0.0);
  const EulerAngles1974 lock{0.6, M_PI / 2, 0.0};
  const Eigen::Vector3d rates = EulerRatesFromBodyRates1974(lock, w);
  EXPECT_EQ(rates.z(), 0.0);
  EXPECT_TRUE(rates.allFinite());
  EXPECT_LT((CalcE(SinesOf1974(lock)) * rates - w).norm(), kIdentity);
}

TEST(EulerKinematics1974, ListingTrigIsSinglePrecision) {
  const Trig74 single{true}, full{false};
  const double x = 1.2345678901234;
  EXPECT_EQ(single.sin(x), static_cast<double>(std::sin(static_cast<float>(x))));
  EXPECT_EQ(full.sin(x), std::sin(x));
  EXPECT_NE(single.cos(x), full.cos(x));
  const EulerSines1974<double> s = SinesOf1974(0.1, x, -0.2, single);
  EXPECT_EQ(s.sthe, single.sin(x));
  EXPECT_EQ(s.cthe, single.cos(x));
}

TEST(EulerKinematics1974, JetGivesExactTimeDerivatives) {
  // Angles as Jets whose derivative part is the Euler rates: the Jet of C is Ċ and the Jet of
  // E u (u constant) is Ė u, exactly; the values equal the double evaluation bit for bit.
  for (const EulerAngles1974& a : Attitudes()) {
    Jet p(a.psi), t(a.theta), f(a.phi);
    p.v[0] = kRates.x();
    t.v[0] = kRates.y();
    f.v[0] = kRates.z();
    const EulerSines1974<Jet> s = SinesOf1974(p, t, f);
    const Eigen::Matrix<Jet, 3, 3> c = CalcC(s);
    Eigen::Matrix3d c_value, c_dot;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        c_value(i, j) = c(i, j).a;
        c_dot(i, j) = c(i, j).v[0];
      }
    }
    EXPECT_EQ(c_value, RotationBIFrom1974(a));
    const Eigen::Vector3d w_B = CalcE(SinesOf1974(a)) * kRates;
    EXPECT_LT((Unskew(-c_dot * c_value.transpose()) - w_B).norm(), kIdentity);
    const Eigen::Matrix<Jet, 3, 1> u(Jet(kRates.x()), Jet(kRates.y()), Jet(kRates.z()));
    const Eigen::Matrix<Jet, 3, 1> e_u = CalcE(s) * u;
    const Eigen::Matrix<Jet, 3, 1> edot_u = CalcEdotTimesRates(s, u);
    const Eigen::Matrix<Jet, 3, 1> back = EulerRatesFromBodyRates(s, e_u);
    const Eigen::Matrix<Jet, 3, 1> w_p = DeceleratorBodyRates(
        SinesOfP1974(p, t), Jet(kRates.x()), Jet(kRates.y()));
    const Eigen::Matrix<Jet, 3, 3> cp = CalcCp(SinesOfP1974(p, t));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(e_u(i).v[0], edot_u(i).a, 1e-13);
      EXPECT_NEAR(back(i).a, kRates(i), 1e-12);
      EXPECT_TRUE(std::isfinite(w_p(i).a) && std::isfinite(cp(i, 0).v[0]));
    }
  }
}

}  // namespace
}  // namespace drogue::core
