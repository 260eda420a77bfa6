#include "core/quaternion/quaternion_jacobian.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <ceres/jet.h>
#include <Eigen/Eigenvalues>

#include "core/models/units.h"

using drogue::core::multibody::CaseParameters;
using drogue::core::multibody::QuaternionModel;
using drogue::core::models::RigidBodyKinematics;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::UnpackRigidBody;
using drogue::core::models::Vector3;
using drogue::core::multibody::VectorX;
using drogue::core::multibody::kCaseParameterCount;
namespace units = drogue::core::models::units;

namespace drogue::core::quaternion {
namespace {

// Jet sizes are fixed at compile time: one per state or tangent size.
template <int N>
Eigen::MatrixXd RawJacobian(const QuaternionModel& m, QuaternionRunState& run, double t,
                            const Eigen::VectorXd& x) {
  using J = ceres::Jet<double, N>;
  VectorX<J> xj(N);
  for (int i = 0; i < N; ++i) xj(i) = J(x(i), i);
  const CaseParameters<double> p0 = CaseParametersOf(m);
  CaseParameters<J> p;
  p.tether_stiffness_scale = J(p0.tether_stiffness_scale);
  p.tether_damping_ratio = J(p0.tether_damping_ratio);
  const VectorX<J> f = CalcCaseDerivative(m, run, t, xj, p);
  Eigen::MatrixXd A(N, N);
  for (int i = 0; i < N; ++i) A.row(i) = f(i).v.transpose();
  return A;
}

template <int N>
Eigen::MatrixXd TangentJacobian(const QuaternionModel& m, QuaternionRunState& run, double t,
                                const Eigen::VectorXd& x) {
  using J = ceres::Jet<double, N>;
  VectorX<J> delta(N);
  for (int i = 0; i < N; ++i) delta(i) = J(0.0, i);
  const VectorX<J> y = RetractState(x, delta);
  const CaseParameters<double> p0 = CaseParametersOf(m);
  CaseParameters<J> p;
  p.tether_stiffness_scale = J(p0.tether_stiffness_scale);
  p.tether_damping_ratio = J(p0.tether_damping_ratio);
  const VectorX<J> tau = TangentRate(y, CalcCaseDerivative(m, run, t, y, p));
  Eigen::MatrixXd A(N, N);
  for (int i = 0; i < N; ++i) A.row(i) = tau(i).v.transpose();
  // The reference attitude moves with ω̄: with q = q̄ ⊗ E(δθ), q̄̇ = ½ q̄ ⊗ ω̄ and
  // E = 1 + δθ/2 + O(δ²), q⁻¹ ⊗ q̇ = E⁻¹ ⊗ ½ω̄ ⊗ E + E⁻¹ ⊗ Ė = ½(ω̄ + ω̄ × δθ) + ½ δθ̇, so
  // δθ̇ = τ_θ(x̄ ⊕ δ) − ω̄ − ω̄ × δθ: subtract [ω̄]× from the δθ/δθ block.
  using RIdx = RigidBodyStateIndex;
  for (int b = 0; b < N / kTangentPerBody; ++b) {
    const Eigen::Vector3d w = x.segment<3>(b * RIdx::kSize + RIdx::kWx);
    Eigen::Matrix3d w_cross;
    w_cross << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    const int d = b * kTangentPerBody + 6;
    A.block<3, 3>(d, d) -= w_cross;
  }
  return A;
}

}  // namespace

int StateSize(const QuaternionModel& m) {
  return (m.has_decelerator ? 2 : 1) * RigidBodyStateIndex::kSize;
}

int TangentSize(const QuaternionModel& m) {
  return (m.has_decelerator ? 2 : 1) * kTangentPerBody;
}

Eigen::VectorXd CalcCaseDerivative(const QuaternionModel& m, QuaternionRunState& run, double t,
                                   const Eigen::VectorXd& x) {
  return CalcCaseDerivative<double>(m, run, t, x, CaseParametersOf(m));
}

Eigen::MatrixXd CalcRawStateJacobian(const QuaternionModel& m, QuaternionRunState& run, double t,
                                     const Eigen::VectorXd& x) {
  return m.has_decelerator ? RawJacobian<2 * RigidBodyStateIndex::kSize>(m, run, t, x)
                           : RawJacobian<RigidBodyStateIndex::kSize>(m, run, t, x);
}

Eigen::MatrixXd CalcTangentJacobian(const QuaternionModel& m, QuaternionRunState& run, double t,
                                    const Eigen::VectorXd& x) {
  return m.has_decelerator ? TangentJacobian<2 * kTangentPerBody>(m, run, t, x)
                           : TangentJacobian<kTangentPerBody>(m, run, t, x);
}

Eigen::MatrixXd CalcParameterJacobian(const QuaternionModel& m, QuaternionRunState& run,
                                      double t, const Eigen::VectorXd& x,
                                      const CaseParameters<double>& p) {
  using J = ceres::Jet<double, kCaseParameterCount>;
  VectorX<J> xj(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) xj(i) = J(x(i));
  CaseParameters<J> pj;
  pj.tether_stiffness_scale = J(p.tether_stiffness_scale, 0);
  pj.tether_damping_ratio = J(p.tether_damping_ratio, 1);
  const VectorX<J> f = CalcCaseDerivative(m, run, t, xj, pj);
  Eigen::MatrixXd B(x.size(), kCaseParameterCount);
  for (Eigen::Index i = 0; i < x.size(); ++i) B.row(i) = f(i).v.transpose();
  return B;
}

TetherLineJacobian CalcTetherLineJacobian(const QuaternionModel& m, const Eigen::VectorXd& x) {
  if (!m.has_decelerator) throw std::invalid_argument("CalcTetherLineJacobian: no decelerator");
  constexpr int N = 2 * kTangentPerBody;
  using J = ceres::Jet<double, N>;
  VectorX<J> delta(N);
  for (int i = 0; i < N; ++i) delta(i) = J(0.0, i);
  const VectorX<J> y = RetractState(x, delta);
  // The pair's geometry only (Bt and Pc); no law is evaluated, so no run state is needed.
  const RigidBodyKinematics<J> fb = UnpackRigidBody<J>(y, 0);
  const RigidBodyKinematics<J> dc = UnpackRigidBody<J>(y, RigidBodyStateIndex::kSize);
  const Vector3<J> p_BtPc_I = dc.PointPosition(TetherPointOnDecelerator(m).cast<J>()) -
                              fb.PointPosition(TetherPointOnForebody(m).cast<J>());
  TetherLineJacobian out;
  out.G.resize(3, N);
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) {
    out.G.row(i) = p_BtPc_I(i).v.transpose();
    p(i) = p_BtPc_I(i).a;
  }
  out.length = p.norm();
  if (out.length > 0) out.u = p / out.length;
  return out;
}

std::vector<Mode> CalcModes(const Eigen::MatrixXd& A, const TetherLineJacobian* tether) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, /*computeEigenvectors=*/tether != nullptr);
  std::vector<Mode> oscillatory, real;
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i) {
    const std::complex<double> l = solver.eigenvalues()(i);
    const double mag = std::abs(l);
    Mode mode;
    mode.real = l.real();
    mode.imag = std::abs(l.imag());
    mode.frequency = mode.imag / (2.0 * units::kPi);
    mode.natural_frequency = mag / (2.0 * units::kPi);
    mode.damping_ratio = mag > 0 ? -l.real() / mag : 0.0;
    mode.oscillatory = std::abs(l.imag()) > kOscillatoryImagTolerance * std::max(1.0, mag);
    if (tether != nullptr) {
      const Eigen::Vector3cd d = tether->G.cast<std::complex<double>>() * solver.eigenvectors().col(i);
      const double n = d.norm();
      mode.tether_stretch_share =
          n > 0 ? std::abs(tether->u.cast<std::complex<double>>().dot(d)) / n : 0.0;
    }
    if (!mode.oscillatory) {
      mode.imag = mode.frequency = 0.0;
      real.push_back(mode);
    } else if (l.imag() > 0) {
      oscillatory.push_back(mode);  // the conjugate (Im λ < 0) is the same pair
    }
  }
  std::sort(oscillatory.begin(), oscillatory.end(),
            [](const Mode& a, const Mode& b) { return a.frequency < b.frequency; });
  std::sort(real.begin(), real.end(), [](const Mode& a, const Mode& b) { return a.real < b.real; });
  oscillatory.insert(oscillatory.end(), real.begin(), real.end());
  return oscillatory;
}

}  // namespace drogue::core::quaternion
