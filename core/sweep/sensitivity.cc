#include "core/sweep/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/jet.h>

#include "core/models/error.h"
#include "core/models/work_limits.h"
#include "core/models/scalar_part.h"
#include "core/multibody/multibody_system.h"
#include "core/multibody/tension_only_link.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_run_state.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/sweep/run_metrics.h"

namespace drogue::core::sweep {
namespace {

/// The most parameters one Jet carries (every CaseParameters field).
constexpr int kMaxJetParameters = kCaseParameterCount;

/// Central-difference half-step, relative to the parameter's value (or absolute below
/// kMinStepScale). The run's metrics carry ~1e-12 relative noise (rounding, amplified over
/// 500 steps), which a difference divides by h: at 1e-5 of CCRIT = 0.06 that noise was 5e-4
/// of d(peak_TENS)/dCCRIT; at 1e-2 the O(h²) truncation showed (2e-4); at 1e-3 the two
/// methods agree to 5e-6 on the sample (measured at 1e-2, 1e-3, 1e-4).
constexpr double kRelativeStep = 1e-3;
constexpr double kMinStepScale = 1e-2;

/// Which CaseParameters field a key is.
enum class Field { kStiffnessScale, kDampingRatio };
Field FieldOf(const std::string& key) {
  if (key == "scale.tether.spring") return Field::kStiffnessScale;
  if (key == "tether.CCRIT") return Field::kDampingRatio;
  throw InputError("sensitivities: " + key + ": not differentiable (the keys are " +
                   "scale.tether.spring and tether.CCRIT: the parameters the quaternion model "
                   "takes as a ceres::Jet)");
}

template <typename T>
void NormalizeQuaternion(multibody::VectorX<T>* x, int offset) {
  using std::sqrt;
  auto q = x->template segment<4>(offset + RigidBodyStateIndex::kQ0);
  const T n2 = q.squaredNorm();
  if (ScalarPart(n2) > 0.0) q /= sqrt(n2);  // as NormalizeQuaternionAt, for any scalar
}

/// The metrics of one integration, with their derivatives (Jet) or values only (double).
template <typename J>
struct Tracked {
  J value;
  double time = 0;
  bool set = false;
};

/// The local maxima of a series observed row by row (a plateau counts once, at its first
/// row; the first and last rows count when the series falls after or rises into them).
template <typename J>
struct LocalMaxima {
  std::vector<Tracked<J>> found;
  Tracked<J> last;
  bool rising = true;
  void Observe(const J& v, double t) {
    if (last.set) {
      if (v.a > last.value.a) {
        rising = true;
      } else if (v.a < last.value.a) {
        if (rising) found.push_back(last);
        rising = false;
      }
      if (!(v.a > last.value.a) && !(v.a < last.value.a)) return;  // a plateau keeps its first row
    }
    last = {v, t, true};
  }
  std::vector<Tracked<J>> Finish() {
    if (last.set && rising) found.push_back(last);
    return found;
  }
};

/// The local maxima of `all` within kCompetingFraction of `global`, other than it.
template <typename J>
std::vector<CompetingPeak> Competing(const std::vector<Tracked<J>>& all, const Tracked<J>& global,
                                     std::size_t parameters) {
  std::vector<CompetingPeak> out;
  for (const Tracked<J>& m : all) {
    if (m.time == global.time || m.value.a < (1 - kCompetingFraction) * global.value.a) continue;
    CompetingPeak c{m.value.a, m.time, {}};
    for (std::size_t i = 0; i < parameters; ++i) c.exact.push_back(m.value.v[static_cast<int>(i)]);
    out.push_back(c);
  }
  return out;
}

template <int N>
std::vector<MetricSensitivity> Differentiate(const Case& c, const std::vector<Field>& fields) {
  using J = ceres::Jet<double, N>;
  const QuaternionModel m = MakeQuaternionModel(c, QuaternionOptions{});
  if (!m.has_decelerator) throw InputError("sensitivities: the case has no decelerator");
  QuaternionRunState run;
  const CaseParameters<double> p0 = CaseParametersOf(m);
  CaseParameters<J> p;
  p.tether_stiffness_scale = J(p0.tether_stiffness_scale);
  p.tether_damping_ratio = J(p0.tether_damping_ratio);
  for (int i = 0; i < static_cast<int>(fields.size()); ++i) {
    J& slot = fields[static_cast<std::size_t>(i)] == Field::kStiffnessScale
                  ? p.tether_stiffness_scale
                  : p.tether_damping_ratio;
    slot.v[i] = 1.0;
  }
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(m, run));
  const CaseTetherLaw<J> law{&m, &run.inflation, p};
  using X = multibody::VectorX<J>;
  constexpr int kForebody = 0, kDecelerator = RigidBodyStateIndex::kSize;  // state offsets
  const Eigen::Vector3d p_BcmBt_B = TetherPointOnForebody(m);
  const Eigen::Vector3d p_PoPc_P = TetherPointOnDecelerator(m);
  X x = m.initial_state.template cast<J>();

  const long per_row = std::lround(m.output_steps);  // RK4 at DT1: DTP steps per row
  const double h = m.step;
  const double interval = h * static_cast<double>(per_row);
  const double t0 = m.t0;
  // As RunQuaternion's row count and its limit (the default: the sweep's runs are checked).
  const double rows_needed = OutputIntervalCount(t0, m.t_final, interval);
  CheckWorkCount(rows_needed * static_cast<double>(per_row), kDefaultMaxSteps,
                 "sensitivity RK4 steps", "TTT = " + FormatCount(m.t_final) + " s, DT1 = " +
                                              FormatCount(h) + " s",
                 "a shorter TTT");
  const long n_rows = static_cast<long>(rows_needed);

  Tracked<J> peak, min_z, max_w;
  LocalMaxima<J> tens_maxima, w_maxima;
  const Vector3<J> p_BcmBo_B = (-m.p_BoBcm_B).template cast<J>();
  const auto observe = [&](double t) -> bool {
    const RigidBodyKinematics<J> fb = UnpackRigidBody<J>(x, kForebody);
    const RigidBodyKinematics<J> dc = UnpackRigidBody<J>(x, kDecelerator);
    // The tether the derivative sees (the engine's kCase1974 link).
    const Vector3<J> p_Bt = fb.PointPosition(p_BcmBt_B.cast<J>());
    const Vector3<J> p_Pc = dc.PointPosition(p_PoPc_P.cast<J>());
    const TetherState<J> tether = CalcTensionOnlyLink<J>(
        Vector3<J>(p_Pc - p_Bt), law.unstretched_length(),
        [&] {
          return Vector3<J>(dc.PointVelocity(p_PoPc_P.cast<J>()) -
                            fb.PointVelocity(p_BcmBt_B.cast<J>()));
        },
        [&](const J& length, const J& length_rate) {
          return law.CalcTension(t, fb, dc, length, length_rate);
        });
    J tens(0.0);
    if (!tether.slack) {
      tens = law.CalcLoad(t, fb, dc, tether.length, tether.length_rate).tension;
    }
    // As the row's TENS: the spring part of a taut tether (FillRow), 0 when slack.
    if (!peak.set || tens.a > peak.value.a) peak = {tens, t, true};
    tens_maxima.Observe(tens, t);
    const J z = fb.PointPosition(p_BcmBo_B).z();
    if (!min_z.set || z.a < min_z.value.a) min_z = {z, t, true};
    const J w = fb.w_IB_B.y() < 0.0 ? -fb.w_IB_B.y() : fb.w_IB_B.y();
    if (!max_w.set || w.a > max_w.value.a) max_w = {w, t, true};
    w_maxima.Observe(w, t);
    return z.a < m.min_altitude;  // the run stops at the listing's altitude, as RunQuaternion
  };
  const auto f = [&](double t, const X& xs) {
    X xdot;
    system.CalcDerivative(t, xs, p, &xdot);
    return xdot;
  };
  double t = t0;
  bool stop = observe(t);
  for (long k = 1; k <= n_rows && !stop; ++k) {
    for (long i = 0; i < per_row; ++i) {
      const double ts = t0 + static_cast<double>((k - 1) * per_row + i) * h;
      {  // XPBDI at step starts, from the state's value (held constant in the derivative)
        const RigidBodyKinematics<double> dc =
            UnpackRigidBody<double>(Eigen::VectorXd(x.unaryExpr([](const J& v) { return v.a; })),
                                    kDecelerator);
        LatchInflationState(m.inflation, ts, h, DeceleratorAirVelocity(m, dc).x(),
                            &run.inflation);
      }
      // The arithmetic of core/numerics/integrators.h's Rk4Step, on a Jet state.
      const X k1 = f(ts, x);
      const X k2 = f(ts + 0.5 * h, X(x + (0.5 * h) * k1));
      const X k3 = f(ts + 0.5 * h, X(x + (0.5 * h) * k2));
      const X k4 = f(ts + h, X(x + h * k3));
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      NormalizeQuaternion(&x, kForebody);
      NormalizeQuaternion(&x, kDecelerator);
    }
    t = t0 + static_cast<double>(k) * interval;
    stop = observe(t);
  }
  std::vector<MetricSensitivity> out;
  for (const Tracked<J>* tr : {&peak, &min_z, &max_w}) {
    MetricSensitivity s;
    s.value = tr->value.a;
    s.time = tr->time;
    for (std::size_t i = 0; i < fields.size(); ++i) s.exact.push_back(tr->value.v[static_cast<int>(i)]);
    out.push_back(s);
  }
  out[0].competing = Competing(tens_maxima.Finish(), peak, fields.size());
  out[2].competing = Competing(w_maxima.Finish(), max_w, fields.size());
  return out;
}

/// The metrics of a plain run (the sweep's own path: RunQuaternion and its rows).
std::array<double, kSensitivityMetricCount> RunMetrics(const Case& c) {
  MetricsAccumulator acc;
  RunQuaternion(c, QuaternionOptions{}, [&](const OutputRow& r) { acc.Observe(r); });
  const MetricValues& v = acc.values();
  return {v[kPeakTens], v[kMinZ], v[kMaxOmy]};
}

/// Sets `m`'s disagree, within_reach and near_switch (steps: the central differences'
/// half-steps, one per parameter).
void FlagSwitch(const std::vector<double>& steps, MetricSensitivity* m) {
  for (std::size_t i = 0; i < m->exact.size(); ++i) {
    const double e = m->exact[i], c = m->central[i];
    // Below this the difference is the run's rounding (~1e-12 of the value) divided by 2h.
    const double noise = 1e-9 * std::abs(m->value) / steps[i];
    const bool disagree = std::abs(e - c) > kDerivativeAgreement * std::max(std::abs(e), std::abs(c)) &&
                          std::abs(e - c) > noise;
    int reach = -1;
    for (std::size_t j = 0; j < m->competing.size() && reach < 0; ++j) {
      const double gap = std::abs(m->value - m->competing[j].value);
      if (gap <= std::abs(e - m->competing[j].exact[i]) * steps[i]) reach = static_cast<int>(j);
    }
    m->disagree.push_back(disagree);
    m->within_reach.push_back(reach);
    m->near_switch = m->near_switch || disagree || reach >= 0;
  }
}

}  // namespace

const std::vector<std::string>& SensitivityKeys() {
  static const std::vector<std::string> keys = {"scale.tether.spring", "tether.CCRIT"};
  return keys;
}

const char* SensitivityMetricName(SensitivityMetric m) {
  switch (m) {
    case SensitivityMetric::kPeakTens: return "peak_TENS";
    case SensitivityMetric::kMinZ: return "min_Z";
    case SensitivityMetric::kMaxOmy: return "max_OMYBE";
  }
  return "";
}

void CheckSensitivityKeys(const std::vector<std::string>& keys) {
  for (const std::string& k : keys) {
    FieldOf(k);
    if (std::count(keys.begin(), keys.end(), k) > 1) throw InputError("sensitivities: " + k + " twice");
  }
}

Sensitivities CalcSensitivities(const Case& c, const std::vector<std::string>& keys) {
  Sensitivities s;
  s.keys = keys;
  CheckSensitivityKeys(keys);
  std::vector<Field> fields;
  for (const std::string& k : keys) fields.push_back(FieldOf(k));
  if (fields.empty()) return s;
  static_assert(kMaxJetParameters == 2, "one Jet size per parameter count below");
  s.metrics = fields.size() == 1 ? Differentiate<1>(c, fields) : Differentiate<2>(c, fields);
  // Central differences through the sweep's own overlay and run: an independent path (the
  // key's scaling of the case, RunQuaternion's integration and rows).
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const CaseOverlayTarget target = CaseOverlayTarget::Resolve(keys[i], c);
    const double v0 = target.BaseValue(c);
    const double step = kRelativeStep * std::max(std::abs(v0), kMinStepScale);
    s.base_values.push_back(v0);
    s.steps.push_back(step);
    Case plus = c, minus = c;
    target.Apply(plus, v0 + step);
    target.Apply(minus, v0 - step);
    const auto fp = RunMetrics(plus), fm = RunMetrics(minus);
    for (int k = 0; k < kSensitivityMetricCount; ++k) {
      s.metrics[static_cast<std::size_t>(k)].central.push_back(
          (fp[static_cast<std::size_t>(k)] - fm[static_cast<std::size_t>(k)]) / (2 * step));
    }
  }
  for (MetricSensitivity& m : s.metrics) FlagSwitch(s.steps, &m);
  return s;
}

}  // namespace drogue::core::sweep
