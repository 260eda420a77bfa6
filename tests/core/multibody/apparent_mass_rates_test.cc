// Closed-form checks of the time-varying apparent-mass terms of the decelerator's Kirchhoff
// equations (core/multibody/multibody_system.h: −Ṁ v_B and −J̇ ω). A lone decelerator (tether
// never taut, no gravity, no loads) in an ideal fluid at rest whose apparent mass or inertia
// grows linearly in time keeps the momentum of body plus fluid: along one body axis
// M(t) v(t) = M₀ v₀, and about the c.g. the inertial angular momentum R_IP J(t) ω(t) is
// constant. A wrong sign or factor of either rate term breaks these by O(1).

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/numerics/integrators.h"
#include "core/multibody/multibody_system.h"
#include "tests/core/multibody/lone_decelerator.h"

using drogue::core::multibody::ApparentMass;
using drogue::core::models::ApparentMassRates;
using drogue::core::numerics::IntegrateRk4;
using drogue::core::models::UnpackRigidBody;

namespace drogue::core {
namespace {

using Idx = bench::PairStateIndex;

/// Apparent mass and inertia growing linearly from zero, t ≥ 0: value = rate · t.
struct LinearlyGrowingApparentMass {
  static constexpr bool kIsZero = false;
  double axial_mass_rate = 0, transverse_mass_rate = 0;        ///< [kg/s]
  double axial_inertia_rate = 0, transverse_inertia_rate = 0;  ///< [kg m²/s]
  template <typename T>
  ApparentMass<T> Calc(double t) const {
    ApparentMass<T> a;
    a.axial_mass = T(axial_mass_rate * t);
    a.transverse_mass = T(transverse_mass_rate * t);
    a.axial_inertia = T(axial_inertia_rate * t);
    a.transverse_inertia = T(transverse_inertia_rate * t);
    a.axial_mass_rate = T(axial_mass_rate);
    a.transverse_mass_rate = T(transverse_mass_rate);
    a.axial_inertia_rate = T(axial_inertia_rate);
    a.transverse_inertia_rate = T(transverse_inertia_rate);
    return a;
  }
};

using GrowingSystem = test::LoneDeceleratorSystem<LinearlyGrowingApparentMass>;

/// [s] duration: the apparent mass grows to several times the body's.
constexpr double kDuration = 2.0;
/// [s] RK4 step: the solutions are smooth on the 0.1 s scale (M/Ṁ, J/J̇), so the global
/// error ∝ h⁴ is ~1e-12 relative.
constexpr double kStep = 1e-3;
/// Relative tolerance of the closed forms: the RK4 error above with margin.
constexpr double kClosedFormRelative = 1e-9;

using test::LoneDecelerator;

bench::PairState StateWith(const Eigen::Quaterniond& q_IP, const Eigen::Vector3d& v_P,
                         const Eigen::Vector3d& w_IP_P) {
  return test::LoneDeceleratorState(q_IP, v_P, w_IP_P);
}

/// v along body axis `axis` (0 axial, 1 transverse) under that axis's growing mass.
void ExpectMomentumAlongAxis(int axis) {
  LinearlyGrowingApparentMass added;
  (axis == 0 ? added.axial_mass_rate : added.transverse_mass_rate) = 1000.0;  // 400 kg body
  const GrowingSystem system = LoneDecelerator(added);
  const Eigen::Quaterniond q_IP(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  Eigen::Vector3d v_P = Eigen::Vector3d::Zero();
  v_P(axis) = 250.0;
  bench::PairState x = StateWith(q_IP, v_P, Eigen::Vector3d::Zero());
  IntegrateRk4(system, 0.0, kDuration, kStep, &x);
  const double m = system.parameters().decelerator.mass;
  const double m_end = m + 1000.0 * kDuration;
  const Eigen::Vector3d expected_I = q_IP.toRotationMatrix() * (v_P * (m / m_end));
  const Eigen::Vector3d v_I = x.segment<3>(Idx::kVpx);
  EXPECT_LT((v_I - expected_I).norm(), kClosedFormRelative * expected_I.norm())
      << "axis " << axis << ": v = " << v_I.transpose() << ", expected M0 v0 / M = "
      << expected_I.transpose();
}

TEST(ApparentMassRates, AxialMassGrowingLinearlyKeepsBodyPlusFluidMomentum) {
  ExpectMomentumAlongAxis(0);
}

TEST(ApparentMassRates, TransverseMassGrowingLinearlyKeepsBodyPlusFluidMomentum) {
  ExpectMomentumAlongAxis(1);
}

TEST(ApparentMassRates, GrowingInertiaKeepsInertialAngularMomentum) {
  LinearlyGrowingApparentMass added;
  added.axial_inertia_rate = 3000.0;        // IXPB 2400 kg m²
  added.transverse_inertia_rate = 20000.0;  // IYPB 51000 kg m²
  const GrowingSystem system = LoneDecelerator(added);
  const Eigen::Quaterniond q_IP(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, -1).normalized()));
  const Eigen::Vector3d w0_P(1.5, 0.4, -0.6);  // [rad/s], at rest in the fluid
  bench::PairState x = StateWith(q_IP, Eigen::Vector3d::Zero(), w0_P);
  const auto& d = system.parameters().decelerator;
  const auto h_I = [&](const bench::PairState& y, double t) {
    const auto dc = UnpackRigidBody<double>(y, Idx::kDecelerator);
    const Eigen::Vector3d J(d.axial_inertia + added.axial_inertia_rate * t,
                            d.transverse_inertia + added.transverse_inertia_rate * t,
                            d.transverse_inertia + added.transverse_inertia_rate * t);
    return Eigen::Vector3d(dc.R_IB * J.cwiseProduct(dc.w_IB_B));
  };
  const Eigen::Vector3d h0 = h_I(x, 0.0);
  IntegrateRk4(system, 0.0, kDuration, kStep, &x);
  const Eigen::Vector3d h1 = h_I(x, kDuration);
  EXPECT_LT((h1 - h0).norm(), kClosedFormRelative * h0.norm())
      << "H_I(0) = " << h0.transpose() << ", H_I(T) = " << h1.transpose();
  // Not trivial: the rates changed by O(1) (the inertia more than doubled about Y, Z).
  EXPECT_GT((x.segment<3>(Idx::kWpx) - w0_P).norm(), 0.3 * w0_P.norm());
}

}  // namespace
}  // namespace drogue::core
