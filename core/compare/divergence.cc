#include "core/compare/divergence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "core/models/error.h"
#include "core/models/euler_kinematics_1974.h"

using drogue::core::models::CalcCp;
using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::models::RotationBIFrom1974;
using drogue::core::models::SinesOfP1974;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

namespace drogue::core::compare {
namespace {

using units::Dimension;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Vector3d Columns(const OutputRow& r, std::size_t i0, std::size_t i1, std::size_t i2) {
  return Eigen::Vector3d(r[i0], r[i1], r[i2]);
}

/// X_pb in inertial axes from the 1974 decelerator angles: the first row of [Cp] (eq. 6).
Eigen::Vector3d DeceleratorAxisFromEuler(const OutputRow& r) {
  return CalcCp(SinesOfP1974(r[col::PSIPE], r[col::THEPE])).row(0).transpose();
}

/// X_pb in inertial axes from QP0..QP3 (decelerator body → inertial, scalar first).
Eigen::Vector3d DeceleratorAxisFromQuaternion(const OutputRow& r) {
  const Eigen::Quaterniond q(r[col::QP0], r[col::QP1], r[col::QP2], r[col::QP3]);
  return q.normalized() * Eigen::Vector3d::UnitX();
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));  // accurate at small and large angles
}

/// NaN when the difference involves a column a run leaves empty.
double NormOrNaN(const Eigen::Vector3d& v) { return v.allFinite() ? v.norm() : kNaN; }

/// Magnitude of the reference's quantity (for relative thresholds).
double Magnitude(Quantity q, const OutputRow& r) {
  switch (q) {
    case Quantity::kTension: return std::abs(r[col::TENS]);
    case Quantity::kForce: return NormOrNaN(Columns(r, col::FX, col::FY, col::FZ));
    case Quantity::kMoment: return NormOrNaN(Columns(r, col::TXB, col::TYB, col::TZB));
    default: return kNaN;
  }
}

/// Parses a finite double, all of `text`.
std::optional<double> ParseNumber(std::string_view text) {
  // std::from_chars for double is not in every libstdc++ this builds with; strtod on a copy.
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

const std::array<QuantityInfo, kQuantityCount>& Quantities() {
  static const std::array<QuantityInfo, kQuantityCount> kInfo{{
      {"attitude", "forebody attitude: angle of the relative rotation", Dimension::kAngle, false},
      {"decelerator_axis", "decelerator axis X_pb: angle between the two", Dimension::kAngle,
       false},
      {"body_rates", "forebody body rates |d omega_IB_B|", Dimension::kAngularRate, false},
      {"position", "forebody position of O |d p|", Dimension::kLength, false},
      {"velocity", "forebody velocity of O |d v|", Dimension::kVelocity, false},
      {"tension", "tether tension |d TENS|", Dimension::kForce, true},
      {"force", "forebody total force |d (FX FY FZ)|", Dimension::kForce, true},
      {"moment", "forebody aero moment at O |d (TXB TYB TZB)|", Dimension::kTorque, true},
  }};
  return kInfo;
}

std::optional<Quantity> QuantityByKey(std::string_view key) {
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    if (Quantities()[i].key == key) return static_cast<Quantity>(i);
  }
  return std::nullopt;
}

Thresholds DefaultThresholds() {
  constexpr double kDeg = units::kPi / 180.0;
  constexpr double kFoot = units::kMetrePerFoot;
  Thresholds t{};
  t[static_cast<std::size_t>(Quantity::kAttitude)] = 0.1 * kDeg;
  t[static_cast<std::size_t>(Quantity::kDeceleratorAxis)] = 0.1 * kDeg;
  t[static_cast<std::size_t>(Quantity::kBodyRates)] = 0.1 * kDeg;
  t[static_cast<std::size_t>(Quantity::kPosition)] = 0.1 * kFoot;
  t[static_cast<std::size_t>(Quantity::kVelocity)] = 0.1 * kFoot;
  t[static_cast<std::size_t>(Quantity::kTension)] = 0.01;
  t[static_cast<std::size_t>(Quantity::kForce)] = 0.01;
  t[static_cast<std::size_t>(Quantity::kMoment)] = 0.01;
  return t;
}

double ThresholdForDisplay(Quantity q, double value, units::UnitSystem system) {
  const QuantityInfo& info = Quantities()[static_cast<std::size_t>(q)];
  return info.relative ? 100.0 * value : units::FromSi(value, info.dimension, system);
}

std::string DisplayUnit(Quantity q, units::UnitSystem system) {
  const QuantityInfo& info = Quantities()[static_cast<std::size_t>(q)];
  return info.relative ? "%" : std::string(units::UnitSymbol(info.dimension, system));
}

void SetThreshold(std::string_view spec, units::UnitSystem system, Thresholds* thresholds) {
  const std::size_t eq = spec.find('=');
  std::string keys;
  for (const QuantityInfo& info : Quantities()) keys += (keys.empty() ? "" : ", ") + std::string(info.key);
  if (eq == std::string_view::npos) {
    throw InputError("--threshold '" + std::string(spec) + "': expected KEY=VALUE, KEY one of " +
                     keys);
  }
  const std::string_view key = spec.substr(0, eq);
  const std::optional<Quantity> q = QuantityByKey(key);
  if (!q) {
    throw InputError("--threshold: unknown quantity '" + std::string(key) + "' (one of " + keys +
                     ")");
  }
  const std::optional<double> v = ParseNumber(spec.substr(eq + 1));
  if (!v || *v <= 0) {
    throw InputError("--threshold " + std::string(key) + ": '" + std::string(spec.substr(eq + 1)) +
                     "' is not a positive number (" + DisplayUnit(*q, system) + ")");
  }
  const QuantityInfo& info = Quantities()[static_cast<std::size_t>(*q)];
  (*thresholds)[static_cast<std::size_t>(*q)] =
      info.relative ? *v / 100.0 : units::ToSi(*v, info.dimension, system);
}

double RelativeRotationAngle(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const Eigen::Quaterniond qa(R_a), qb(R_b);
  const Eigen::Quaterniond rel = qa.normalized().conjugate() * qb.normalized();
  // |w| folds q and −q (the same rotation) together, so the angle is in [0, π].
  return 2.0 * std::atan2(rel.vec().norm(), std::abs(rel.w()));
}

Eigen::Matrix3d ForebodyRotationFromEuler(const OutputRow& row) {
  return RotationBIFrom1974({row[col::PSIE], row[col::THEE], row[col::PHIE]}).transpose();
}

Eigen::Matrix3d ForebodyRotationFromQuaternion(const OutputRow& row) {
  const Eigen::Quaterniond q(row[col::Q0], row[col::Q1], row[col::Q2], row[col::Q3]);
  return q.normalized().toRotationMatrix();
}

double Difference(Quantity q, const OutputRow& a, const OutputRow& ref, AttitudeSource a_source) {
  const bool euler = a_source == AttitudeSource::kEuler;
  switch (q) {
    case Quantity::kAttitude: {
      const double check = a[col::PSIE] + a[col::THEE] + a[col::PHIE] + ref[col::Q0] +
                           ref[col::Q1] + ref[col::Q2] + ref[col::Q3] +
                           (euler ? 0.0 : a[col::Q0] + a[col::Q1] + a[col::Q2] + a[col::Q3]);
      if (!std::isfinite(check)) return kNaN;
      return RelativeRotationAngle(
          euler ? ForebodyRotationFromEuler(a) : ForebodyRotationFromQuaternion(a),
          ForebodyRotationFromQuaternion(ref));
    }
    case Quantity::kDeceleratorAxis: {
      const Eigen::Vector3d xa =
          euler ? DeceleratorAxisFromEuler(a) : DeceleratorAxisFromQuaternion(a);
      const Eigen::Vector3d xr = DeceleratorAxisFromQuaternion(ref);
      if (!xa.allFinite() || !xr.allFinite()) return kNaN;
      return AngleBetween(xa, xr);
    }
    case Quantity::kBodyRates:
      return NormOrNaN(Columns(a, col::OMXBE, col::OMYBE, col::OMZBE) -
                       Columns(ref, col::OMXBE, col::OMYBE, col::OMZBE));
    case Quantity::kPosition:
      return NormOrNaN(Columns(a, col::X, col::Y, col::Z) - Columns(ref, col::X, col::Y, col::Z));
    case Quantity::kVelocity:
      return NormOrNaN(Columns(a, col::XD, col::YD, col::ZD) -
                       Columns(ref, col::XD, col::YD, col::ZD));
    case Quantity::kTension: return std::abs(a[col::TENS] - ref[col::TENS]);
    case Quantity::kForce:
      return NormOrNaN(Columns(a, col::FX, col::FY, col::FZ) -
                       Columns(ref, col::FX, col::FY, col::FZ));
    case Quantity::kMoment:
      return NormOrNaN(Columns(a, col::TXB, col::TYB, col::TZB) -
                       Columns(ref, col::TXB, col::TYB, col::TZB));
  }
  return kNaN;
}

std::array<double, kQuantityCount> ReferenceError::Estimate() const {
  std::array<double, kQuantityCount> e{};
  // Richardson factor of a 5th-order method between steps h and h/2: 2⁵/(2⁵ − 1).
  constexpr double kGridFactor = 32.0 / 31.0;
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    e[i] = std::max(loose_difference[i] * tolerance_ratio, grid_difference[i] * kGridFactor);
  }
  return e;
}

bool Divergence::agrees() const {
  return std::all_of(stats.begin(), stats.end(), [](const QuantityStats& s) { return s.agrees(); });
}

bool Divergence::reference_adequate() const {
  if (!reference_error) return false;
  const std::array<double, kQuantityCount> e = reference_error->Estimate();
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    const QuantityStats& s = stats[i];
    if (!s.applicable) continue;
    if (e[i] > kReferenceErrorFraction * s.threshold) return false;
    if (s.max > s.threshold && e[i] > kReferenceErrorFraction * s.max) return false;
  }
  return true;
}

AlignedRows AlignRows(const std::vector<OutputRow>& legacy,
                      const std::vector<OutputRow>& reference, double time_tolerance) {
  AlignedRows out;
  std::size_t j = 0;
  for (const OutputRow& l : legacy) {
    const double t = l[col::T];
    while (j < reference.size() && reference[j][col::T] < t - time_tolerance) ++j;
    if (j == reference.size()) break;
    if (std::abs(reference[j][col::T] - t) <= time_tolerance) {
      out.legacy.push_back(l);
      out.reference.push_back(reference[j]);
    }
  }
  return out;
}

std::array<double, kQuantityCount> MaxDifferences(const std::vector<OutputRow>& a,
                                                  const std::vector<OutputRow>& b,
                                                  double time_tolerance) {
  const AlignedRows rows = AlignRows(a, b, time_tolerance);
  std::array<double, kQuantityCount> m{};
  for (std::size_t k = 0; k < rows.legacy.size(); ++k) {
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
      const double d = Difference(static_cast<Quantity>(i), rows.legacy[k], rows.reference[k],
                                  AttitudeSource::kQuaternion);
      if (std::isfinite(d)) m[i] = std::max(m[i], d);
    }
  }
  return m;
}

Divergence CalcDivergence(const std::vector<OutputRow>& legacy,
                          const std::vector<OutputRow>& reference,
                          const std::vector<FreezeWindowInput>& windows,
                          const Thresholds& thresholds, double time_tolerance) {
  Divergence out;
  out.legacy_rows = legacy.size();
  out.reference_rows = reference.size();
  const AlignedRows rows = AlignRows(legacy, reference, time_tolerance);
  const std::size_t n = rows.legacy.size();
  for (std::size_t k = 0; k < n; ++k) {
    out.t.push_back(rows.legacy[k][col::T]);
    out.frozen.push_back(rows.legacy[k][col::FROZEN] == 1.0);
  }
  // Difference series and their statistics.
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    const Quantity q = static_cast<Quantity>(i);
    std::vector<double>& d = out.d[i];
    QuantityStats& s = out.stats[i];
    double sum2 = 0, scale = 0;
    std::size_t finite = 0;
    for (std::size_t k = 0; k < n; ++k) {
      d.push_back(Difference(q, rows.legacy[k], rows.reference[k]));
      const double m = Magnitude(q, rows.reference[k]);
      if (std::isfinite(m)) scale = std::max(scale, m);
      if (!std::isfinite(d[k])) continue;
      ++finite;
      sum2 += d[k] * d[k];
      if (d[k] > s.max || finite == 1) {
        s.max = d[k];
        s.t_max = out.t[k];
      }
    }
    const QuantityInfo& info = Quantities()[i];
    s.scale = scale;
    // A relative quantity with no load in the reference (no tether, no aero) has nothing to
    // be relative to: not applicable, as a quantity neither run has.
    s.applicable = finite > 0 && (!info.relative || scale > 0);
    if (!s.applicable) continue;
    s.rms = std::sqrt(sum2 / static_cast<double>(finite));
    s.threshold = info.relative ? thresholds[i] * scale : thresholds[i];
    for (std::size_t k = 0; k < n; ++k) {
      if (std::isfinite(d[k]) && d[k] > s.threshold) {
        s.t_exceed = out.t[k];
        break;
      }
    }
  }
  // Freeze windows: the FROZEN column's span within each, and the errors around it.
  std::vector<bool> row_claimed(legacy.size(), false);
  for (const FreezeWindowInput& w : windows) {
    WindowReport r;
    r.window = w;
    for (std::size_t k = 0; k < legacy.size(); ++k) {
      const double t = legacy[k][col::T];
      if (t < w.t_enter || t >= w.t_exit) continue;
      if (legacy[k][col::FROZEN] == 1.0) {
        row_claimed[k] = true;
        if (!r.row_enter) r.row_enter = t;
      }
    }
    if (r.row_enter) {
      for (std::size_t k = 0; k < legacy.size(); ++k) {
        const double t = legacy[k][col::T];
        if (t > *r.row_enter && legacy[k][col::FROZEN] != 1.0) {
          r.row_exit = t;
          break;
        }
      }
    }
    // Compared rows: the last one before entry and the first at or after exit.
    std::size_t before = 0, after = n == 0 ? 0 : n - 1;
    for (std::size_t k = 0; k < n; ++k) {
      if (out.t[k] < w.t_enter) before = k;
    }
    for (std::size_t k = n; k-- > 0;) {
      if (out.t[k] >= w.t_exit) after = k;
    }
    if (n > 0) {
      r.t_before = out.t[before];
      r.t_after = out.t[after];
      for (std::size_t i = 0; i < kQuantityCount; ++i) {
        WindowErrors& e = r.errors[i];
        e.at_entry = std::isfinite(out.d[i][before]) ? out.d[i][before] : 0.0;
        e.at_exit = std::isfinite(out.d[i][after]) ? out.d[i][after] : 0.0;
        e.growth = e.at_exit - e.at_entry;
      }
      for (std::size_t k = before; k <= after; ++k) {
        const double tl = rows.legacy[k][col::TENS], tr = rows.reference[k][col::TENS];
        if (std::isfinite(tl)) r.peak_tens_legacy = std::max(r.peak_tens_legacy, tl);
        if (std::isfinite(tr)) r.peak_tens_reference = std::max(r.peak_tens_reference, tr);
      }
    }
    out.windows.push_back(r);
  }
  // FROZEN rows no window accounts for.
  for (std::size_t k = 0; k < legacy.size(); ++k) {
    if (legacy[k][col::FROZEN] != 1.0 || row_claimed[k]) continue;
    const double start = legacy[k][col::T];
    double end = start;
    while (k + 1 < legacy.size() && legacy[k + 1][col::FROZEN] == 1.0 && !row_claimed[k + 1]) {
      end = legacy[++k][col::T];
    }
    out.unmatched_frozen_spans.emplace_back(start, end);
  }
  return out;
}

}  // namespace drogue::core::compare
