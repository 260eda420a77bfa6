#pragma once
/// @file
/// The exact Jacobian ∂ẋ/∂x of a system whose derivative is templated on the scalar
/// (multibody::MultibodySystem::CalcDerivative), through ceres::Jet, for a state whose size
/// is known only at run time: a Jet's size is fixed at compile time, so the columns are taken
/// kJetJacobianChunk at a time, one Jet evaluation of ẋ per chunk (⌈n/8⌉ passes).

#include <algorithm>

#include <Eigen/Core>
#include <ceres/jet.h>

namespace drogue::core {

/// Columns of ∂ẋ/∂x per Jet evaluation.
inline constexpr int kJetJacobianChunk = 8;

/// Writes ∂ẋ/∂x at (t, x) through column(j) (a pointer to column j's n doubles, e.g. a
/// SUNDIALS dense matrix's); returns the number of Jet evaluations of ẋ.
/// System: template <T, N> void CalcDerivative(double, const Eigen::Matrix<T, N, 1>&,
/// Eigen::Matrix<T, N, 1>*) const.
template <class System, class Column>
int CalcJacobianByJets(const System& system, double t, const Eigen::VectorXd& x,
                       const Column& column) {
  using J = ceres::Jet<double, kJetJacobianChunk>;
  using VectorJ = Eigen::Matrix<J, Eigen::Dynamic, 1>;
  const Eigen::Index n = x.size();
  VectorJ xj(n), fj;
  for (Eigen::Index i = 0; i < n; ++i) xj(i) = J(x(i));
  int passes = 0;
  for (Eigen::Index c0 = 0; c0 < n; c0 += kJetJacobianChunk) {
    const Eigen::Index width = std::min<Eigen::Index>(kJetJacobianChunk, n - c0);
    for (Eigen::Index k = 0; k < width; ++k) xj(c0 + k).v[k] = 1.0;
    system.CalcDerivative(t, xj, &fj);
    ++passes;
    for (Eigen::Index k = 0; k < width; ++k) {
      double* col = column(c0 + k);
      for (Eigen::Index i = 0; i < n; ++i) col[i] = fj(i).v[k];
      xj(c0 + k).v[k] = 0.0;
    }
  }
  return passes;
}

}  // namespace drogue::core
