#include "legacy_euler/equations_of_motion.h"

#include <cmath>

#include <gtest/gtest.h>

namespace drogue::legacy_euler {
namespace {

// Both sides are double-precision evaluations of the same closed forms in a different
// arrangement; with accelerations of order 1 and terms of order 1e2 they agree to ~1e-12.
constexpr double kRoundingTol = 1e-10;

EulerSines Sines(double psi, double the, double phi) {
  return {std::sin(psi), std::cos(psi), std::sin(the), std::cos(the), std::sin(phi),
          std::cos(phi)};
}

// The simplified Euler equations (eq. 120–122, as the listing's OPOS = 0 branch writes
// DD(1..3,1..3) and EE(1..3)), transcribed term by term, without tether and with given Q.
Vector3 TranscribedSimplified(const EulerSines& s, const Vector3& rates, double ixb, double iyb,
                              double izb, const Vector3& q) {
  const double psid = rates.x(), thed = rates.y(), phid = rates.z();
  const double sthe2 = s.sthe * s.sthe, cthe2 = s.cthe * s.cthe;
  const double sphi2 = s.sphi * s.sphi, cphi2 = s.cphi * s.cphi;
  const double s2the = 2 * s.sthe * s.cthe, s2phi = 2 * s.sphi * s.cphi;
  const double c2phi = cphi2 - sphi2;
  const double iymzb = iyb - izb;
  Eigen::Matrix3d dd;
  dd << ixb * sthe2 + (iyb * sphi2 + izb * cphi2) * cthe2, s.cthe * iymzb * 0.5 * s2phi,
      -ixb * s.sthe,
      s.cthe * iymzb * 0.5 * s2phi, iyb * cphi2 + izb * sphi2, 0.0,
      -ixb * s.sthe, 0.0, ixb;
  Vector3 ee;
  ee(0) = psid * thed * (ixb - iyb * sphi2 - izb * cphi2) * (-s2the) +
          psid * phid * iymzb * (-cthe2 * s2phi) + thed * phid * s.cthe * (ixb - iymzb * c2phi) +
          thed * thed * 0.5 * s.sthe * s2phi * iymzb + q(0);
  ee(1) = psid * phid * (ixb + iymzb * c2phi) * (-s.cthe) + thed * phid * iymzb * s2phi +
          psid * psid * (ixb - iyb * sphi2 - izb * cphi2) * 0.5 * s2the + q(1);
  ee(2) = psid * thed * (ixb + iymzb * c2phi) * s.cthe + psid * psid * iymzb * 0.5 * cthe2 * s2phi +
          thed * thed * iymzb * (-0.5 * s2phi) + q(2);
  return dd.fullPivLu().solve(ee);
}

ForebodyMass Mass(bool general, const Vector3& r) {
  ForebodyMass m;
  m.m = 4454.6;
  m.inertia_O = Eigen::Vector3d(171149.0, 8539000.0, 8100000.0).asDiagonal();
  m.p_BoBcm_B = r;
  m.general = general;
  return m;
}

TEST(EquationsOfMotionTest, SimplifiedForebodyMatchesTranscribedListing) {
  for (const auto& angles : {Vector3(0.3, 0.2, -0.7), Vector3(-2.0, 1.2, 2.5),
                             Vector3(0.0, -1.4, 0.1)}) {
    const EulerSines s = Sines(angles.x(), angles.y(), angles.z());
    const Vector3 rates(0.4, -0.9, 1.7);
    const Vector3 tau_B(2.0e5, -1.0e6, 3.0e5);
    ForebodyLoads loads;
    loads.f_I = Vector3(1.0e4, -2.0e3, 5.0e3);
    loads.tau_aero_B = tau_B;
    loads.f_tether_I = Vector3::Zero();
    loads.p_BoBt_B = Vector3::Zero();
    loads.g = 9.8;
    const ForebodyMass mass = Mass(false, Vector3::Zero());
    const ForebodyAccelerations acc = SolveForebody(s, CalcC(s), rates, mass, loads);
    const Vector3 q = GeneralizedTorques(s, tau_B);
    const Vector3 expected = TranscribedSimplified(s, rates, 171149.0, 8539000.0, 8100000.0, q);
    EXPECT_LT((acc.euler_dd - expected).norm(), kRoundingTol * (1 + expected.norm()));
    EXPECT_LT((acc.a_IBo_I - loads.f_I / mass.m).norm(), kRoundingTol);
  }
}

TEST(EquationsOfMotionTest, GeneralBranchReducesToSimplifiedWithoutOffsets) {
  const EulerSines s = Sines(0.5, -0.3, 1.1);
  const Vector3 rates(0.2, 0.5, -0.8);
  ForebodyLoads loads;
  loads.f_I = Vector3(3.0e3, 1.0e3, -4.0e4);
  loads.tau_aero_B = Vector3(1.0e4, 2.0e5, -3.0e5);
  loads.f_tether_I = Vector3(-1.0e5, 2.0e4, 3.0e4);
  loads.p_BoBt_B = Vector3(25.5, 0.3, -0.2);
  loads.g = 9.8;
  const auto simple = SolveForebody(s, CalcC(s), rates, Mass(false, Vector3::Zero()), loads);
  const auto general = SolveForebody(s, CalcC(s), rates, Mass(true, Vector3::Zero()), loads);
  EXPECT_LT((simple.euler_dd - general.euler_dd).norm(), kRoundingTol);
  EXPECT_LT((simple.a_IBo_I - general.a_IBo_I).norm(), kRoundingTol);
}

TEST(EquationsOfMotionTest, GeneralBranchCouplesTheCgOffset) {
  // A c.g. offset along X_b with a pure pitch acceleration must accelerate O opposite to the
  // c.g.'s tangential acceleration: the two branches must differ.
  const EulerSines s = Sines(0.0, 0.1, 0.0);
  ForebodyLoads loads;
  loads.f_I = Vector3::Zero();
  loads.tau_aero_B = Vector3(0.0, 1.0e6, 0.0);
  loads.f_tether_I = Vector3::Zero();
  loads.p_BoBt_B = Vector3::Zero();
  loads.g = 0.0;
  const auto general =
      SolveForebody(s, CalcC(s), Vector3::Zero(), Mass(true, Vector3(-0.6, 0, 0)), loads);
  EXPECT_GT(general.a_IBo_I.norm(), 1e-3);
}

TEST(EquationsOfMotionTest, DeceleratorWithoutAddedMassMatchesEq126And127) {
  const EulerSinesP s{std::sin(0.4), std::cos(0.4), std::sin(-1.4), std::cos(-1.4)};
  DeceleratorMass mass;
  mass.mp = 27.0;
  mass.mpl = mass.mps = 27.0;
  mass.ixpb = 1768.0;
  mass.iypb = 37907.0;
  DeceleratorLoads loads;
  loads.f_I = Vector3(1.0, 2.0, -3.0);
  loads.q_psi_p = 10.0;
  loads.q_theta_p = -20.0;
  loads.f_tether_I = Vector3::Zero();
  loads.ap = 19.5;
  const Eigen::Vector2d rates(0.3, -0.2);
  const auto acc = SolveDecelerator(s, rates, Vector3(1, 2, 3), mass, loads);
  const double s2 = 2 * s.sthep * s.cthep;
  const double psi_dd = (-rates.x() * rates.y() * s2 * (mass.ixpb - mass.iypb) + 10.0) /
                        (mass.ixpb * s.sthep * s.sthep + mass.iypb * s.cthep * s.cthep);
  const double the_dd = (0.5 * rates.x() * rates.x() * s2 * (mass.ixpb - mass.iypb) - 20.0) /
                        mass.iypb;
  EXPECT_NEAR(acc.psi_p_dd, psi_dd, kRoundingTol);
  EXPECT_NEAR(acc.theta_p_dd, the_dd, kRoundingTol);
  EXPECT_LT((acc.a_IPo_I - loads.f_I / mass.mp).norm(), kRoundingTol);
}

TEST(EquationsOfMotionTest, AddedMassBranchWithEqualMassesIsTheSimpleOne) {
  const EulerSinesP s{std::sin(1.0), std::cos(1.0), std::sin(0.3), std::cos(0.3)};
  DeceleratorMass mass;
  mass.mp = 27.0;
  mass.mpl = mass.mps = 35.0;
  mass.ixpb = 1768.0;
  mass.iypb = 37907.0;
  mass.added_mass = true;
  DeceleratorLoads loads;
  loads.f_I = Vector3(70.0, -35.0, 14.0);
  loads.f_tether_I = Vector3(7.0, 0.0, 0.0);
  loads.ap = 19.5;
  // Isotropic apparent mass: M_I = 35·1, its derivatives vanish.
  const auto acc = SolveDecelerator(s, Eigen::Vector2d(0.5, 0.7), Vector3(3, 4, 5), mass, loads);
  EXPECT_LT((acc.a_IPo_I - (loads.f_I + loads.f_tether_I) / 35.0).norm(), kRoundingTol);
}

}  // namespace
}  // namespace drogue::legacy_euler
