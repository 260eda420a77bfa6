#pragma once
/// @file
/// An exact attitude and body-rate history of a single body — the torque-free references of
/// validation/torque_free_rigid_body (columns time_s; p_rad_s q_rad_s r_rad_s or
/// wx/wy/wz_body_rad_s; quat0_body_to_inertial (or _to_world) quat1 quat2 quat3, scalar
/// first, body → inertial) — read, mapped to the 1974 axes, evaluated at any time inside it,
/// and the errors of both formulations' compared rows against it: overall and around each
/// freeze window of the legacy run (docs/validation.md, "compare against exact").
///
/// Frames: NESC (and the JSBSim top's) axes map to the 1974 ones by a half turn about x,
/// T = diag(1, −1, −1), for inertial and body axes alike: R_IB(1974) = T R_IB T, i.e.
/// q → (q0, q1, −q2, −q3), and ω_IB_B(1974) = T ω.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/compare/divergence.h"
#include "core/output/output_schema.h"

namespace drogue::core::compare {

/// The axes the exact file is written in.
enum class ExactFrame {
  kNesc,  ///< NESC / JSBSim: x forward/north, y right/east, z down; mapped by T
  k1974,  ///< already the 1974 axes (X nose / downrange, Z up): taken as is
};

/// "nesc" or "1974"; empty for anything else.
std::optional<ExactFrame> ExactFrameByName(std::string_view name);
std::string_view ExactFrameName(ExactFrame frame);

/// How the exact state is evaluated between the file's samples (at a sample it is used as is).
enum class ExactInterpolation {
  /// Integrate the torque-free Euler equations and quaternion kinematics with the case's
  /// inertia from the nearest sample (RK4, |ω|·h ≤ kPropagationAngle). Exact to rounding for
  /// a torque-free reference of that inertia; the same from the other neighbour gives the
  /// error estimate (it also exposes a reference that is not torque-free for that inertia).
  kTorqueFree,
  /// Slerp the quaternion and interpolate the rates linearly. Error ≈ h²/8·|ω̇| (attitude)
  /// and h²/8·|ω̈| (rates) to leading order; the estimate is twice that, from the samples'
  /// differences: ~1e-3 rad on the top (h = 1/60 s), ~1e-6 rad on the brick (0.01 s).
  kSlerp,
};
std::optional<ExactInterpolation> ExactInterpolationByName(std::string_view name);
std::string_view ExactInterpolationName(ExactInterpolation method);

/// Rotation angle per RK4 substep of the torque-free propagation: its local error
/// ~(|ω|h)⁵/120 ≈ 1e-17 is below rounding.
inline constexpr double kPropagationAngle = 1e-3;  // [rad]

/// A row time within this of a sample is at the sample: far above the rounding of the file's
/// 17-digit times and of the runs' t += DT (~1e-13 s), far below any sample interval.
inline constexpr double kExactTimeMatch = 1e-9;  // [s]

/// The exact history in 1974 axes (immutable once read).
struct ExactReference {
  std::string path;
  ExactFrame frame = ExactFrame::kNesc;
  std::vector<double> t;                 ///< [s] increasing
  std::vector<Eigen::Quaterniond> q_IB;  ///< body → inertial (1974 axes), unit
  std::vector<Eigen::Vector3d> w_IB_B;   ///< [rad/s] body rates in 1974 body axes
};

/// Reads and maps a file. Throws InputError naming the file and the missing or bad column
/// (or row) for a file that cannot be opened, lacks a column, has a non-number, fewer than
/// two rows, or times that do not increase.
ExactReference ReadExactReference(const std::string& path, ExactFrame frame);

/// The exact state at one time.
struct ExactState {
  Eigen::Quaterniond q_IB;
  Eigen::Vector3d w_IB_B;  ///< [rad/s]
  bool interpolated = false;  ///< false: a sample (within kExactTimeMatch)
  double attitude_estimate = 0;  ///< [rad] interpolation error estimate (0 at a sample)
  double rate_estimate = 0;      ///< [rad/s]
};

/// The exact state at `t` [s]; empty outside the file's span. `I_B` [kg m²] is the body's
/// inertia in 1974 body axes (used by kTorqueFree only).
std::optional<ExactState> EvaluateExact(const ExactReference& exact, double t,
                                        ExactInterpolation method, const Eigen::Matrix3d& I_B);

/// The four error series against the exact solution, in report order.
enum class ExactSeries : std::size_t {
  kLegacyAttitude,     ///< [rad] relative-rotation angle, legacy (1974 Euler angles) vs exact
  kLegacyRates,        ///< [rad/s] |ω_legacy − ω_exact|
  kReferenceAttitude,  ///< [rad] quaternion formulation vs exact
  kReferenceRates,     ///< [rad/s]
};
inline constexpr std::size_t kExactSeriesCount = 4;

/// Key of a series in the reports ("legacy_attitude" …) and its dimension's Quantity.
std::string_view ExactSeriesKey(ExactSeries s);
Quantity ExactSeriesQuantity(ExactSeries s);

/// Max / RMS / time of max of one series over the rows inside the file's span.
struct ExactStats {
  double max = 0, rms = 0, t_max = 0;  ///< [SI], [SI], [s]
};

/// Both formulations' errors against the exact solution at the comparison's rows.
struct ExactErrors {
  std::string path;
  ExactFrame frame = ExactFrame::kNesc;
  ExactInterpolation interpolation = ExactInterpolation::kTorqueFree;
  /// Per compared row (Divergence::t): the error, NaN outside the file's span.
  std::array<std::vector<double>, kExactSeriesCount> series;
  std::vector<bool> interpolated;  ///< per compared row
  std::size_t rows_at_samples = 0, rows_interpolated = 0, rows_outside = 0;
  double attitude_estimate = 0;  ///< [rad] max interpolation error estimate over the rows
  double rate_estimate = 0;      ///< [rad/s]
  std::array<ExactStats, kExactSeriesCount> stats;
  /// Parallel to Divergence::windows: each series at the window's t_before and t_after rows.
  std::vector<std::array<WindowErrors, kExactSeriesCount>> windows;
};

/// Errors of the legacy and reference rows (all of both runs, aligned as CalcDivergence
/// aligns them, `time_tolerance` the same) against `exact`, at the rows of `d`.
ExactErrors CalcExactErrors(const ExactReference& exact, ExactInterpolation method,
                            const Eigen::Matrix3d& I_B, const std::vector<output::OutputRow>& legacy,
                            const std::vector<output::OutputRow>& reference, const Divergence& d,
                            double time_tolerance);

}  // namespace drogue::core::compare
