#pragma once
/// @file
/// Tabulated aerodynamic coefficients and their interpolation exactly as NASA-CR-120261's
/// listing does it: subroutine INTERP (3-D, forebody) and SUBR's inline bilinear code
/// (2-D, decelerator). On each axis the segment is found by searching from the second node
/// while x > node (so a value on a node uses the segment below it), and the weights are
/// linear; the listing works in degrees, we in radians — the weights are identical.
///
/// Departure from the listing, by design: outside an axis the listing extrapolates (below
/// the first node) or reads past the array (above the last); here the lookup clamps to the
/// edge and records it in a ClampLog so the run summary can report table-edge clamping.
///
/// Immutable tables (built once from the Case) are kept apart from the mutable ClampLog.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/models/scalar_part.h"

namespace drogue::core::models {

/// One strictly increasing axis of a table.
class AeroAxis {
 public:
  /// Validates `nodes` (at least 2, finite, strictly increasing); throws InputError naming
  /// the table, the axis, the 1-based index and the value otherwise.
  AeroAxis(const std::string& table, std::string axis_name, std::vector<double> nodes);
  const std::string& name() const { return name_; }
  const std::vector<double>& nodes() const { return nodes_; }
  std::size_t size() const { return nodes_.size(); }
  double front() const { return nodes_.front(); }
  double back() const { return nodes_.back(); }

 private:
  std::string name_;
  std::vector<double> nodes_;
};

/// How often one axis of one table was clamped, and how far.
struct ClampRecord {
  std::string table;             ///< e.g. "CA"
  std::string axis;              ///< e.g. "alpha"
  std::int64_t count_below = 0;  ///< lookups below the first node
  std::int64_t count_above = 0;  ///< lookups above the last node
  double lowest = 0;             ///< most extreme value below (axis units, SI), if any
  double highest = 0;            ///< most extreme value above, if any
  double axis_front = 0;         ///< the axis range, for the report
  double axis_back = 0;
};

/// Mutable tally of table-edge clamping during a run (one per simulation).
class ClampLog {
 public:
  void Record(const std::string& table, const AeroAxis& axis, double value);
  const std::vector<ClampRecord>& records() const { return records_; }
  bool empty() const { return records_.empty(); }
  /// One line per clamped table axis ("CA alpha: 3 below [0, 3.14] (min -0.1), …").
  std::string Summary() const;

 private:
  std::vector<ClampRecord> records_;
};

/// Where x falls on an axis: segment [upper − 1, upper] and the weight of node `upper`.
template <typename T>
struct AxisPosition {
  std::size_t upper;  ///< 1 … size − 1 (the listing's I, J, K, 0-based)
  T weight;           ///< (x − x[upper−1]) / (x[upper] − x[upper−1]) in [0, 1] (PHISL …)
};

/// Throws RunError naming the table and axis (NaN lookup).
[[noreturn]] void ThrowNanLookup(const std::string& table, const AeroAxis& axis);

/// Whether two axes have the same nodes bit for bit (not by ==, which equates −0.0 and +0.0:
/// LocateOnAxis on either then gives the same positions and weights at any point).
inline bool SameNodes(const AeroAxis& a, const AeroAxis& b) {
  return a.size() == b.size() &&
         std::memcmp(a.nodes().data(), b.nodes().data(), a.size() * sizeof(double)) == 0;
}

/// Records in `log` (when given) a lookup at xs outside `axis`, as LocateOnAxis does.
inline void RecordIfOutside(const std::string& table, const AeroAxis& axis, double xs,
                            ClampLog* log) {
  if (log != nullptr && (xs < axis.front() || xs > axis.back())) log->Record(table, axis, xs);
}

/// The listing's search and weight on one axis; clamps (weight 0 or 1, constant, so zero
/// derivative) outside and records it in `log` when given.
template <typename T>
AxisPosition<T> LocateOnAxis(const std::string& table, const AeroAxis& axis, const T& x,
                             ClampLog* log) {
  const double xs = ScalarPart(x);
  const std::vector<double>& n = axis.nodes();
  if (xs != xs) ThrowNanLookup(table, axis);
  if (xs < n.front()) {
    if (log != nullptr) log->Record(table, axis, xs);
    return {1, T(0.0)};
  }
  if (xs > n.back()) {
    if (log != nullptr) log->Record(table, axis, xs);
    return {n.size() - 1, T(1.0)};
  }
  std::size_t i = 1;  // the listing's "I = 2 / IF (X .LE. XX(I)) GO TO … / I = I + 1"
  while (xs > n[i]) ++i;
  return {i, (x - n[i - 1]) / (n[i] - n[i - 1])};
}

/// Where one lookup point falls on a table's three axes (AeroTable3::Locate).
template <typename T>
struct AeroPoint3 {
  AxisPosition<T> roll, alpha, mach;
};

/// Where one lookup point falls on a table's two axes (AeroTable2::Locate).
template <typename T>
struct AeroPoint2 {
  AxisPosition<T> mach, alpha;
};

/// A forebody coefficient C(φ_i, α, M) (1974: CCA(I, J, K) … read by INTERP).
class AeroTable3 {
 public:
  /// Builds and validates from the Case's table; `name` ("CA", "CLMQ" …) is used in errors
  /// and in the clamp log. Throws InputError on a bad axis or a values size mismatch.
  AeroTable3(std::string name, const Table3& data);

  /// The coefficient at roll `roll` [rad] (the folded PHIAE), angle of attack `alpha` [rad],
  /// Mach `mach`, as INTERP: bilinear in (φ, α) at the two Mach nodes, then linear in Mach.
  template <typename T>
  T Interpolate(const T& roll, const T& alpha, const T& mach, ClampLog* log = nullptr) const {
    return InterpolateAt(Locate(roll, alpha, mach, log));
  }

  /// The point's positions on the roll, alpha and Mach axes (in that order, as Interpolate
  /// searches them: the first NaN or clamp is reported under this table's name).
  template <typename T>
  AeroPoint3<T> Locate(const T& roll, const T& alpha, const T& mach, ClampLog* log) const {
    return AeroPoint3<T>{LocateOnAxis(name_, roll_, roll, log),
                         LocateOnAxis(name_, alpha_, alpha, log),
                         LocateOnAxis(name_, mach_, mach, log)};
  }

  /// Whether `other` has this table's axes node for node (SameNodes: so Locate gives both the
  /// same positions at any point).
  bool SameAxesAs(const AeroTable3& other) const {
    return SameNodes(roll_, other.roll_) && SameNodes(alpha_, other.alpha_) &&
           SameNodes(mach_, other.mach_);
  }

  /// Interpolate(roll, alpha, mach, log) given `located`, the point located on a table with
  /// the same axes (SameAxesAs): the clamps are recorded under this table's name as Locate
  /// would, and the value is the same bit for bit.
  template <typename T>
  T InterpolateShared(const AeroPoint3<T>& located, const T& roll, const T& alpha,
                      const T& mach, ClampLog* log) const {
    RecordIfOutside(name_, roll_, ScalarPart(roll), log);
    RecordIfOutside(name_, alpha_, ScalarPart(alpha), log);
    RecordIfOutside(name_, mach_, ScalarPart(mach), log);
    return InterpolateAt(located);
  }

  /// The coefficient at a located point (of Locate on this table's axes).
  template <typename T>
  T InterpolateAt(const AeroPoint3<T>& point) const {
    const AxisPosition<T>& pi = point.roll;
    const AxisPosition<T>& pj = point.alpha;
    const AxisPosition<T>& pk = point.mach;
    const std::size_t i = pi.upper, j = pj.upper, k = pk.upper;
    // INTERP: CF1 at Mach node K, CF2 at K−1; each = P(J−1) + (P(J) − P(J−1))·ALPSL with
    // P(j) = (C(I, j) − C(I−1, j))·PHISL + C(I−1, j); CF = AMSL·(CF1 − CF2) + CF2.
    auto at_mach = [&](std::size_t kk) -> T {
      const T p_lo = (at(i, j - 1, kk) - at(i - 1, j - 1, kk)) * pi.weight + at(i - 1, j - 1, kk);
      const T p_hi = (at(i, j, kk) - at(i - 1, j, kk)) * pi.weight + at(i - 1, j, kk);
      return p_lo + (p_hi - p_lo) * pj.weight;
    };
    const T cf1 = at_mach(k);
    const T cf2 = at_mach(k - 1);
    return pk.weight * (cf1 - cf2) + cf2;
  }

  const std::string& name() const { return name_; }
  const AeroAxis& roll_axis() const { return roll_; }
  const AeroAxis& alpha_axis() const { return alpha_; }
  const AeroAxis& mach_axis() const { return mach_; }
  /// C at nodes (roll i, alpha j, mach k), 0-based.
  double at(std::size_t i, std::size_t j, std::size_t k) const {
    return values_[(k * alpha_.size() + j) * roll_.size() + i];
  }

 private:
  std::string name_;
  AeroAxis roll_, alpha_, mach_;
  std::vector<double> values_;
};

/// A decelerator coefficient C(M, α) (1974: CCAP(I = Mach, J = α), SUBR's inline code).
class AeroTable2 {
 public:
  AeroTable2(std::string name, const Table2& data);

  /// The coefficient at Mach `mach` and angle of attack `alpha` [rad]: linear in Mach at the
  /// two α nodes, then linear in α (SUBR 2510–2590).
  template <typename T>
  T Interpolate(const T& mach, const T& alpha, ClampLog* log = nullptr) const {
    return InterpolateAt(Locate(mach, alpha, log));
  }

  /// The point's positions on the Mach and alpha axes (in that order, as Interpolate).
  template <typename T>
  AeroPoint2<T> Locate(const T& mach, const T& alpha, ClampLog* log) const {
    return AeroPoint2<T>{LocateOnAxis(name_, mach_, mach, log),
                         LocateOnAxis(name_, alpha_, alpha, log)};
  }

  /// Whether `other` has this table's axes node for node.
  bool SameAxesAs(const AeroTable2& other) const {
    return SameNodes(mach_, other.mach_) && SameNodes(alpha_, other.alpha_);
  }

  /// Interpolate(mach, alpha, log) given `located` on a table with the same axes (as
  /// AeroTable3::InterpolateShared).
  template <typename T>
  T InterpolateShared(const AeroPoint2<T>& located, const T& mach, const T& alpha,
                      ClampLog* log) const {
    RecordIfOutside(name_, mach_, ScalarPart(mach), log);
    RecordIfOutside(name_, alpha_, ScalarPart(alpha), log);
    return InterpolateAt(located);
  }

  /// The coefficient at a located point (of Locate on this table's axes).
  template <typename T>
  T InterpolateAt(const AeroPoint2<T>& point) const {
    const AxisPosition<T>& pi = point.mach;
    const AxisPosition<T>& pj = point.alpha;
    const std::size_t i = pi.upper, j = pj.upper;
    const T c_lo = (at(i, j - 1) - at(i - 1, j - 1)) * pi.weight + at(i - 1, j - 1);
    const T c_hi = (at(i, j) - at(i - 1, j)) * pi.weight + at(i - 1, j);
    return c_lo + (c_hi - c_lo) * pj.weight;
  }

  const std::string& name() const { return name_; }
  const AeroAxis& mach_axis() const { return mach_; }
  const AeroAxis& alpha_axis() const { return alpha_; }
  /// C at nodes (mach i, alpha j), 0-based.
  double at(std::size_t i, std::size_t j) const { return values_[j * mach_.size() + i]; }

 private:
  std::string name_;
  AeroAxis mach_, alpha_;
  std::vector<double> values_;
};

}  // namespace drogue::core::models
