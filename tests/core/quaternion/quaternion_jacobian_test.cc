/// Tests of core/quaternion/quaternion_jacobian.h: the Jet Jacobians of the sample case's full-physics
/// right-hand side against central differences (raw state, tangent space, parameters) at a
/// taut, an inflating (t < TINF) and a slack-tether state; the derivative the Jacobians
/// differentiate is the one RunQuaternion integrates; the modes' bookkeeping.

#include "core/quaternion/quaternion_jacobian.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/units.h"
#include "core/multibody/multibody_system.h"
#include "core/quaternion/quaternion_simulation.h"

using drogue::core::quaternion::CalcCaseDerivative;
using drogue::core::quaternion::CalcModes;
using drogue::core::quaternion::CalcParameterJacobian;
using drogue::core::quaternion::CalcRawStateJacobian;
using drogue::core::quaternion::CalcTangentJacobian;
using drogue::core::quaternion::CalcTetherLineJacobian;
using drogue::core::models::Case;
using drogue::core::quaternion::CaseMultibodyIndex;
using drogue::core::multibody::CaseParameters;
using drogue::core::quaternion::CaseParametersOf;
using drogue::core::models::EvaluateInflation;
using drogue::core::models::InflationOutput;
using drogue::core::quaternion::MakeCaseMultibodyModel;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::quaternion::Mode;
using drogue::core::output::OutputRow;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::QuaternionRunState;
using drogue::core::quaternion::RetractState;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::quaternion::RunQuaternion;
using drogue::core::quaternion::TangentRate;
using drogue::core::quaternion::TangentSize;
using drogue::core::quaternion::TetherLineJacobian;
using drogue::core::quaternion::TetherPointOnDecelerator;
using drogue::core::quaternion::TetherPointOnForebody;
using drogue::core::multibody::TetherState;
using drogue::core::models::UnpackRigidBody;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

const std::string kSampleDeck =
    std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";

// Central differences: step h_j = kRelativeStep·max(1, |x_j|). The error of a central
// difference is ~h²·|f'''| (truncation) + ε·|f|/h (rounding). The state is SI (m ~ 1e3–1e4,
// m/s ~ 1e2, rad/s ~ 1e-1, quaternions ~ 1); with ε = 2.2e-16 and h ~ 1e-6 relative the
// rounding term is ~2e-10 of |f|/|x| and the truncation term ~1e-12 of the curvature scale,
// so agreement to ~1e-6 relative of each row's scale leaves four orders of margin for the
// tables' curvature (aero coefficients vary on degree scales, the tether on ~0.1 m).
constexpr double kRelativeStep = 1e-6;
// Jet and central difference agree to this, relative to the largest entry of the row plus
// the FD rounding floor of that row (ε·|f_i|/h).
constexpr double kJacobianRelTol = 1e-6;
// Entries that are zero analytically (the decelerator's roll row: an axisymmetric body behind
// a swivel) come out of both computations as sums of O(‖J‖) terms that cancel to a few
// hundred ε·‖J‖; below this fraction of the largest entry a difference is rounding.
constexpr double kCancellationFloor = 1e-13;

struct Point {
  QuaternionModel model;
  QuaternionRunState run;  ///< the run's inflation latch at t; a fresh clamping log
  double t = 0;
  Eigen::VectorXd x;
};

/// The sample run by RunQuaternion (RK4) to t_end, its model, and a run state with the run's
/// latch.
void RunTo(double t_end, Point* p) {
  const Case c = io::ReadCases(kSampleDeck).at(0);
  QuaternionOptions o;
  o.t_end = t_end;
  const quaternion::RunSummary s = RunQuaternion(c, o, [](const OutputRow&) {});
  ASSERT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  p->model = MakeQuaternionModel(c, o);
  p->run.inflation = s.final_inflation_state;
  p->t = s.t_end;
  p->x = s.final_state;
}

/// Moves the decelerator along the tether so that the confluence point is at half the
/// tether's rest length from the attachment: a slack tether.
/// The tether at (t, x) (the case's law needs t: CSIGP and MPL follow the inflation).
/// (The geometry: p_BtPc_I and L², as the engine's kCase1974 link has them.)
TetherState<double> CalcTether(const QuaternionModel& m, QuaternionRunState& run, double t,
                               const Eigen::VectorXd& x) {
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(m, run));
  const multibody::LinkState link = system.CalcLink(t, x, CaseMultibodyIndex::kTether);
  const auto fb = UnpackRigidBody<double>(x, CaseMultibodyIndex::kForebodyState);
  const auto dc = UnpackRigidBody<double>(x, CaseMultibodyIndex::kDeceleratorState);
  TetherState<double> s;
  s.p_BtPc_I = dc.PointPosition(TetherPointOnDecelerator(m)) -
               fb.PointPosition(TetherPointOnForebody(m));
  s.length_squared = s.p_BtPc_I.squaredNorm();
  s.length = link.slack ? 0.0 : link.length_m;
  s.length_rate = link.length_rate_m_s;
  s.tension = link.tension_N;
  s.slack = link.slack;
  return s;
}

Eigen::VectorXd MakeSlack(const QuaternionModel& m, QuaternionRunState& run, double t,
                          const Eigen::VectorXd& x) {
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(m, run));
  const TetherState<double> tether = CalcTether(m, run, t, x);
  const double l = std::sqrt(tether.length_squared);
  const double l0 = system.model().links[CaseMultibodyIndex::kTether].law.rest_length_m;
  Eigen::VectorXd y = x;
  y.segment<3>((CaseMultibodyIndex::kDeceleratorState + RigidBodyStateIndex::kPx)) -= (1.0 - 0.5 * l0 / l) * tether.p_BtPc_I;
  return y;
}

double TetherLength(const QuaternionModel& m, QuaternionRunState& run, double t,
                    const Eigen::VectorXd& x) {
  return std::sqrt(CalcTether(m, run, t, x).length_squared);
}

/// Central-difference Jacobian of f at z.
template <class F>
Eigen::MatrixXd CentralDifference(const F& f, const Eigen::VectorXd& z, Eigen::VectorXd* f0) {
  *f0 = f(z);
  Eigen::MatrixXd J(f0->size(), z.size());
  for (Eigen::Index j = 0; j < z.size(); ++j) {
    const double h = kRelativeStep * std::max(1.0, std::abs(z(j)));
    Eigen::VectorXd zp = z, zm = z;
    zp(j) += h;
    zm(j) -= h;
    J.col(j) = (f(zp) - f(zm)) / (zp(j) - zm(j));
  }
  return J;
}

/// Entry-wise check of the Jet Jacobian against the central differences, row-scaled.
void ExpectJacobiansAgree(const Eigen::MatrixXd& jet, const Eigen::MatrixXd& fd,
                          const Eigen::VectorXd& f0, const Eigen::VectorXd& z,
                          const std::string& what) {
  ASSERT_EQ(jet.rows(), fd.rows());
  ASSERT_EQ(jet.cols(), fd.cols());
  const double h_min = kRelativeStep * std::max(1.0, z.cwiseAbs().minCoeff());
  for (Eigen::Index i = 0; i < jet.rows(); ++i) {
    const double row_scale = jet.row(i).cwiseAbs().maxCoeff();
    const double rounding = std::numeric_limits<double>::epsilon() * std::abs(f0(i)) / h_min;
    const double tol = kJacobianRelTol * row_scale + 10.0 * rounding +
                       kCancellationFloor * jet.cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < jet.cols(); ++j) {
      EXPECT_NEAR(jet(i, j), fd(i, j), tol) << what << " (" << i << ", " << j << ")";
    }
  }
  // Not trivially identical: the Jacobian is not zero, and the two computations are
  // different (a central difference is never exact in the last bits of every entry).
  EXPECT_GT(jet.cwiseAbs().maxCoeff(), 0.0) << what;
  EXPECT_GT((jet - fd).cwiseAbs().maxCoeff(), 0.0) << what;
}

void CheckRawAndTangent(Point& p, const std::string& what) {
  const QuaternionModel& m = p.model;
  QuaternionRunState& run = p.run;
  // The double derivative is the integrator's: the same function RunQuaternion calls.
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(m, run));
  Eigen::Matrix<double, CaseMultibodyIndex::kPairStateSize, 1> xdot;
  system(p.t, Eigen::Matrix<double, CaseMultibodyIndex::kPairStateSize, 1>(p.x), xdot);
  EXPECT_EQ((CalcCaseDerivative(m, run, p.t, p.x) - Eigen::VectorXd(xdot)).cwiseAbs().maxCoeff(), 0.0);

  // Raw space.
  const auto f = [&](const Eigen::VectorXd& x) { return CalcCaseDerivative(m, run, p.t, x); };
  Eigen::VectorXd f0;
  const Eigen::MatrixXd fd = CentralDifference(f, p.x, &f0);
  const Eigen::MatrixXd jet = CalcRawStateJacobian(m, run, p.t, p.x);
  ExpectJacobiansAgree(jet, fd, f0, p.x, what + " raw");

  // Tangent space: differences of the tangent rate along the retraction, then the moving
  // reference's −[ω̄]× on each attitude block (written out here independently).
  const auto g = [&](const Eigen::VectorXd& d) {
    const Eigen::VectorXd y = RetractState<double>(p.x, d);
    return Eigen::VectorXd(TangentRate<double>(y, CalcCaseDerivative(m, run, p.t, y)));
  };
  Eigen::VectorXd g0;
  Eigen::MatrixXd fd_t = CentralDifference(g, Eigen::VectorXd::Zero(TangentSize(m)), &g0);
  for (int b = 0; b < 2; ++b) {
    const Eigen::Vector3d w = p.x.segment<3>(13 * b + 10);
    const int d = 12 * b + 6;
    fd_t(d, d + 1) += w.z();
    fd_t(d, d + 2) -= w.y();
    fd_t(d + 1, d) -= w.z();
    fd_t(d + 1, d + 2) += w.x();
    fd_t(d + 2, d) += w.y();
    fd_t(d + 2, d + 1) -= w.x();
  }
  const Eigen::MatrixXd jet_t = CalcTangentJacobian(m, run, p.t, p.x);
  ASSERT_EQ(jet_t.rows(), 24);
  ExpectJacobiansAgree(jet_t, fd_t, g0, Eigen::VectorXd::Ones(24), what + " tangent");
  // Kinematic rows of the tangent Jacobian: δθ̇ = δω − ω̄ × δθ exactly.
  for (int b = 0; b < 2; ++b) {
    const int d = 12 * b + 6;
    EXPECT_NEAR((jet_t.block<3, 3>(d, d + 3) - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  }

  // Parameters: tether stiffness scale and CCRIT.
  const CaseParameters<double> p0 = CaseParametersOf(m);
  const auto fp = [&](const Eigen::VectorXd& q) {
    CaseParameters<double> pq;
    pq.tether_stiffness_scale = q(0);
    pq.tether_damping_ratio = q(1);
    return CalcCaseDerivative<double>(m, run, p.t, p.x, pq);
  };
  const Eigen::Vector2d q0(p0.tether_stiffness_scale, p0.tether_damping_ratio);
  Eigen::VectorXd fq0;
  const Eigen::MatrixXd fd_p = CentralDifference(fp, q0, &fq0);
  const Eigen::MatrixXd jet_p = CalcParameterJacobian(m, run, p.t, p.x, p0);
  const double tol = kJacobianRelTol * std::max(1.0, jet_p.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < jet_p.rows(); ++i) {
    for (Eigen::Index j = 0; j < jet_p.cols(); ++j) {
      EXPECT_NEAR(jet_p(i, j), fd_p(i, j), tol) << what << " parameter (" << i << ", " << j << ")";
    }
  }
}

TEST(QuaternionJacobian, TautInflatedStateMatchesCentralDifferences) {
  Point p;
  RunTo(1.0, &p);
  ASSERT_GT(TetherLength(p.model, p.run, p.t, p.x), p.model.tether_q->tether_rest_length);
  CheckRawAndTangent(p, "taut t=1");
  // Taut: the tether couples the bodies, and ∂ẋ/∂(stiffness scale) is the tension's share.
  const Eigen::MatrixXd A = CalcRawStateJacobian(p.model, p.run, p.t, p.x);
  // Nothing but the tether reads the decelerator's position.
  const double coupling = A.block<3, 3>((CaseMultibodyIndex::kDeceleratorState + RigidBodyStateIndex::kVx), (CaseMultibodyIndex::kDeceleratorState + RigidBodyStateIndex::kPx)).norm();
  EXPECT_GT(coupling, 1e2);
  const Eigen::MatrixXd B = CalcParameterJacobian(p.model, p.run, p.t, p.x, CaseParametersOf(p.model));
  EXPECT_GT(B.col(0).norm(), 1.0);
  EXPECT_GT(B.col(1).norm(), 0.0);
}

TEST(QuaternionJacobian, InflatingStateMatchesCentralDifferences) {
  Point p;
  RunTo(0.25, &p);  // the sample's stage 1 grows until TINF = 0.538 s
  const InflationOutput<double> in =
      EvaluateInflation<double>(p.model.inflation, p.run.inflation, p.t, 0.0);
  ASSERT_LT(p.t, in.inflated_time);
  ASSERT_GT(in.area_rate, 0.0);
  CheckRawAndTangent(p, "inflating t=0.25");
}

TEST(QuaternionJacobian, SlackTetherMatchesCentralDifferencesAndDecouples) {
  Point p;
  RunTo(1.0, &p);
  p.x = MakeSlack(p.model, p.run, p.t, p.x);
  ASSERT_LT(TetherLength(p.model, p.run, p.t, p.x), p.model.tether_q->tether_rest_length);
  CheckRawAndTangent(p, "slack");
  // Slack: the decelerator's position acts on nothing (only the tether reads it), and the
  // tether parameters act on nothing.
  const Eigen::MatrixXd A = CalcRawStateJacobian(p.model, p.run, p.t, p.x);
  const double coupling = A.block<3, 3>((CaseMultibodyIndex::kDeceleratorState + RigidBodyStateIndex::kVx), (CaseMultibodyIndex::kDeceleratorState + RigidBodyStateIndex::kPx)).norm();
  EXPECT_EQ(coupling, 0.0);
  const Eigen::MatrixXd B = CalcParameterJacobian(p.model, p.run, p.t, p.x, CaseParametersOf(p.model));
  EXPECT_EQ(B.norm(), 0.0);
}

// The sample's tether mode at t = 1 s (inflated, taut) against the two-mass estimate
// f = √(k·(1/m_P + 1/M))/2π from the output rows: k the incremental stiffness ΔTENS/ΔLT of
// the rows at t ± 0.01 s (the quasilinear spring is piecewise linear and stiffening, so its
// secant KS = TENS/DLT is ~37% below the slope the linearization sees), m_P = MP + MPAL (the
// decelerator's axial Kirchhoff mass), M the forebody mass. Compared with the natural
// frequency |λ|/2π, which for m ẍ + c ẋ + k x is √(k/m) whatever the damping (here ζ ≈ 0.3,
// mostly the drogue's drag). Tolerance budget (kTetherModeTol = 5%):
// - forebody rotation left out of M: |p_BcmBt|²/I_yy·M ≈ 26²·74e3/1.1e7 ≈ 4.6, so at most
//   4.6/(M/m_P ≈ 125) ≈ 3.7% of 1/m_eff → ≤ 1.9% in f (if the line were normal to X_b);
// - the decelerator's lateral mass MP + MPAS and pitch inertia, if the line is off X_pb:
//   weighted by sin² of that angle, ≤ 1% at the few degrees of the sample;
// - the row slope vs the tangent at t: both one-sided slopes agree to ≤ 1% (checked);
// - coupling to the neighbouring modes (≥ 30% away in frequency): ≤ 1%.
constexpr double kTetherModeTol = 0.05;

TEST(QuaternionJacobian, SampleTetherModeMatchesTwoMassEstimate) {
  const Case c = io::ReadCases(kSampleDeck).at(0);
  QuaternionOptions o;
  o.t_end = 1.01;
  std::vector<OutputRow> rows;
  RunQuaternion(c, o, [&](const OutputRow& r) { rows.push_back(r); });
  ASSERT_EQ(rows.size(), 102u);
  const OutputRow &before = rows[99], &at = rows[100], &after = rows[101];
  ASSERT_NEAR(at[col::T], 1.0, 1e-12);
  const double k_minus = (at[col::TENS] - before[col::TENS]) / (at[col::LT] - before[col::LT]);
  const double k_plus = (after[col::TENS] - at[col::TENS]) / (after[col::LT] - at[col::LT]);
  const double k = (after[col::TENS] - before[col::TENS]) / (after[col::LT] - before[col::LT]);
  EXPECT_NEAR(k_minus, k_plus, 0.01 * k);  // no knot of the spring table in between

  Point p;
  RunTo(1.0, &p);
  const double m_p = p.model.mass_model.real_mass + at[col::MPAL];
  const double estimate =
      std::sqrt(k * (1.0 / m_p + 1.0 / p.model.forebody_mass)) / (2.0 * units::kPi);
  const Eigen::MatrixXd A = CalcTangentJacobian(p.model, p.run, p.t, p.x);
  const TetherLineJacobian line = CalcTetherLineJacobian(p.model, p.x);
  const std::vector<Mode> modes = CalcModes(A, &line);
  const Mode* tether = nullptr;
  for (const Mode& m : modes) {
    if (m.oscillatory && (tether == nullptr || m.tether_stretch_share > tether->tether_stretch_share)) {
      tether = &m;
    }
  }
  ASSERT_NE(tether, nullptr);
  EXPECT_GT(tether->tether_stretch_share, 0.9);
  EXPECT_NEAR(tether->natural_frequency, estimate, kTetherModeTol * estimate);
  // The secant KS would put it ~20% low: the estimate must use the slope.
  const double secant = std::sqrt(at[col::KS] * (1.0 / m_p + 1.0 / p.model.forebody_mass)) /
                        (2.0 * units::kPi);
  EXPECT_LT(secant, 0.85 * tether->natural_frequency);
}

TEST(QuaternionJacobian, ModesPairConjugatesAndSortByFrequency) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5);
  // Two damped oscillators (ω_n = 3 and 1 rad/s, ζ = 0.1 and 0.5) and a real pole at −2.
  const auto oscillator = [&](int i, double wn, double zeta) {
    A(i, i + 1) = 1.0;
    A(i + 1, i) = -wn * wn;
    A(i + 1, i + 1) = -2.0 * zeta * wn;
  };
  oscillator(0, 3.0, 0.1);
  oscillator(2, 1.0, 0.5);
  A(4, 4) = -2.0;
  const std::vector<Mode> modes = CalcModes(A);
  ASSERT_EQ(modes.size(), 3u);
  constexpr double kEigenTol = 1e-12;  // 5×5 eigenproblem of O(1) entries: a few ε
  EXPECT_TRUE(modes[0].oscillatory);
  EXPECT_NEAR(modes[0].natural_frequency * 2.0 * units::kPi, 1.0, kEigenTol);
  EXPECT_NEAR(modes[0].damping_ratio, 0.5, kEigenTol);
  EXPECT_NEAR(modes[1].natural_frequency * 2.0 * units::kPi, 3.0, kEigenTol);
  EXPECT_NEAR(modes[1].damping_ratio, 0.1, kEigenTol);
  EXPECT_NEAR(modes[1].frequency * 2.0 * units::kPi, 3.0 * std::sqrt(1.0 - 0.01), kEigenTol);
  EXPECT_FALSE(modes[2].oscillatory);
  EXPECT_NEAR(modes[2].real, -2.0, kEigenTol);
}

}  // namespace
}  // namespace drogue::core
