#pragma once
/// @file
/// The tether load: the 1974 quasilinear spring-damper (NASA-CR-120261 SUBR lines 3780–4340)
/// and a constant-stiffness spring-damper for TOML cases and benchmarks.
///
/// Quasilinear law. The suspension lines (NS lines, load–strain table PS/EPL, length LS, all
/// inclined at the cone half-angle σp) and the tether (NT lines, table PT/EPT, rest length LTO)
/// act in series. Per evaluation the listing builds the effective spring table
///   PSX = PS·NS·cos σp,   DELSX = EPL·LS·cos σp      (lines, projected on the axis)
///   PTX = PT·NT,          DELTX = EPT·LTO            (tether)
///   PX(I) = PSX(I),       DLX(I) = DELSX(I) + DELTX interpolated at PX(I)
/// and interpolates TENS in PX over DLX at the elongation DLT = LT − LTO. The secant stiffness
/// is KS = TENS/DLT, the damping coefficient CS = 2·CCRIT·√(KS·MPL), DAMP = CS·LTD and the
/// total TPD = TENS + DAMP. The tether is slack (TENS = DAMP = 0) when LT ≤ LTO.
///
/// Everything on the path to the state derivative is templated for ceres::Jet; table
/// segments are chosen from scalar parts (core/models/scalar_part.h). See
/// docs/legacy-reconstruction.md for the reconstruction and the choices below.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/models/scalar_part.h"

namespace drogue::core::models {

/// What to do when the elongation runs past the effective table's last point.
enum class TableOverrun {
  /// Throw RunError naming DLT and the table's end (default: past the last point the lines or
  /// tether are beyond their tabulated, i.e. ultimate, load; the 1974 program read past its
  /// arrays there).
  kError,
  /// Continue the last segment's slope and set TetherLoad::beyond_table.
  kExtrapolate,
};

/// Which loads become knots of the effective series spring.
enum class CompositeKnots {
  /// The listing's: the suspension-line loads PSX(I) only (the tether's kinks between them are
  /// linearised away). Where PSX exceeds the tether table's last load, the table ends there
  /// with one extra knot at PTX(n) (the listing read past PTX; see the reconstruction notes).
  kLegacy,
  /// Both tables' loads: the exact series combination of the two piecewise-linear springs.
  kUnion,
};

/// Immutable parameters of the quasilinear tether (SI).
struct QuasilinearTetherParams {
  std::vector<double> line_load;    ///< [N] load per suspension line, from 0 (1974: PS)
  std::vector<double> line_strain;  ///< [-] its strain, from 0 (1974: EPL)
  std::vector<double> tether_load;  ///< [N] load per tether line, from 0 (1974: PT)
  std::vector<double> tether_strain;  ///< [-] its strain, from 0 (1974: EPT)
  int suspension_line_count = 0;  ///< [-] (1974: NS)
  int tether_line_count = 0;      ///< [-] (1974: NT)
  double line_length = 0;         ///< [m] suspension line length (1974: LS)
  double tether_rest_length = 0;  ///< [m] unstretched tether length (1974: LTO)
  double damping_ratio = 0.06;    ///< [-] c/c_cr (1974: CCRIT; the report: "= 0.06")
  TableOverrun overrun = TableOverrun::kError;
  CompositeKnots knots = CompositeKnots::kLegacy;
  /// The listing lets TPD = TENS + DAMP go negative when the taut tether shortens fast (a
  /// tether that pushes). true keeps that; false clamps TPD at 0.
  bool allow_compression = true;
};

/// Throws InputError naming the field and value: tables shorter than 2 points or of unequal
/// length, not starting at (0, 0), loads or strains not strictly increasing, non-positive
/// counts or lengths, a negative damping ratio.
void ValidateQuasilinearTetherParams(const QuasilinearTetherParams& params);

/// Constant spring-damper: TENS = k·(LT − L0), DAMP = c·LTD while LT > L0, else slack.
struct LinearTetherParams {
  double stiffness = 0;    ///< [N/m] k
  double damping = 0;      ///< [N s/m] c
  double rest_length = 0;  ///< [m] L0 (1974 counterpart: LTO)
  bool allow_compression = true;  ///< as QuasilinearTetherParams::allow_compression
};

/// Throws InputError for a negative stiffness or damping or a non-positive rest length.
void ValidateLinearTetherParams(const LinearTetherParams& params);

/// The effective series spring: knots (DLX(I), PX(I)), strictly increasing, from (0, 0).
template <typename T>
struct CompositeSpringTable {
  std::vector<T> deflection;  ///< [m] (1974: DLX)
  std::vector<T> load;        ///< [N] (1974: PX)
};

/// The tether load at one instant (1974 names in brackets).
template <typename T>
struct TetherLoad {
  T elongation{};   ///< [m] LT − LTO (DLT)
  T tension{};      ///< [N] spring part (TENS)
  T damping{};      ///< [N] damper part (DAMP)
  T total{};        ///< [N] TENS + DAMP (TPD)
  T stiffness{};    ///< [N/m] secant stiffness TENS/DLT (KS); 0 when slack, see ReportedStiffness
  T damping_coefficient{};  ///< [N s/m] (CS)
  bool taut = false;          ///< LT > LTO
  bool beyond_table = false;  ///< DLT past the table's last point (kExtrapolate only)
};

/// The listing prints KS from its last taut evaluation while the tether is slack; this
/// returns that value given the previous reported one.
inline double ReportedStiffness(const TetherLoad<double>& load, double previous_reported) {
  return load.taut ? load.stiffness : previous_reported;
}

namespace tether_internal {

/// Points of a load–strain table kept in place by PointBuffer (the 1974 deck's 8 slots per
/// table); the composite table of two such tables has at most 2·8 + 1 knots.
inline constexpr std::size_t kInlineTablePoints = 8;
inline constexpr std::size_t kInlineCompositeKnots = 2 * kInlineTablePoints + 1;

/// A sequence of at most `capacity` elements (fixed at construction) stored in place when
/// capacity ≤ kInline and on the heap otherwise: the per-evaluation tables of the quasilinear
/// law allocate nothing for tables of the deck's size. Not copyable (it may point into itself).
template <typename T, std::size_t kInline>
class PointBuffer {
 public:
  explicit PointBuffer(std::size_t capacity) {
    if (capacity > kInline) Spill(capacity);
  }
  PointBuffer(const PointBuffer&) = delete;
  PointBuffer& operator=(const PointBuffer&) = delete;

  void push_back(const T& value) { data_[size_++] = value; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  const T& back() const { return data_[size_ - 1]; }

 private:
  // The heap's room (a table larger than the deck's). Out of line: a flattened caller
  // (MultibodySystem::CalcPairDerivative) keeps this cold path out of its code.
  [[gnu::noinline]] void Spill(std::size_t capacity) {
    spill_.resize(capacity);
    data_ = spill_.data();
  }

  std::array<T, kInline> inline_{};
  std::vector<T> spill_;
  T* data_ = inline_.data();
  std::size_t size_ = 0;
};

/// Index i ≥ 1 of the segment [xs[i−1], xs[i]] holding x (by scalar parts), clamped to the
/// first and last segments. Xs: std::vector or PointBuffer.
template <class Xs, typename T>
std::size_t FindSegment(const Xs& xs, const T& x) {
  const double v = ScalarPart(x);
  std::size_t i = 1;
  while (i + 1 < xs.size() && v > ScalarPart(xs[i])) ++i;
  return i;
}

/// Linear interpolation (or extrapolation) of ys over xs on segment i.
template <class Xs, class Ys, typename T>
T OnSegment(const Xs& xs, const Ys& ys, const T& x, std::size_t i) {
  return ys[i - 1] + (ys[i] - ys[i - 1]) * ((x - xs[i - 1]) / (xs[i] - xs[i - 1]));
}

template <class Xs, class Ys, typename T>
T Interpolate(const Xs& xs, const Ys& ys, const T& x) {
  return OnSegment(xs, ys, x, FindSegment(xs, x));
}

/// The effective series spring's knots for one cone cosine csigp, without heap allocation
/// for tables of the deck's size: the loads PX (all of them, at construction) and each
/// knot's deflection DLX(k) on demand, so that a lookup evaluates only the knots up to its
/// segment. Throws RunError unless 0 < csigp ≤ 1.
template <typename T>
class CompositeSpringKnots {
 public:
  CompositeSpringKnots(const QuasilinearTetherParams& p, const T& csigp);
  CompositeSpringKnots(const CompositeSpringKnots&) = delete;
  CompositeSpringKnots& operator=(const CompositeSpringKnots&) = delete;

  std::size_t size() const { return load_.size(); }
  /// [N] PX(k), k < size().
  const T& load(std::size_t k) const { return load_[k]; }
  /// [m] DLX(k) = the lines' deflection at PX(k) + the tether's (the same expression for every
  /// caller, so values agree bit for bit).
  T deflection(std::size_t k) const {
    return Interpolate(psx_, delsx_, load_[k]) + Interpolate(ptx_, deltx_, load_[k]);
  }

 private:
  PointBuffer<T, kInlineTablePoints> psx_, delsx_;      // lines, projected on the axis
  PointBuffer<double, kInlineTablePoints> ptx_, deltx_;  // tether
  PointBuffer<T, kInlineCompositeKnots> load_;
};

[[noreturn]] void ThrowCone(double csigp);
[[noreturn]] void ThrowMass(double mass);
[[noreturn]] void ThrowOverrun(double dlt, double dlx_end, double px_end);

}  // namespace tether_internal

/// Builds the effective series spring for cone cosine csigp = cos σp (CSIGP, from
/// CalcDeceleratorMassProperties). Throws RunError unless 0 < csigp ≤ 1.
template <typename T>
CompositeSpringTable<T> BuildCompositeSpringTable(const QuasilinearTetherParams& p,
                                                  const T& csigp) {
  const tether_internal::CompositeSpringKnots<T> knots(p, csigp);
  CompositeSpringTable<T> table;
  for (std::size_t k = 0; k < knots.size(); ++k) {
    table.load.push_back(knots.load(k));
    table.deflection.push_back(knots.deflection(k));
  }
  return table;
}

template <typename T>
tether_internal::CompositeSpringKnots<T>::CompositeSpringKnots(const QuasilinearTetherParams& p,
                                                              const T& csigp)
    : psx_(p.line_load.size()), delsx_(p.line_load.size()), ptx_(p.tether_load.size()),
      deltx_(p.tether_load.size()), load_(p.line_load.size() + p.tether_load.size() + 1) {
  const double c = ScalarPart(csigp);
  if (!(c > 0 && c <= 1)) ThrowCone(c);
  const std::size_t ns = p.line_load.size();
  const std::size_t nt = p.tether_load.size();
  for (std::size_t i = 0; i < ns; ++i) {
    psx_.push_back(p.line_load[i] * p.suspension_line_count * csigp);
    delsx_.push_back(p.line_strain[i] * p.line_length * csigp);
  }
  for (std::size_t j = 0; j < nt; ++j) {
    ptx_.push_back(p.tether_load[j] * p.tether_line_count);
    deltx_.push_back(p.tether_strain[j] * p.tether_rest_length);
  }
  const double ptx_end = ptx_.back();
  const double psx_end = ScalarPart(psx_.back());

  if (p.knots == CompositeKnots::kLegacy) {
    for (std::size_t i = 0; i < ns && ScalarPart(psx_[i]) <= ptx_end; ++i) load_.push_back(psx_[i]);
  } else {
    std::size_t i = 0, j = 0;
    while (i < ns || j < nt) {  // merge two increasing sequences by scalar part
      const bool take_line = j >= nt || (i < ns && ScalarPart(psx_[i]) <= ptx_[j]);
      const T next = take_line ? psx_[i] : T(ptx_[j]);
      if (take_line) ++i; else ++j;
      const double v = ScalarPart(next);
      if (v > std::min(psx_end, ptx_end)) continue;
      if (!load_.empty() && !(v > ScalarPart(load_.back()))) continue;
      load_.push_back(next);
    }
  }
  // The table ends at the smaller of the two tables' last loads.
  if (psx_end > ptx_end && ScalarPart(load_.back()) < ptx_end) load_.push_back(T(ptx_end));
}

/// The quasilinear tether load for cone cosine csigp (CSIGP), tether length lt (LT, the
/// distance between the confluence points), its rate ltd (LTD) and the decelerator's apparent
/// longitudinal mass mpl (MPL). Throws RunError for csigp outside (0, 1], mpl ≤ 0, or (with
/// TableOverrun::kError) an elongation past the table.
///
/// The overload with load_scale and damping_ratio takes those two as scalars T (so that a
/// ceres::Jet gives ∂/∂ of them): the spring part TENS is load_scale times the table's (all
/// line and tether loads scaled alike), and damping_ratio replaces p.damping_ratio. With
/// load_scale = 1 and damping_ratio = p.damping_ratio it is the plain law, bit for bit.
template <typename T>
TetherLoad<T> CalcQuasilinearTetherLoad(const QuasilinearTetherParams& p, const T& csigp,
                                        const T& lt, const T& ltd, const T& mpl) {
  return CalcQuasilinearTetherLoad(p, csigp, lt, ltd, mpl, T(1.0), T(p.damping_ratio));
}
template <typename T>
TetherLoad<T> CalcQuasilinearTetherLoad(const QuasilinearTetherParams& p, const T& csigp,
                                        const T& lt, const T& ltd, const T& mpl,
                                        const T& load_scale, const T& damping_ratio) {
  using std::sqrt;
  TetherLoad<T> out;
  out.elongation = lt - p.tether_rest_length;
  if (!(ScalarPart(out.elongation) > 0)) {  // slack (listing: IF (LT.LE.LTO) GO TO 30)
    out.tension = out.damping = out.total = out.stiffness = out.damping_coefficient = T(0.0);
    return out;
  }
  if (!(ScalarPart(mpl) > 0)) tether_internal::ThrowMass(ScalarPart(mpl));
  out.taut = true;
  // The effective table for this CSIGP (it follows the inflation), built in place; the
  // segment search of FindSegment over DLX, evaluating DLX only up to the segment (and at the
  // end, for the overrun test).
  const tether_internal::CompositeSpringKnots<T> knots(p, csigp);
  const std::size_t n = knots.size();
  const double dlt = ScalarPart(out.elongation);
  const T dlx_end = knots.deflection(n - 1);
  std::size_t i = 1;
  T dlx_lo = knots.deflection(0), dlx_hi = knots.deflection(1);
  while (i + 1 < n && dlt > ScalarPart(dlx_hi)) {
    ++i;
    dlx_lo = dlx_hi;
    dlx_hi = knots.deflection(i);
  }
  if (dlt > ScalarPart(dlx_end)) {
    if (p.overrun == TableOverrun::kError) {
      tether_internal::ThrowOverrun(dlt, ScalarPart(dlx_end), ScalarPart(knots.load(n - 1)));
    }
    out.beyond_table = true;
  }
  // OnSegment's expression on segment i.
  const T& px_lo = knots.load(i - 1);
  out.tension =
      (px_lo + (knots.load(i) - px_lo) * ((out.elongation - dlx_lo) / (dlx_hi - dlx_lo))) *
      load_scale;
  out.stiffness = out.tension / out.elongation;  // secant KS; DLT > 0 here
  out.damping_coefficient = 2.0 * damping_ratio * sqrt(out.stiffness * mpl);
  out.damping = out.damping_coefficient * ltd;
  out.total = out.tension + out.damping;
  if (!p.allow_compression && ScalarPart(out.total) < 0) out.total = T(0.0);
  return out;
}

/// The constant spring-damper tether load for length lt and rate ltd; the overload with
/// stiffness_scale (a scalar T, for ∂/∂ of it) multiplies k by it (1: the plain law exactly).
template <typename T>
TetherLoad<T> CalcLinearTetherLoad(const LinearTetherParams& p, const T& lt, const T& ltd) {
  return CalcLinearTetherLoad(p, lt, ltd, T(1.0));
}
template <typename T>
TetherLoad<T> CalcLinearTetherLoad(const LinearTetherParams& p, const T& lt, const T& ltd,
                                   const T& stiffness_scale) {
  TetherLoad<T> out;
  out.elongation = lt - p.rest_length;
  if (!(ScalarPart(out.elongation) > 0)) {
    out.tension = out.damping = out.total = out.stiffness = out.damping_coefficient = T(0.0);
    return out;
  }
  out.taut = true;
  out.stiffness = p.stiffness * stiffness_scale;
  out.damping_coefficient = T(p.damping);
  out.tension = p.stiffness * out.elongation * stiffness_scale;
  out.damping = p.damping * ltd;
  out.total = out.tension + out.damping;
  if (!p.allow_compression && ScalarPart(out.total) < 0) out.total = T(0.0);
  return out;
}

}  // namespace drogue::core::models
