// The quaternion formulation's decelerator damping laws (DeceleratorDamping), evaluated
// through the model's CaseLoads on the sample case: the roll-invariant default gives one
// inertial torque for one physical motion whatever the decelerator's roll about its own axis,
// never produces power, and equals the 1974 listing's law in planar motion; the listing's law
// (kept for like-for-like comparison) does neither of the first two.

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/units.h"
#include "core/quaternion/quaternion_model.h"

using drogue::core::models::BodyLoad;
using drogue::core::models::Case;
using drogue::core::multibody::CaseLoads;
using drogue::core::quaternion::CaseMultibodyIndex;
using drogue::core::models::DeceleratorDamping;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::QuaternionRunState;
using drogue::core::models::RigidBodyKinematics;
using drogue::core::models::RotationMatrixFromQuaternion;
using drogue::core::models::UnpackRigidBody;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

using Idx = CaseMultibodyIndex;

/// Relative tolerance of equalities that hold exactly in real arithmetic and differ here only
/// by the rounding of a few rotations and products (~1e-16 each).
constexpr double kRoundingRelative = 1e-12;
/// The listing's law must miss roll invariance by at least this fraction of the torque: it
/// resolves the θ̇p term by φ_pi, so rolling the axes by 90° moves it by O(1).
constexpr double kListingRollSpread = 0.05;
/// Random states for the power check.
constexpr int kRandomStates = 2000;

Case Sample() {
  return io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
}

QuaternionModel ModelWith(DeceleratorDamping damping) {
  QuaternionOptions o;
  o.decelerator_damping = damping;
  return MakeQuaternionModel(Sample(), o);
}

/// Time of the evaluations [s]: early in the sample's inflation, canopy area and q > 0.
constexpr double kEvalTime = 0.2;

/// The decelerator's kinematics at the model's initial position with inertial velocity
/// `v_I`, attitude `q_IP` and body rates `w_IP_P`.
RigidBodyKinematics<double> Decelerator(const QuaternionModel& m, const Eigen::Vector3d& v_I,
                                        const Eigen::Quaterniond& q_IP,
                                        const Eigen::Vector3d& w_IP_P) {
  RigidBodyKinematics<double> k =
      UnpackRigidBody<double>(m.initial_state, Idx::kDeceleratorState);
  k.v_IBcm_I = v_I;
  k.q_IB = q_IP;
  k.R_IB = RotationMatrixFromQuaternion(q_IP);
  k.w_IB_B = w_IP_P;
  return k;
}

/// The decelerator's load (aerodynamics, apparent-mass drag, weight) in inertial axes.
struct InertialLoad {
  Eigen::Vector3d force_I, torque_I;
};
InertialLoad DeceleratorLoad(const QuaternionModel& m, const RigidBodyKinematics<double>& dc) {
  QuaternionRunState run;
  // Every stage's XPBDI latched (the run loop would latch them at the stage starts).
  run.inflation.stage_start_velocity = {300.0, 300.0, 300.0};
  run.inflation.latched = {true, true, true};
  const CaseLoads loads{&m, &run.inflation, &run.clamp};
  const RigidBodyKinematics<double> fb =
      UnpackRigidBody<double>(m.initial_state, Idx::kForebodyState);
  BodyLoad<double> fb_load, dc_load;
  loads.CalcLoads(kEvalTime, fb, &dc, &fb_load, &dc_load);
  return {dc.R_IB * dc_load.f_B, dc.R_IB * dc_load.tau_B};
}

/// The same physical motion — inertial velocity, inertial angular velocity, axis direction —
/// described with the decelerator's body axes rolled by `roll` about its own X_pb axis.
InertialLoad RolledLoad(const QuaternionModel& m, double roll) {
  const Eigen::Vector3d v_I(-140.0, 25.0, -310.0);  // [m/s] cross flow off every body axis
  const Eigen::Quaterniond q_IP0 =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, -0.3).normalized()));
  const Eigen::Vector3d w_IP_I(0.7, -1.9, 1.3);  // [rad/s]
  const Eigen::Quaterniond q_IP = q_IP0 * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d w_IP_P = q_IP.toRotationMatrix().transpose() * w_IP_I;
  return DeceleratorLoad(m, Decelerator(m, v_I, q_IP, w_IP_P));
}

double Spread(const QuaternionModel& m, Eigen::Vector3d* torque0) {
  const double kDeg = units::kRadianPerDegree;
  const InertialLoad l0 = RolledLoad(m, 0.0);
  double spread = 0;
  for (double roll : {90.0 * kDeg, 180.0 * kDeg, -37.0 * kDeg}) {
    const InertialLoad l = RolledLoad(m, roll);
    spread = std::max(spread, (l.torque_I - l0.torque_I).norm() / l0.torque_I.norm());
    EXPECT_LT((l.force_I - l0.force_I).norm(), kRoundingRelative * l0.force_I.norm())
        << "the static loads are roll-invariant already";
  }
  *torque0 = l0.torque_I;
  return spread;
}

TEST(DeceleratorDampingTest, RollInvariantLawGivesOneInertialTorqueWhateverTheRoll) {
  Eigen::Vector3d torque;
  const double spread = Spread(ModelWith(DeceleratorDamping::kRollInvariant), &torque);
  ASSERT_GT(torque.norm(), 1e3) << "a meaningful torque [N·m]";
  EXPECT_LT(spread, kRoundingRelative);
}

TEST(DeceleratorDampingTest, ListingLawDependsOnTheRoll) {
  Eigen::Vector3d torque;
  EXPECT_GT(Spread(ModelWith(DeceleratorDamping::kListing), &torque), kListingRollSpread);
}

/// Power of the damping torque: the torque with ω less the torque at ω = 0 (the static loads
/// do not read ω; v_P is the c.g.'s velocity), dotted with ω.
double DampingPower(const QuaternionModel& m, const Eigen::Vector3d& v_I,
                    const Eigen::Quaterniond& q_IP, const Eigen::Vector3d& w_IP_P) {
  const InertialLoad with = DeceleratorLoad(m, Decelerator(m, v_I, q_IP, w_IP_P));
  const InertialLoad without =
      DeceleratorLoad(m, Decelerator(m, v_I, q_IP, Eigen::Vector3d::Zero()));
  const Eigen::Vector3d w_IP_I = q_IP.toRotationMatrix() * w_IP_P;
  return (with.torque_I - without.torque_I).dot(w_IP_I);
}

TEST(DeceleratorDampingTest, RollInvariantLawNeverProducesPowerListingLawDoes) {
  const QuaternionModel invariant = ModelWith(DeceleratorDamping::kRollInvariant);
  const QuaternionModel listing = ModelWith(DeceleratorDamping::kListing);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int listing_positive = 0;
  double max_dissipation = 0;
  for (int i = 0; i < kRandomStates; ++i) {
    const Eigen::Vector3d v_I = 300.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond q_IP =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d w_IP_P = 3.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double p = DampingPower(invariant, v_I, q_IP, w_IP_P);
    // Rounding of the torque difference: far below the ~1e5 W scale of the damping.
    EXPECT_LE(p, 1e-6) << "state " << i;
    max_dissipation = std::max(max_dissipation, -p);
    if (DampingPower(listing, v_I, q_IP, w_IP_P) > 0) ++listing_positive;
  }
  EXPECT_GT(max_dissipation, 1e3) << "the law does damp [W]";
  EXPECT_GT(listing_positive, kRandomStates / 10) << "the listing's law produces power";
}

TEST(DeceleratorDampingTest, EqualsTheListingInPlanarMotion) {
  const QuaternionModel invariant = ModelWith(DeceleratorDamping::kRollInvariant);
  const QuaternionModel listing = ModelWith(DeceleratorDamping::kListing);
  // The 1974 pitch plane: X_pb tilted about Y, velocity in the X–Z plane with the cross flow
  // along −Z_pb (φ_pi = 0), the rate about Y_pb only (θ̇p = −ω_y).
  const Eigen::Quaterniond q_IP(Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d w_IP_P(0.0, -1.7, 0.0);
  const Eigen::Matrix3d R_IP = q_IP.toRotationMatrix();
  const Eigen::Vector3d v_I = R_IP * Eigen::Vector3d(290.0, 0.0, -60.0);
  const InertialLoad a = DeceleratorLoad(invariant, Decelerator(invariant, v_I, q_IP, w_IP_P));
  const InertialLoad b = DeceleratorLoad(listing, Decelerator(listing, v_I, q_IP, w_IP_P));
  const double damping = std::abs(DampingPower(listing, v_I, q_IP, w_IP_P) / w_IP_P.y());
  ASSERT_GT(damping, 1e2) << "the damping part is present [N·m]";
  EXPECT_LT((a.torque_I - b.torque_I).norm(), kRoundingRelative * b.torque_I.norm());
  // Cross flow mirrored (φ_pi = π): the listing's damping term flips sign, the law's does not.
  const Eigen::Vector3d v_mirror_I = R_IP * Eigen::Vector3d(290.0, 0.0, 60.0);
  EXPECT_LT(DampingPower(invariant, v_mirror_I, q_IP, w_IP_P), 0.0);
  EXPECT_GT(DampingPower(listing, v_mirror_I, q_IP, w_IP_P), 0.0);
}

}  // namespace
}  // namespace drogue::core
