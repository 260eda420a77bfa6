#pragma once
/// @file
/// PIVERT (the listing's modification of IBM-SSP GELG): Gauss elimination with complete
/// pivoting. Eigen's FullPivLU is exactly that algorithm, so we use it rather than a
/// hand-written copy; what we keep from PIVERT is its acceptance test: the run stops with
/// "INCONSISTENT EQUATIONS" when a pivot falls to EPS (1e-13) times the largest element,
/// which is GELG's loss-of-significance warning IER = K that the listing treats as fatal.

#include <string>

#include <Eigen/Dense>

#include "core/models/error.h"

namespace drogue::legacy_euler {

/// The listing's EPS for PIVERT, 0.1D-12.
inline constexpr double kPivertEps = 1e-13;

/// Solves D x = e by complete pivoting; throws core::RunError naming `which` ("FOREBODY",
/// "PARACHUTE") and the elimination step (IERSW) where significance was lost.
template <int N>
Eigen::Matrix<double, N, 1> Pivert(const Eigen::Matrix<double, N, N>& d,
                                   const Eigen::Matrix<double, N, 1>& e, const char* which) {
  Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(d);
  lu.setThreshold(kPivertEps);
  if (lu.rank() < N) {
    throw core::models::RunError(std::string("INCONSISTENT EQUATIONS ON ") + which + ", IERSW=" +
                         std::to_string(lu.rank()) + " (pivot below EPS = 1e-13 of the largest)");
  }
  return lu.solve(e);
}

}  // namespace drogue::legacy_euler
