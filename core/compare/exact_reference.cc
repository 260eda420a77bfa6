#include "core/compare/exact_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Cholesky>

#include "core/io/input_file.h"
#include "core/models/error.h"

using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::models::RunError;
namespace col = drogue::core::output::col;

namespace drogue::core::compare {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && s[b] == ' ') ++b;
  return s.substr(b);
}

/// The first of `names` present in the header, or an InputError naming file and column.
std::size_t FindColumn(const std::map<std::string, std::size_t>& header, const std::string& path,
                       std::initializer_list<const char*> names) {
  std::string tried;
  for (const char* n : names) {
    const auto it = header.find(n);
    if (it != header.end()) return it->second;
    tried += (tried.empty() ? "'" : " or '") + std::string(n) + "'";
  }
  throw InputError("--exact " + path + ": no column " + tried +
                   " (expected time_s, p_rad_s q_rad_s r_rad_s, quat0_body_to_inertial quat1 "
                   "quat2 quat3: the torque-free reference format)");
}

/// ω̇ of a torque-free body: I ω̇ = −ω × I ω (Euler's equations).
Eigen::Vector3d TorqueFreeRateDerivative(const Eigen::LDLT<Eigen::Matrix3d>& I,
                                         const Eigen::Matrix3d& I_B, const Eigen::Vector3d& w) {
  const Eigen::Vector3d h = I_B * w;
  return I.solve(-w.cross(h));
}

/// q̇ = ½ q ⊗ (0, ω), as coefficients.
Eigen::Vector4d QuaternionRate(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  const Eigen::Quaterniond qq(q), ww(0.0, w.x(), w.y(), w.z());
  return 0.5 * (qq * ww).coeffs();
}

/// (q, ω) propagated by `dt` [s] (either sign) under no torque with RK4.
void PropagateTorqueFree(const Eigen::Matrix3d& I_B, double dt, Eigen::Quaterniond* q,
                         Eigen::Vector3d* w) {
  const Eigen::LDLT<Eigen::Matrix3d> I(I_B);
  const double turn = w->norm() * std::abs(dt);
  const int n = std::max(1, static_cast<int>(std::ceil(turn / kPropagationAngle)));
  const double h = dt / n;
  Eigen::Vector4d qc = q->coeffs();
  Eigen::Vector3d wc = *w;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d k1q = QuaternionRate(qc, wc);
    const Eigen::Vector3d k1w = TorqueFreeRateDerivative(I, I_B, wc);
    const Eigen::Vector4d q2 = qc + 0.5 * h * k1q;
    const Eigen::Vector3d w2 = wc + 0.5 * h * k1w;
    const Eigen::Vector4d k2q = QuaternionRate(q2, w2);
    const Eigen::Vector3d k2w = TorqueFreeRateDerivative(I, I_B, w2);
    const Eigen::Vector4d q3 = qc + 0.5 * h * k2q;
    const Eigen::Vector3d w3 = wc + 0.5 * h * k2w;
    const Eigen::Vector4d k3q = QuaternionRate(q3, w3);
    const Eigen::Vector3d k3w = TorqueFreeRateDerivative(I, I_B, w3);
    const Eigen::Vector4d q4 = qc + h * k3q;
    const Eigen::Vector3d w4 = wc + h * k3w;
    const Eigen::Vector4d k4q = QuaternionRate(q4, w4);
    const Eigen::Vector3d k4w = TorqueFreeRateDerivative(I, I_B, w4);
    qc += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    wc += h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
  }
  *q = Eigen::Quaterniond(qc).normalized();
  *w = wc;
}

double QuaternionAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return RelativeRotationAngle(a.toRotationMatrix(), b.toRotationMatrix());
}

}  // namespace

std::optional<ExactFrame> ExactFrameByName(std::string_view name) {
  if (name == "nesc") return ExactFrame::kNesc;
  if (name == "1974") return ExactFrame::k1974;
  return std::nullopt;
}

std::string_view ExactFrameName(ExactFrame frame) {
  return frame == ExactFrame::kNesc ? "nesc" : "1974";
}

std::optional<ExactInterpolation> ExactInterpolationByName(std::string_view name) {
  if (name == "torque-free") return ExactInterpolation::kTorqueFree;
  if (name == "slerp") return ExactInterpolation::kSlerp;
  return std::nullopt;
}

std::string_view ExactInterpolationName(ExactInterpolation method) {
  return method == ExactInterpolation::kTorqueFree ? "torque-free" : "slerp";
}

ExactReference ReadExactReference(const std::string& path, ExactFrame frame) {
  // A regular file, opened without blocking (a FIFO is refused, not waited on), within
  // 256 MiB: the NESC references are < 1 MB.
  constexpr io::InputFileLimit kReferenceLimit{std::size_t{256} << 20, "an exact reference"};
  std::string text;
  try {
    text = io::ReadInputFile(path, "the exact reference", kReferenceLimit);
  } catch (const InputError& e) {
    throw InputError("--exact " + std::string(e.what()));
  }
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError("--exact " + path + ": empty file (no header)");
  std::map<std::string, std::size_t> header;
  {
    std::stringstream s(line);
    std::string name;
    for (std::size_t i = 0; std::getline(s, name, ','); ++i) header.emplace(Trim(name), i);
  }
  const std::size_t c_t = FindColumn(header, path, {"time_s"});
  const std::array<std::size_t, 3> c_w = {FindColumn(header, path, {"p_rad_s", "wx_body_rad_s"}),
                                          FindColumn(header, path, {"q_rad_s", "wy_body_rad_s"}),
                                          FindColumn(header, path, {"r_rad_s", "wz_body_rad_s"})};
  const std::array<std::size_t, 4> c_q = {
      FindColumn(header, path, {"quat0_body_to_inertial", "quat0_body_to_world"}),
      FindColumn(header, path, {"quat1"}), FindColumn(header, path, {"quat2"}),
      FindColumn(header, path, {"quat3"})};
  std::vector<std::string> names(header.size());
  for (const auto& [n, i] : header) names[i] = n;

  ExactReference e;
  e.path = path;
  e.frame = frame;
  const Eigen::Vector3d T = frame == ExactFrame::kNesc ? Eigen::Vector3d(1.0, -1.0, -1.0)
                                                       : Eigen::Vector3d(1.0, 1.0, 1.0);
  for (std::size_t row = 1; std::getline(in, line); ++row) {
    if (Trim(line).empty()) continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(Trim(cell));
    const auto value = [&](std::size_t c) {
      const std::string where = "--exact " + path + ": data row " + std::to_string(row) +
                                ", column '" + (c < names.size() ? names[c] : "?") + "'";
      if (c >= cells.size()) throw InputError(where + ": missing value");
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size() || !std::isfinite(v)) {
        throw InputError(where + ": '" + cells[c] + "' is not a number");
      }
      return v;
    };
    const double t = value(c_t);
    if (!e.t.empty() && !(t > e.t.back())) {
      throw InputError("--exact " + path + ": data row " + std::to_string(row) +
                       ", column 'time_s': " + cells[c_t] + " does not increase");
    }
    // R_IB(1974) = T R T: conjugating by the half turn about x negates the quaternion's y, z.
    const Eigen::Quaterniond q(value(c_q[0]), value(c_q[1]), T.y() * value(c_q[2]),
                               T.z() * value(c_q[3]));
    if (!(q.norm() > 0.5)) {
      throw InputError("--exact " + path + ": data row " + std::to_string(row) +
                       ": quat0..quat3 is not a unit quaternion");
    }
    e.t.push_back(t);
    e.q_IB.push_back(q.normalized());
    e.w_IB_B.push_back(T.cwiseProduct(Eigen::Vector3d(value(c_w[0]), value(c_w[1]), value(c_w[2]))));
  }
  if (e.t.size() < 2) throw InputError("--exact " + path + ": fewer than two data rows");
  return e;
}

std::optional<ExactState> EvaluateExact(const ExactReference& exact, double t,
                                        ExactInterpolation method, const Eigen::Matrix3d& I_B) {
  const std::vector<double>& ts = exact.t;
  if (t < ts.front() - kExactTimeMatch || t > ts.back() + kExactTimeMatch) return std::nullopt;
  // Interval [i, i+1] holding t.
  std::size_t i = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  i = std::min(std::max<std::size_t>(i, 1), ts.size() - 1) - 1;
  ExactState s;
  for (std::size_t k : {i, i + 1}) {
    if (std::abs(t - ts[k]) <= kExactTimeMatch) {
      s.q_IB = exact.q_IB[k];
      s.w_IB_B = exact.w_IB_B[k];
      return s;
    }
  }
  s.interpolated = true;
  const double h = ts[i + 1] - ts[i];
  const double u = (t - ts[i]) / h;
  if (method == ExactInterpolation::kSlerp) {
    s.q_IB = exact.q_IB[i].slerp(u, exact.q_IB[i + 1]);
    s.w_IB_B = (1.0 - u) * exact.w_IB_B[i] + u * exact.w_IB_B[i + 1];
    // Attitude: a constant-rate rotation between the samples misses the curvature of the
    // rotation angle by h²/8·|ω̇| to leading order; twice that, for ω̇ varying within the
    // interval (the one-sided difference Δω/h is its mean). Rates: the chord misses ω by
    // h²/8·|ω̈| (second differences), doubled likewise.
    constexpr double kLeadingTermMargin = 2.0;
    s.attitude_estimate =
        kLeadingTermMargin * h / 8.0 * (exact.w_IB_B[i + 1] - exact.w_IB_B[i]).norm();
    double second = 0;
    for (std::size_t k : {i, i + 1}) {
      if (k == 0 || k + 1 >= ts.size()) continue;
      second = std::max(second, (exact.w_IB_B[k + 1] - 2.0 * exact.w_IB_B[k] +
                                 exact.w_IB_B[k - 1]).norm());
    }
    s.rate_estimate = kLeadingTermMargin * second / 8.0;
    return s;
  }
  // Torque-free: from both neighbours; the nearer is the value, the disagreement the estimate.
  Eigen::Quaterniond q_l = exact.q_IB[i], q_r = exact.q_IB[i + 1];
  Eigen::Vector3d w_l = exact.w_IB_B[i], w_r = exact.w_IB_B[i + 1];
  PropagateTorqueFree(I_B, t - ts[i], &q_l, &w_l);
  PropagateTorqueFree(I_B, t - ts[i + 1], &q_r, &w_r);
  const bool left = u <= 0.5;
  s.q_IB = left ? q_l : q_r;
  s.w_IB_B = left ? w_l : w_r;
  s.attitude_estimate = QuaternionAngle(q_l, q_r);
  s.rate_estimate = (w_l - w_r).norm();
  return s;
}

std::string_view ExactSeriesKey(ExactSeries s) {
  switch (s) {
    case ExactSeries::kLegacyAttitude: return "legacy_attitude";
    case ExactSeries::kLegacyRates: return "legacy_body_rates";
    case ExactSeries::kReferenceAttitude: return "quaternion_attitude";
    case ExactSeries::kReferenceRates: return "quaternion_body_rates";
  }
  return "";
}

Quantity ExactSeriesQuantity(ExactSeries s) {
  return s == ExactSeries::kLegacyAttitude || s == ExactSeries::kReferenceAttitude
             ? Quantity::kAttitude
             : Quantity::kBodyRates;
}

ExactErrors CalcExactErrors(const ExactReference& exact, ExactInterpolation method,
                            const Eigen::Matrix3d& I_B, const std::vector<OutputRow>& legacy,
                            const std::vector<OutputRow>& reference, const Divergence& d,
                            double time_tolerance) {
  ExactErrors e;
  e.path = exact.path;
  e.frame = exact.frame;
  e.interpolation = method;
  const AlignedRows rows = AlignRows(legacy, reference, time_tolerance);
  const std::size_t n = rows.legacy.size();
  if (n != d.t.size()) {
    throw RunError("compare --exact: the aligned rows (" + std::to_string(n) +
                   ") are not the divergence's (" + std::to_string(d.t.size()) + ")");
  }
  const auto rates = [](const OutputRow& r) {
    return Eigen::Vector3d(r[col::OMXBE], r[col::OMYBE], r[col::OMZBE]);
  };
  const auto finite_or_nan = [](double v) { return std::isfinite(v) ? v : kNaN; };
  for (auto& s : e.series) s.assign(n, kNaN);
  e.interpolated.assign(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<ExactState> x = EvaluateExact(exact, d.t[k], method, I_B);
    if (!x) {
      ++e.rows_outside;
      continue;
    }
    (x->interpolated ? e.rows_interpolated : e.rows_at_samples) += 1;
    e.interpolated[k] = x->interpolated;
    e.attitude_estimate = std::max(e.attitude_estimate, x->attitude_estimate);
    e.rate_estimate = std::max(e.rate_estimate, x->rate_estimate);
    const Eigen::Matrix3d R_exact = x->q_IB.toRotationMatrix();
    const OutputRow& l = rows.legacy[k];
    const OutputRow& r = rows.reference[k];
    const Eigen::Matrix3d R_l = ForebodyRotationFromEuler(l);
    const Eigen::Matrix3d R_r = ForebodyRotationFromQuaternion(r);
    const auto idx = [](ExactSeries s) { return static_cast<std::size_t>(s); };
    e.series[idx(ExactSeries::kLegacyAttitude)][k] =
        R_l.allFinite() ? RelativeRotationAngle(R_l, R_exact) : kNaN;
    e.series[idx(ExactSeries::kLegacyRates)][k] = finite_or_nan((rates(l) - x->w_IB_B).norm());
    e.series[idx(ExactSeries::kReferenceAttitude)][k] =
        R_r.allFinite() ? RelativeRotationAngle(R_r, R_exact) : kNaN;
    e.series[idx(ExactSeries::kReferenceRates)][k] = finite_or_nan((rates(r) - x->w_IB_B).norm());
  }
  for (std::size_t s = 0; s < kExactSeriesCount; ++s) {
    ExactStats& st = e.stats[s];
    double sum2 = 0;
    std::size_t finite = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double v = e.series[s][k];
      if (!std::isfinite(v)) continue;
      ++finite;
      sum2 += v * v;
      if (finite == 1 || v > st.max) {
        st.max = v;
        st.t_max = d.t[k];
      }
    }
    st.rms = finite > 0 ? std::sqrt(sum2 / static_cast<double>(finite)) : kNaN;
    if (finite == 0) st.max = kNaN;
  }
  // Windows: the rows CalcDivergence used (t_before, t_after are compared-row times).
  const auto row_at = [&](double t) {
    const auto it = std::lower_bound(d.t.begin(), d.t.end(), t);
    return static_cast<std::size_t>(it - d.t.begin());
  };
  for (const WindowReport& w : d.windows) {
    std::array<WindowErrors, kExactSeriesCount> we{};
    const std::size_t kb = row_at(w.t_before), ka = row_at(w.t_after);
    for (std::size_t s = 0; s < kExactSeriesCount && kb < n && ka < n; ++s) {
      we[s].at_entry = e.series[s][kb];
      we[s].at_exit = e.series[s][ka];
      we[s].growth = we[s].at_exit - we[s].at_entry;
    }
    e.windows.push_back(we);
  }
  return e;
}

}  // namespace drogue::core::compare
