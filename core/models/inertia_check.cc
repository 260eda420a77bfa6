#include "core/models/inertia_check.h"

#include <Eigen/Eigenvalues>

namespace drogue::core::models {

std::optional<std::string> InertiaTensorFault(const Eigen::Matrix3d& I,
                                              std::string (*format)(double)) {
  if (!I.allFinite()) return std::string("is not positive definite (a non-finite entry)");
  // Ascending: the only triangle inequality that can fail is I3 ≤ I1 + I2.
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(moments(0) > 0)) {
    return "is not positive definite (smallest principal moment " + format(moments(0)) + ")";
  }
  if (moments(2) > (moments(0) + moments(1)) * (1.0 + kInertiaTriangleTolerance)) {
    return "has principal moments " + format(moments(0)) + ", " + format(moments(1)) + ", " +
           format(moments(2)) +
           ": the largest exceeds the sum of the others, which no mass distribution gives";
  }
  return std::nullopt;
}

}  // namespace drogue::core::models
