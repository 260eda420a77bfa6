#pragma once
/// @file
/// The physical checks of an inertia tensor about a c.g.: positive definite (every principal
/// moment > 0) and the triangle inequality of its principal moments (the largest at most the
/// sum of the others: a mass distribution with these moments exists). One copy, used by the
/// directly given tensor (core/io/toml_bodies.h), the 1974 items IXB … IYZB of a deck or a
/// TOML pair case (core/io/case_relations.h) and a host after a pack leaves it
/// (core/sequence/apply_actions.h). Symmetry is the caller's: a tensor built from the 1974
/// items is symmetric by construction, one typed as 3 rows is checked where it is read.
/// (The multibody model's and the pair's c.g. tensor keep their positive-definite check
/// alone: the quaternion tests' smooth case has a c.g. tensor 4 % past the triangle.)

#include <optional>
#include <string>

#include <Eigen/Core>

namespace drogue::core::models {

/// [-] relative slack of the triangle inequality: a thin rod or plate sits on it exactly, up
/// to rounding of its printed moments.
inline constexpr double kInertiaTriangleTolerance = 1e-9;

/// What is wrong with the symmetric tensor I, a phrase that follows the tensor's name and
/// value ("is not positive definite (smallest principal moment -5)", "has principal moments
/// 1, 2, 10: the largest exceeds the sum of the others, which no mass distribution gives"),
/// numbers as `format` prints them; nullopt when it is physical. A non-finite entry is
/// reported as not positive definite.
std::optional<std::string> InertiaTensorFault(const Eigen::Matrix3d& I,
                                              std::string (*format)(double));

}  // namespace drogue::core::models
