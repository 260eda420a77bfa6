#include "core/sweep/sweep_report.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <functional>
#include <utility>
#include <iomanip>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/io/case_fields.h"
#include "core/sweep/circular_reference.h"
#include "core/sweep/convergence.h"
#include "core/sweep/random_stream.h"
#include "core/sweep/rank_correlation.h"

namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

/// A group of metrics of the samples: their prefix, their descriptions and where a sample
/// keeps their values (null when it does not have them).
struct MetricGroup {
  std::string name;
  std::vector<std::pair<std::size_t, MetricInfo>> metrics;  ///< index in the values, info
  std::function<const double*(const SampleResult&)> values;
  /// Whether the sample's run of this group failed (its metrics are then censored), and how.
  std::function<std::optional<RunFailure>(const SampleResult&)> failure;
};

template <std::size_t N>
std::vector<std::pair<std::size_t, MetricInfo>> All(const std::array<MetricInfo, N>& infos,
                                                    bool freeze) {
  std::vector<std::pair<std::size_t, MetricInfo>> out;
  for (std::size_t k = 0; k < N; ++k) {
    // The freeze metrics are the legacy formulation's.
    if (!freeze && N == kNumMetrics && (k == kFreezeWindows || k == kTniny)) continue;
    out.emplace_back(k, infos[k]);
  }
  return out;
}

std::vector<MetricGroup> GroupsOf(SweepModel m) {
  std::vector<MetricGroup> out;
  if (RunsQuaternion(m)) {
    out.push_back({"quaternion", All(Metrics(), false),
                   [](const SampleResult& r) { return r.quaternion ? r.quaternion->data() : nullptr; },
                   [](const SampleResult& r) { return r.quaternion_failure; }});
  }
  if (RunsLegacy(m)) {
    out.push_back({"legacy", All(Metrics(), true),
                   [](const SampleResult& r) { return r.legacy ? r.legacy->data() : nullptr; },
                   [](const SampleResult& r) { return r.legacy_failure; }});
  }
  if (m == SweepModel::kBoth) {
    // A comparison that failed (the legacy run, its reference or the half-step rerun): no
    // divergence, and no bound on it.
    out.push_back({"compare", All(DivergenceMetrics(), true),
                   [](const SampleResult& r) { return r.divergence ? r.divergence->data() : nullptr; },
                   [](const SampleResult& r) -> std::optional<RunFailure> {
                     if (r.legacy_failure) return RunFailure{r.legacy_failure->t, std::nan("")};
                     if (r.legacy && !r.divergence) return RunFailure{};
                     return std::nullopt;
                   }});
  }
  return out;
}


std::string Number(double v) { return std::isfinite(v) ? io::FormatNumber(v) : std::string(); }

std::string Fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string G6(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

double InputValue(const SweepOutcome& o, std::int64_t i, std::size_t p) {
  const double v = o.prepared->design.value(i, p);
  return std::isnan(v) ? o.prepared->targets[p].BaseValue(o.prepared->base) : v;
}

/// The width of summary.txt's metric column: 34, or the longest name (a sequence case's
/// "sequence.t_peak_tension.<link>").
int NameWidth(const SweepTable& t) {
  constexpr std::size_t kMinWidth = 34;
  std::size_t w = kMinWidth;
  for (const MetricColumn& c : t.columns) w = std::max(w, c.name.size());
  return static_cast<int>(w);
}

std::size_t Failures(const SweepTable& t) {
  std::size_t n = 0;
  for (const bool ok : t.ok) n += ok ? 0 : 1;
  return n;
}

/// With kBoth: how many samples diverge, and how many have a divergence of each cause.
struct CauseCounts {
  std::size_t compared = 0, diverging = 0, step = 0, freeze = 0, formulation = 0;
};
CauseCounts CountCauses(const SweepOutcome& o) {
  CauseCounts n;
  for (const SampleResult& r : *o.results) {
    if (!r.divergence) continue;
    const DivergenceValues& v = *r.divergence;
    ++n.compared;
    n.diverging += v[kDiverging] > 0;
    n.step += v[kDivergingStep] > 0;
    n.freeze += v[kDivergingFreeze] > 0;
    n.formulation += v[kDivergingFormulation] > 0;
  }
  return n;
}

/// The rank-correlation table of summary.txt: ρ of each metric with each input (columns in
/// spec order, numbered), and the inputs ranked by |ρ|.
void WriteRankCorrelationText(std::ostream& out, const SweepTable& o) {
  const std::vector<io::SweepParameter>& params = o.spec->parameters;
  out << "\nSpearman rank correlation of each metric with each input (ties at their average "
         "rank):\n";
  for (std::size_t p = 0; p < params.size(); ++p) out << "  [" << p + 1 << "] " << params[p].key << "\n";
  const int width = NameWidth(o);
  char cell[256];
  std::snprintf(cell, sizeof cell, "%-*s", width, "metric");
  out << cell;
  for (std::size_t p = 0; p < params.size(); ++p) {
    std::snprintf(cell, sizeof cell, " %7s", ("[" + std::to_string(p + 1) + "]").c_str());
    out << cell;
  }
  out << "  inputs by |rho|\n";
  for (const MetricCorrelations& m : RankCorrelations(o)) {
    std::snprintf(cell, sizeof cell, "%-*s", width, m.metric.c_str());
    out << cell;
    for (double r : m.rho) {
      if (std::isnan(r)) {
        std::snprintf(cell, sizeof cell, " %7s", "-");
      } else {
        std::snprintf(cell, sizeof cell, " %+7.3f", r);
      }
      out << cell;
    }
    out << " ";
    if (m.below_resolution) out << " (spread below the metric's resolution: not ranked)";
    for (std::size_t p : m.ranking) {
      if (!std::isnan(m.rho[p])) out << " [" << p + 1 << "]";
    }
    out << "\n";
  }
}

/// ρ of quaternion.<metric> with the spec parameter `key`, NaN when it is not dispersed.
double RhoOf(const std::vector<MetricCorrelations>& rho, const SweepOutcome& o,
             const std::string& metric, const std::string& key) {
  for (const MetricCorrelations& m : rho) {
    if (m.metric != "quaternion." + metric) continue;
    for (std::size_t p = 0; p < o.spec->parameters.size(); ++p) {
      if (o.spec->parameters[p].key == key) return m.rho[p];
    }
  }
  return std::nan("");
}

void WriteSensitivityText(std::ostream& out, const SweepOutcome& o) {
  const Sensitivities& s = *o.sensitivities;
  const units::UnitSystem system = o.prepared->base.units;
  const std::vector<MetricCorrelations> rho = RankCorrelations(o);
  out << "\nExact sensitivities at the base case (quaternion, RK4 at DT1, forward-mode "
         "ceres::Jet through the integration, with the jump terms of the inflation's moving "
         "kinks; \"central only\": a key outside the Jet parameter block; central differences "
         "beside; rho: the sweep's rank correlation where the parameter is dispersed):\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %12s %-7s %8s  %-26s %14s %14s %7s\n", "metric",
                "value", "unit", "at T", "parameter (value)", "d/dp exact", "central diff",
                "rho");
  out << line;
  std::string none;  // the metrics without a derivative, with why
  for (std::size_t k = 0; k < s.metrics.size(); ++k) {
    const MetricSensitivity& m = s.metrics[k];
    const MetricInfo& info = Metrics()[k];
    const std::string name(info.name);
    if (!m.no_derivative.empty()) {
      none += "  " + name + ": " + m.no_derivative + "\n";
      continue;
    }
    const char* metric_name = name.c_str();
    const std::string unit(units::UnitSymbol(info.dimension, system));
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      const double r = RhoOf(rho, o, name, s.keys[i]);
      char rs[16] = "-";
      if (!std::isnan(r)) std::snprintf(rs, sizeof rs, "%+.3f", r);
      const std::string param = s.keys[i] + " (" + G6(s.base_values[i]) + ")";
      const bool flagged = i < m.disagree.size() && (m.disagree[i] || m.within_reach[i] >= 0);
      // A key outside the Jet parameter block: no exact derivative, said so.
      char exact[32] = "central only";
      if (s.jet[i]) {
        std::snprintf(exact, sizeof exact, "%.7g", units::FromSi(m.exact[i], info.dimension, system));
      }
      std::snprintf(line, sizeof line, "%-10s %12.6g %-7s %8.3f  %-26s %14s %14.7g%s %7s%s\n",
                    i == 0 ? metric_name : "",
                    units::FromSi(m.value, info.dimension, system), unit.c_str(), m.time,
                    param.c_str(), exact, units::FromSi(m.central[i], info.dimension, system),
                    s.forward[i] ? " (one-sided)" : "", rs, flagged ? "  NEAR A SWITCH" : "");
      out << line;
    }
    for (const CompetingPeak& c : m.competing) {
      out << "           competing " << (k == kMinZ ? "minimum " : "maximum ") << G6(units::FromSi(c.value, info.dimension, system))
          << " " << unit << " at T = " << Fixed(c.time, 3) << " s (within "
          << Fixed(100 * kCompetingFraction, 0) << " % of the global one), d/dp exact:";
      for (std::size_t i = 0; i < s.keys.size(); ++i) {
        if (s.jet[i]) out << " " << s.keys[i] << " " << G6(units::FromSi(c.exact[i], info.dimension, system));
      }
      out << "\n";
    }
    if (m.near_switch) {
      out << "           NEAR A SWITCH: the global " << (k == kMinZ ? "minimum" : "maximum")
          << " may jump to a competing one; the exact derivative is that of one, not the "
             "slope the sweep sees (";
      if (k == kPeakTheta || k == kPeakPsi || k == kPeakPhi) {
        out << "the attitude at the row of peak_TENS, which is near a switch; ";
      }
      for (std::size_t i = 0; i < s.keys.size(); ++i) {
        if (m.disagree[i]) {
          out << s.keys[i] << ": exact and central differ by more than "
              << Fixed(100 * DerivativeAgreementOf(s.keys[i]), 0) << " %; ";
        }
        if (m.within_reach[i] >= 0) {
          out << s.keys[i] << ": the maximum at T = "
              << Fixed(m.competing[static_cast<std::size_t>(m.within_reach[i])].time, 3)
              << " s is within the central difference's reach; ";
        }
      }
      out << "a local linearization is not valid across the switch)\n";
    }
  }
  if (!none.empty()) out << "No derivative:\n" << none;
}

/// The linearized importance at every sample beside ρ (--sensitivities all-samples).
void WriteSampleSensitivityText(std::ostream& out, const SweepOutcome& o) {
  const SampleSensitivities& s = *o.sample_sensitivities;
  const std::vector<MetricCorrelations> rho = RankCorrelations(o);
  const std::size_t nk = s.keys.size();
  out << "\nLinearized importance at every sample (--sensitivities all-samples: exact d/dp by "
         "Jet at each completed sample, mean |dM/dp|*sigma_p over them, normalized per metric; "
         "rho beside; a metric without derivative or near a switch is better read by rho):\n";
  if (s.jet_failures > 0) {
    out << "  (" << s.jet_failures << " completed samples' Jet runs failed: left out)\n";
  }
  std::vector<std::string> skipped;
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    const std::string name(Metrics()[k].name);
    if (s.used[k] == 0) {
      skipped.push_back(name);
      continue;
    }
    std::vector<std::size_t> order(nk);
    for (std::size_t q = 0; q < nk; ++q) order[q] = q;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return s.importance[k * nk + a] > s.importance[k * nk + b];
    });
    out << "  " << name << " (" << s.used[k] << " samples):";
    for (std::size_t q : order) {
      const double r = RhoOf(rho, o, name, s.keys[q]);
      char line[160];
      std::snprintf(line, sizeof line, " %s %.1f %% (rho %s);", s.keys[q].c_str(),
                    100 * s.importance[k * nk + q],
                    std::isnan(r) ? "-" : (r >= 0 ? "+" + Fixed(r, 3) : Fixed(r, 3)).c_str());
      out << line;
    }
    out << "\n";
  }
  if (!skipped.empty()) {
    out << "  not ranked (no derivative at any sample):";
    for (const std::string& n : skipped) out << " " << n;
    out << "\n";
  }
}

}  // namespace

std::string ModelName(SweepModel model) {
  switch (model) {
    case SweepModel::kQuaternion: return "quaternion";
    case SweepModel::kLegacy: return "legacy";
    case SweepModel::kBoth: return "both";
  }
  return "";
}

void UnwrapAngles(std::vector<double>* degrees, double reference_deg) {
  constexpr double kFullTurn = 360.0;
  const double c = std::isfinite(reference_deg) ? reference_deg : 0.0;
  for (double& v : *degrees) {
    if (std::isfinite(v)) v = c + std::remainder(v - c, kFullTurn);
  }
}

std::vector<MetricColumn> MetricColumns(const SweepOutcome& o) {
  const units::UnitSystem system = o.prepared->base.units;
  const double kNaN = std::nan("");
  const double kInf = std::numeric_limits<double>::infinity();
  std::optional<MetricValues> base;  // run once, when a circular metric needs it
  std::vector<MetricColumn> out;
  for (const MetricGroup& g : GroupsOf(o.model)) {
    for (const auto& [k, info] : g.metrics) {
      const bool lower = g.name != "compare" && k == kMinZ;
      MetricColumn col{g.name + "." + std::string(info.name),
                       std::string(units::UnitSymbol(info.dimension, system)), {}, {},
                       lower ? Tail::kLower : Tail::kUpper};
      col.values.reserve(o.results->size());
      col.censored.reserve(o.results->size());
      // Only a table overrun bounds a metric: the tension had passed the table's last load.
      const bool tension = g.name != "compare" && k == kPeakTens;
      for (const SampleResult& r : *o.results) {
        const double* v = g.values(r);
        col.values.push_back(v ? units::FromSi(v[k], info.dimension, system) : kNaN);
        const std::optional<RunFailure> f = g.failure(r);
        double bound = kNaN;
        if (f) {
          bound = lower ? -kInf : kInf;
          if (tension && std::isfinite(f->tension_exceeded)) {
            bound = units::FromSi(f->tension_exceeded, info.dimension, system);
          }
        }
        col.censored.push_back(bound);
      }
      if (info.circular) {
        if (!base) base = BaseCaseMetrics(o.prepared->base);
        UnwrapAngles(&col.values, units::FromSi((*base)[k], info.dimension, system));
      }
      out.push_back(std::move(col));
    }
  }
  return out;
}

namespace {

/// The bootstrap stream of a metric: the spec's seed and the metric's name (FNV-1a), so a
/// metric's interval does not depend on which other metrics are reported.
std::uint64_t BootstrapKey(const SweepTable& t, const std::string& name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return StreamKey(t.spec->seed, StreamDomain::kBootstrap, h, 0);
}

/// The group of a column: "quaternion" of "quaternion.peak_TENS".
std::string GroupOf(const std::string& name) { return name.substr(0, name.find('.')); }

/// Whether a column's spread (max − min of its finite values) is below kResolution of the
/// largest magnitude among its group's columns of the same unit.
std::vector<bool> BelowResolution(const SweepTable& t) {
  std::vector<double> spread, magnitude;
  for (const MetricColumn& c : t.columns) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, m = 0;
    for (const double v : c.values) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      m = std::max(m, std::abs(v));
    }
    spread.push_back(hi >= lo ? hi - lo : 0.0);
    magnitude.push_back(m);
  }
  std::vector<bool> out;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    double scale = 0;
    for (std::size_t j = 0; j < t.columns.size(); ++j) {
      if (t.columns[j].unit == t.columns[i].unit &&
          GroupOf(t.columns[j].name) == GroupOf(t.columns[i].name)) {
        scale = std::max(scale, magnitude[j]);
      }
    }
    out.push_back(spread[i] > 0 && spread[i] < kResolution * scale);
  }
  return out;
}

}  // namespace

std::vector<MetricStatistics> SummarizeMetrics(const SweepTable& t) {
  std::vector<MetricStatistics> out;
  for (const MetricColumn& c : t.columns) {
    out.push_back({c.name, c.unit,
                   Summarize(MetricSample{c.values, c.censored, c.tail, BootstrapKey(t, c.name)})});
  }
  return out;
}

std::vector<MetricStatistics> SummarizeMetrics(const SweepOutcome& o) { return SummarizeMetrics(TableOf(o)); }

std::vector<MetricCorrelations> RankCorrelations(const SweepTable& t) {
  const std::size_t np = t.spec->parameters.size();
  std::vector<MetricCorrelations> out;
  const std::vector<bool> noise = BelowResolution(t);
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const MetricColumn& c = t.columns[i];
    MetricCorrelations m{c.name, {}, {}, noise[i]};
    for (std::size_t p = 0; p < np; ++p) {
      m.rho.push_back(m.below_resolution ? std::nan("") : SpearmanRho(t.inputs[p], c.values));
      m.ranking.push_back(p);
    }
    const auto strength = [&](std::size_t p) { return std::isnan(m.rho[p]) ? -1.0 : std::abs(m.rho[p]); };
    std::stable_sort(m.ranking.begin(), m.ranking.end(),
                     [&](std::size_t a, std::size_t b) { return strength(a) > strength(b); });
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<MetricCorrelations> RankCorrelations(const SweepOutcome& o) { return RankCorrelations(TableOf(o)); }

SweepTable TableOf(const SweepOutcome& o) {
  SweepTable t;
  t.spec = o.spec;
  const std::size_t np = o.spec->parameters.size();
  const auto n = static_cast<std::int64_t>(o.results->size());
  t.inputs.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    for (std::int64_t i = 0; i < n; ++i) t.inputs[p].push_back(InputValue(o, i, p));
  }
  t.columns = MetricColumns(o);
  for (const SampleResult& r : *o.results) {
    t.ok.push_back(r.ok);
    t.errors.push_back(r.error);
    double at = std::nan("");
    for (const std::optional<RunFailure>& f : {r.quaternion_failure, r.legacy_failure}) {
      if (f && std::isfinite(f->t) && !(f->t >= at)) at = f->t;  // the earlier one
    }
    t.failed_at.push_back(at);
  }
  return t;
}

void WriteSamplesCsv(std::ostream& out, const SweepTable& t) {
  out << "index,status";
  for (const io::SweepParameter& p : t.spec->parameters) out << ',' << CsvField(p.key);
  for (const MetricColumn& c : t.columns) out << ',' << c.name;
  out << ",error\n";
  const auto n = static_cast<std::int64_t>(t.ok.size());
  for (std::int64_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out << i << ',' << (t.ok[k] ? "ok" : "failed");
    for (std::size_t p = 0; p < t.spec->parameters.size(); ++p) out << ',' << Number(t.inputs[p][k]);
    for (const MetricColumn& c : t.columns) out << ',' << Number(c.values[k]);
    out << ',' << CsvField(t.errors[k]) << '\n';
  }
}

void WriteSamplesCsv(std::ostream& out, const SweepOutcome& o) { WriteSamplesCsv(out, TableOf(o)); }

namespace {

/// `s` right-aligned in `width` characters (code points: "≥" is one).
std::string Pad(const std::string& s, std::size_t width) {
  std::size_t chars = 0;
  for (const char c : s) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return std::string(width > chars ? width - chars : 0, ' ') + s;
}

/// "value", "at_least" ("at_most" for a low tail), "unbounded", "unsupported".
const char* StandingKey(Standing s, Tail tail) {
  switch (s) {
    case Standing::kValue: return "value";
    case Standing::kAtLeast: return tail == Tail::kUpper ? "at_least" : "at_most";
    case Standing::kUnbounded: return "unbounded";
    case Standing::kUnsupported: return "unsupported";
  }
  return "";
}

/// A percentile's or bound's cell in summary.txt: the value, "≥ value" where a failure
/// decides it, "unbounded", "n/a" where n does not support it.
std::string Cell(const Estimate& e, Tail tail) {
  switch (e.standing) {
    case Standing::kValue: return G6(e.value);
    case Standing::kAtLeast: return (tail == Tail::kUpper ? "≥" : "≤") + G6(e.value);
    case Standing::kUnbounded: return "unbounded";
    case Standing::kUnsupported: return "n/a";
  }
  return "";
}

/// Why an estimate has no plain value, in words ("" when it has one).
std::string Reason(const Estimate& e, Tail tail, std::size_t n, const std::string& what,
                   bool high) {
  const std::string ns = std::to_string(n);
  switch (e.standing) {
    case Standing::kValue: return "";
    case Standing::kAtLeast:
      return std::string("a failed sample placed at its bound decides it: the value is at ") +
             (tail == Tail::kUpper ? "least" : "most") + " this";
    case Standing::kUnbounded: return "a failed sample with no bound decides it";
    case Standing::kUnsupported:
      if (e.order == 0 && what.find('@') != std::string::npos) {
        return "no order statistic of n = " + ns + " samples is a " + what +
               " tolerance bound: it needs n >= " + std::to_string(e.needed);
      }
      return "n = " + ns + " samples cannot support " + what + ": the " +
             (high ? "largest" : "smallest") + " of n lies on average at the " +
             (high ? "n/(n+1) = " : "1/(n+1) = ") +
             Fixed(100.0 * (high ? static_cast<double>(n) : 1.0) / static_cast<double>(n + 1), 2) +
             " % level; it needs n >= " + std::to_string(e.needed);
  }
  return "";
}

nlohmann::ordered_json EstimateJson(const Estimate& e, Tail tail, std::size_t n,
                                    const std::string& what, bool high = true) {
  nlohmann::ordered_json j;
  const bool has = e.standing == Standing::kValue || e.standing == Standing::kAtLeast;
  j["value"] = has ? nlohmann::ordered_json(e.value) : nlohmann::ordered_json(nullptr);
  j["standing"] = StandingKey(e.standing, tail);
  if (e.order > 0) {
    j["order"] = e.order;
    j["confidence_achieved"] = e.confidence;
  }
  if (e.standing == Standing::kUnsupported) j["samples_needed"] = e.needed;
  if (e.standing != Standing::kValue) j["reason"] = Reason(e, tail, n, what, high);
  return j;
}

/// The quantile names of a tail's tolerance bounds.
const std::array<const char*, 3>& BoundNames(Tail tail) {
  return tail == Tail::kUpper ? kUpperBoundNames : kLowerBoundNames;
}

/// A metric's statistics in summary.json.
nlohmann::ordered_json MetricJson(const MetricStatistics& m) {
  const MetricSummary& s = m.summary;
  const std::size_t n = s.count + s.failed;
  nlohmann::ordered_json e;
  e["unit"] = m.unit;
  e["count"] = s.count;
  e["failed"] = s.failed;
  e["tail"] = s.tail == Tail::kUpper ? "upper" : "lower";
  if (n == 0) return e;
  if (s.count > 0) {
    e["mean"] = s.mean;
    e["sigma"] = s.sigma;
    e["min"] = s.min;
    e["max"] = s.max;
  }
  nlohmann::ordered_json detail = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < kPercentiles.size(); ++i) {
    const Estimate& p = s.percentile_estimates[i];
    nlohmann::ordered_json d = EstimateJson(p, s.tail, n, kPercentileNames[i], kPercentiles[i] > 0.5);
    // The plain key: the value only where it is one (null with the reason in "percentiles").
    e[kPercentileNames[i]] = p.standing == Standing::kValue ? nlohmann::ordered_json(p.value)
                                                             : nlohmann::ordered_json(nullptr);
    const Interval& b = s.bootstrap[i];
    const auto finite = [](double v) {
      return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
    };
    // No interval of a percentile n does not support: it would describe the extrapolation.
    d["bootstrap_90"] = p.standing == Standing::kUnsupported
                            ? nlohmann::ordered_json(nullptr)
                            : nlohmann::ordered_json({finite(b.lo), finite(b.hi)});
    detail[kPercentileNames[i]] = d;
  }
  e["percentiles"] = detail;
  nlohmann::ordered_json bounds = nlohmann::ordered_json::object();
  for (std::size_t q = 0; q < kBoundTails.size(); ++q) {
    nlohmann::ordered_json bq = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < kConfidences.size(); ++c) {
      bq[kConfidenceNames[c]] = EstimateJson(
          s.bounds[q][c], s.tail, n,
          std::string(BoundNames(s.tail)[q]) + "@" + kConfidenceNames[c]);
    }
    bounds[BoundNames(s.tail)[q]] = bq;
  }
  e[s.tail == Tail::kUpper ? "upper_tolerance_bounds" : "lower_tolerance_bounds"] = bounds;
  return e;
}

/// The columns whose convergence with n is tabulated: each model's peak tension, the design
/// load (every metric would multiply the table without adding a decision).
bool Converged(const MetricColumn& c) {
  return c.name.size() > 10 && c.name.compare(c.name.size() - 10, 10, ".peak_TENS") == 0;
}

/// The convergence table's entries of one row: (name, estimate).
std::vector<std::pair<std::string, Estimate>> ConvergenceEntries(const MetricSummary& s) {
  return {{"P99", s.percentile_estimates[3]},
          {"P99.865", s.percentile_estimates[4]},
          {"P99@90%", s.bounds[1][0]},
          {"P99.865@90%", s.bounds[2][0]},
          {"P99.865@95%", s.bounds[2][1]}};
}

nlohmann::ordered_json ConvergenceJson(const SweepTable& t) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const MetricColumn& c : t.columns) {
    if (!Converged(c)) continue;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const ConvergenceRow& r :
         Convergence(MetricSample{c.values, c.censored, c.tail, BootstrapKey(t, c.name)})) {
      nlohmann::ordered_json row;
      row["n"] = r.n;
      for (const auto& [name, e] : ConvergenceEntries(r.summary)) {
        const bool has = e.standing == Standing::kValue || e.standing == Standing::kAtLeast;
        row[name] = has ? nlohmann::ordered_json(e.value) : nlohmann::ordered_json(nullptr);
      }
      rows.push_back(row);
    }
    j[c.name] = rows;
  }
  return j;
}

void WriteConvergenceText(std::ostream& out, const SweepTable& t) {
  for (const MetricColumn& c : t.columns) {
    if (!Converged(c)) continue;
    const std::vector<ConvergenceRow> rows =
        Convergence(MetricSample{c.values, c.censored, c.tail, BootstrapKey(t, c.name)});
    if (rows.size() < 2) continue;
    out << "\nConvergence with n of " << c.name << " [" << c.unit
        << "] (the first n samples; bounds at 90 %/95 % confidence):\n" << Pad("n", 8);
    for (const auto& [name, e] : ConvergenceEntries(rows.front().summary)) out << ' ' << Pad(name, 14);
    out << '\n';
    for (const ConvergenceRow& r : rows) {
      out << Pad(std::to_string(r.n), 8);
      for (const auto& [name, e] : ConvergenceEntries(r.summary)) {
        out << ' ' << Pad(e.standing == Standing::kUnsupported ? "n/a" : Cell(e, c.tail), 14);
      }
      out << '\n';
    }
  }
}

/// summary.json up to the rank correlations: the header, every metric's statistics, ρ.
nlohmann::ordered_json SummaryJsonHead(const SweepTable& t, const SweepHeader& h) {
  nlohmann::ordered_json j;
  j["spec"] = t.spec->source;
  j["base_case"] = t.spec->base_case_path;
  j["title"] = h.title;
  j["units"] = h.units;
  j["model"] = h.model;
  j["samples"] = t.ok.size();
  if (!h.stopped.empty()) j["stopped"] = h.stopped;
  j["seed"] = t.spec->seed;
  j["latin_hypercube"] = t.spec->latin_hypercube;
  j["percentile_definition"] =
      "Hyndman-Fan type 7: linear interpolation between order statistics, h = (n-1)p";
  j["tolerance_bound_definition"] =
      "Wilks one-sided nonparametric: the r-th largest (smallest, lower tail) of the n samples, "
      "r the largest with P(Bin(n, 1-p) >= r) >= confidence; failed samples counted at their "
      "bound (+inf, -inf for a lower tail, when none)";
  j["bootstrap_definition"] = "percentile bootstrap, 90% two-sided, " +
                              std::to_string(kBootstrapResamples) + " resamples, seeded";
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const MetricStatistics& m : SummarizeMetrics(t)) metrics[m.name] = MetricJson(m);
  j["metrics"] = metrics;
  j["convergence"] = ConvergenceJson(t);
  nlohmann::ordered_json rank = nlohmann::ordered_json::object();
  nlohmann::ordered_json unranked = nlohmann::ordered_json::array();
  for (const MetricCorrelations& m : RankCorrelations(t)) {
    nlohmann::ordered_json e = nlohmann::ordered_json::object();
    for (std::size_t p : m.ranking) {
      e[t.spec->parameters[p].key] =
          std::isnan(m.rho[p]) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.rho[p]);
    }
    rank[m.metric] = e;
    if (m.below_resolution) unranked.push_back(m.metric);
  }
  j["rank_correlation"] = "Spearman (ties at their average rank), inputs by decreasing |rho|";
  j["rank_correlations"] = rank;
  j["not_ranked_below_resolution"] = unranked;
  return j;
}

/// summary.json's failures, and the document written.
void WriteSummaryJsonTail(std::ostream& out, nlohmann::ordered_json& j, const SweepTable& t) {
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < t.ok.size(); ++i) {
    if (t.ok[i]) continue;
    const double at = i < t.failed_at.size() ? t.failed_at[i] : std::nan("");
    failures.push_back({{"index", i},
                        {"t_s", std::isfinite(at) ? nlohmann::ordered_json(at) : nlohmann::ordered_json(nullptr)},
                        {"error", t.errors[i]}});
  }
  j["failed"] = failures.size();
  j["failures"] = failures;
  // replace: a spec or base path that is not UTF-8 is written with U+FFFD, not a type_error.
  out << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
}

/// summary.txt's tolerance bounds and bootstrap intervals, one row per metric with a spread.
void WriteBoundsText(std::ostream& out, const SweepTable& t,
                     const std::vector<MetricStatistics>& stats) {
  const int width = NameWidth(t);
  out << "\nOne-sided tolerance bounds (Wilks, nonparametric: the r-th largest of the n samples, "
         "r the largest with P(Bin(n, 1-p) >= r) >= the confidence; a minimum's (min_Z) are "
         "lower bounds of P5, P1, P0.135 by the r-th smallest; \"n/a (N)\": it needs N samples):\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-*s", width, "metric");
  out << line;
  for (const char* q : kUpperBoundNames) {
    for (const char* c : kConfidenceNames) out << ' ' << Pad(std::string(q) + "@" + c, 15);
  }
  out << '\n';
  for (const MetricStatistics& m : stats) {
    const MetricSummary& s = m.summary;
    if (s.count + s.failed == 0 || (s.failed == 0 && s.min == s.max)) continue;
    std::snprintf(line, sizeof line, "%-*s", width,
                  (m.name + (s.tail == Tail::kLower ? " (lower)" : "")).c_str());
    out << line;
    for (const auto& bq : s.bounds) {
      for (const Estimate& e : bq) {
        out << ' '
            << Pad(e.standing == Standing::kUnsupported ? "n/a (" + std::to_string(e.needed) + ")"
                                                        : Cell(e, s.tail),
                   15);
      }
    }
    out << '\n';
  }
  out << "\n" << Fixed(100 * kBootstrapLevel, 0) << " % bootstrap intervals ("
      << kBootstrapResamples << " resamples, seeded):\n";
  std::snprintf(line, sizeof line, "%-*s", width, "metric");
  out << line;
  for (std::size_t i = 2; i < kPercentiles.size(); ++i) out << ' ' << Pad(kPercentileNames[i], 25);
  out << '\n';
  for (const MetricStatistics& m : stats) {
    const MetricSummary& s = m.summary;
    if (s.count + s.failed == 0 || (s.failed == 0 && s.min == s.max)) continue;
    std::snprintf(line, sizeof line, "%-*s", width, m.name.c_str());
    out << line;
    for (std::size_t i = 2; i < kPercentiles.size(); ++i) {
      const bool shown = s.percentile_estimates[i].standing != Standing::kUnsupported;
      out << ' ' << Pad(shown ? G6(s.bootstrap[i].lo) + " – " + G6(s.bootstrap[i].hi) : "n/a", 25);
    }
    out << '\n';
  }
}

/// summary.txt up to the rank correlations: the header, the metrics' table, ρ.
void WriteSummaryTextHead(std::ostream& out, const SweepTable& t, const SweepHeader& h) {
  const std::size_t failed = Failures(t);
  out << "drogue sweep: " << t.spec->source << "\n"
      << "base case:    " << t.spec->base_case_path << " (" << h.title << ")\n"
      << "model:        " << h.model << "\n"
      << "samples:      " << t.ok.size() << " (" << failed << " failed)";
  if (t.spec->method == io::SweepMethod::kMonteCarlo) {
    out << ", seed " << t.spec->seed << (t.spec->latin_hypercube ? ", Latin hypercube" : "");
  }
  if (!h.stopped.empty()) out << "\nstopped:      " << h.stopped;
  out << "\nparameters:  ";
  for (const io::SweepParameter& p : t.spec->parameters) out << ' ' << p.key;
  out << "\npercentiles:  Hyndman-Fan type 7 (linear between order statistics) over the "
         "completed runs and the failed ones at their bound (\"≥\": a failure decides it; "
         "\"n/a\": n cannot support it); n counts both, mean to max the completed runs\n\n";
  const int width = NameWidth(t);
  const std::vector<MetricStatistics> stats = SummarizeMetrics(t);
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %-8s %6s %5s", width, "metric", "unit", "n", "fail");
  out << line;
  for (const char* c : {"mean", "sigma", "min", "P1", "P50", "P95", "P99", "P99.865", "max"}) {
    out << ' ' << Pad(c, 12);
  }
  out << '\n';
  // Per percentile, the largest n of a metric that cannot support it (0: every metric can).
  std::array<std::size_t, kPercentiles.size()> unsupported_n{};
  for (const MetricStatistics& m : stats) {
    const MetricSummary& s = m.summary;
    const std::size_t n = s.count + s.failed;
    std::snprintf(line, sizeof line, "%-*s %-8s %6zu %5zu", width, m.name.c_str(),
                  m.unit.c_str(), n, s.failed);
    out << line;
    if (n > 0) {
      for (const double v : {s.mean, s.sigma, s.min}) out << ' ' << Pad(s.count ? G6(v) : "-", 12);
      for (std::size_t i = 0; i < kPercentiles.size(); ++i) {
        const Estimate& e = s.percentile_estimates[i];
        out << ' ' << Pad(Cell(e, s.tail), 12);
        if (e.standing == Standing::kUnsupported) unsupported_n[i] = std::max(unsupported_n[i], n);
      }
      out << ' ' << Pad(s.count ? G6(s.max) : "-", 12);
    }
    out << '\n';
  }
  for (std::size_t i = 0; i < kPercentiles.size(); ++i) {
    const std::size_t n = unsupported_n[i];
    if (n == 0) continue;
    const bool high = kPercentiles[i] > 0.5;
    const double level = high ? static_cast<double>(n) / static_cast<double>(n + 1)
                              : 1.0 / static_cast<double>(n + 1);
    out << "n/a: " << n << " samples cannot support " << kPercentileNames[i] << " (it needs n >= "
        << SamplesSupporting(kPercentiles[i]) << "): the " << (high ? "largest" : "smallest")
        << " of n lies on average at the " << (high ? "n/(n+1)" : "1/(n+1)") << " = "
        << Fixed(100 * level, 2) << " % level, so the type-7 value would be an interpolation "
        << "towards the " << (high ? "largest" : "smallest") << " sample, not an estimate"
        << (n < t.ok.size() ? " (metrics with that many samples or fewer)" : "") << ".\n";
  }
  WriteBoundsText(out, t, stats);
  WriteConvergenceText(out, t);
  WriteRankCorrelationText(out, t);
}

/// summary.txt's list of failures: every one, with where its run stopped.
void WriteFailuresText(std::ostream& out, const SweepTable& t) {
  const std::size_t failed = Failures(t);
  if (failed == 0) return;
  out << "\nfailures (" << failed << "):\n";
  for (std::size_t i = 0; i < t.ok.size(); ++i) {
    if (t.ok[i]) continue;
    out << "  sample " << i;
    if (i < t.failed_at.size() && std::isfinite(t.failed_at[i])) {
      out << " (at T = " << G6(t.failed_at[i]) << " s)";
    }
    out << ": " << t.errors[i] << "\n";
  }
}

SweepHeader HeaderOf(const SweepOutcome& o) {
  return {o.prepared->base.title,
          o.prepared->base.units == units::UnitSystem::kMetric ? "metric" : "english",
          ModelName(o.model), o.stopped};
}

}  // namespace

void WriteSummaryJson(std::ostream& out, const SweepTable& t, const SweepHeader& h) {
  nlohmann::ordered_json j = SummaryJsonHead(t, h);
  WriteSummaryJsonTail(out, j, t);
}

void WriteSummaryText(std::ostream& out, const SweepTable& t, const SweepHeader& h) {
  WriteSummaryTextHead(out, t, h);
  WriteFailuresText(out, t);
}

/// A number, or null where it is not finite (JSON has no NaN).
static nlohmann::ordered_json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

void WriteSummaryJson(std::ostream& out, const SweepOutcome& o) {
  const SweepTable t = TableOf(o);
  nlohmann::ordered_json j = SummaryJsonHead(t, HeaderOf(o));
  if (o.sensitivities != nullptr) {
    const Sensitivities& sv = *o.sensitivities;
    const units::UnitSystem system = o.prepared->base.units;
    nlohmann::ordered_json js = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < sv.metrics.size(); ++k) {
      const MetricSensitivity& m = sv.metrics[k];
      const MetricInfo& info = Metrics()[k];
      nlohmann::ordered_json e;
      e["unit"] = std::string(units::UnitSymbol(info.dimension, system));
      e["value"] = JsonNumber(units::FromSi(m.value, info.dimension, system));
      e["t_s"] = JsonNumber(m.time);
      if (!m.no_derivative.empty()) {
        e["no_derivative"] = m.no_derivative;
        js[std::string(info.name)] = e;
        continue;
      }
      for (std::size_t i = 0; i < sv.keys.size(); ++i) {
        e["d_d"][sv.keys[i]] = {{"method", sv.jet[i] ? "jet" : "central_only"},
                                {"exact", sv.jet[i] ? nlohmann::ordered_json(units::FromSi(
                                                          m.exact[i], info.dimension, system))
                                                    : nlohmann::ordered_json(nullptr)},
                                {"central_difference", units::FromSi(m.central[i], info.dimension, system)},
                                {"one_sided", static_cast<bool>(sv.forward[i])},
                                {"base_value", sv.base_values[i]},
                                {"half_step", sv.steps[i]},
                                {"disagree", i < m.disagree.size() && m.disagree[i]},
                                {"competing_within_reach",
                                 i < m.within_reach.size() && m.within_reach[i] >= 0
                                     ? nlohmann::ordered_json(m.within_reach[i])
                                     : nlohmann::ordered_json(nullptr)}};
      }
      nlohmann::ordered_json comp = nlohmann::ordered_json::array();
      for (const CompetingPeak& c : m.competing) {
        nlohmann::ordered_json jc;
        jc["value"] = units::FromSi(c.value, info.dimension, system);
        jc["t_s"] = c.time;
        for (std::size_t i = 0; i < sv.keys.size(); ++i) {
          jc["d_d_exact"][sv.keys[i]] = sv.jet[i] ? nlohmann::ordered_json(units::FromSi(
                                                        c.exact[i], info.dimension, system))
                                                  : nlohmann::ordered_json(nullptr);
        }
        comp.push_back(jc);
      }
      e["competing_maxima"] = comp;
      e["near_switch"] = m.near_switch;
      js[std::string(info.name)] = e;
    }
    j["sensitivities"] = js;
  }
  if (o.sample_sensitivities != nullptr) {
    const SampleSensitivities& ss = *o.sample_sensitivities;
    const std::vector<MetricCorrelations> rho = RankCorrelations(o);
    const units::UnitSystem system = o.prepared->base.units;
    const std::size_t nk = ss.keys.size();
    nlohmann::ordered_json js;
    js["method"] = "exact d/dp by Jet at every completed sample; importance = mean |dM/dp|*sigma_p, normalized per metric";
    js["keys"] = ss.keys;
    js["sigma"] = ss.sigma;
    js["jet_failures"] = ss.jet_failures;
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < kNumMetrics; ++k) {
      if (ss.used[k] == 0) continue;
      const MetricInfo& info = Metrics()[k];
      const std::string name(info.name);
      nlohmann::ordered_json e;
      e["samples"] = ss.used[k];
      for (std::size_t q = 0; q < nk; ++q) {
        double mean = 0;  // the mean derivative over the samples used, in report units
        for (std::int64_t i = 0; i < ss.samples; ++i) {
          bool all = true;
          for (std::size_t r = 0; r < nk; ++r) all = all && std::isfinite(ss.at(i, k, r));
          if (all) mean += ss.at(i, k, q);
        }
        mean /= static_cast<double>(ss.used[k]);
        e["d_d"][ss.keys[q]] = {{"importance", ss.importance[k * nk + q]},
                                {"mean_exact", JsonNumber(units::FromSi(mean, info.dimension, system))},
                                {"rho", JsonNumber(RhoOf(rho, o, name, ss.keys[q]))}};
      }
      metrics[name] = e;
    }
    js["metrics"] = metrics;
    j["sample_sensitivities"] = js;
  }
  if (o.model == SweepModel::kBoth) {
    const CauseCounts n = CountCauses(o);
    j["divergence_causes"] = {{"compared", n.compared},       {"diverging", n.diverging},
                              {"legacy_step", n.step},         {"freeze_window", n.freeze},
                              {"formulation", n.formulation}};
  }
  WriteSummaryJsonTail(out, j, t);
}

void WriteSummaryText(std::ostream& out, const SweepOutcome& o) {
  const SweepTable t = TableOf(o);
  WriteSummaryTextHead(out, t, HeaderOf(o));
  if (o.sensitivities != nullptr) WriteSensitivityText(out, o);
  if (o.sample_sensitivities != nullptr) WriteSampleSensitivityText(out, o);
  if (o.model == SweepModel::kBoth) {
    const CauseCounts n = CountCauses(o);
    out << "\ndivergence (legacy vs the quaternion reference, drogue compare's thresholds): "
        << n.diverging << " of " << n.compared << " compared samples diverge; with a divergence "
        << "of the legacy's step error " << n.step << ", of a freeze window " << n.freeze
        << ", of the formulation " << n.formulation << "\n";
  }
  WriteFailuresText(out, t);
}

}  // namespace drogue::core::sweep
