#include "core/sweep/sweep_report.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <functional>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/io/case_fields.h"
#include "core/sweep/rank_correlation.h"

namespace drogue::core::sweep {
namespace {

/// A group of metrics of the samples: their prefix, their descriptions and where a sample
/// keeps their values (null when it does not have them).
struct MetricGroup {
  std::string name;
  std::vector<std::pair<std::size_t, MetricInfo>> metrics;  ///< index in the values, info
  std::function<const double*(const SampleResult&)> values;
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
    out.push_back({"quaternion", All(Metrics(), false), [](const SampleResult& r) {
                     return r.quaternion ? r.quaternion->data() : nullptr;
                   }});
  }
  if (RunsLegacy(m)) {
    out.push_back({"legacy", All(Metrics(), true), [](const SampleResult& r) {
                     return r.legacy ? r.legacy->data() : nullptr;
                   }});
  }
  if (m == SweepModel::kBoth) {
    out.push_back({"compare", All(DivergenceMetrics(), true), [](const SampleResult& r) {
                     return r.divergence ? r.divergence->data() : nullptr;
                   }});
  }
  return out;
}


std::string Number(double v) { return std::isfinite(v) ? io::FormatNumber(v) : std::string(); }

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
    for (std::size_t p : m.ranking) {
      if (!std::isnan(m.rho[p])) out << " [" << p + 1 << "]";
    }
    out << "\n";
  }
}

/// The run_metrics.h metric a sensitivity is of.
std::size_t MetricOf(SensitivityMetric m) {
  switch (m) {
    case SensitivityMetric::kPeakTens: return kPeakTens;
    case SensitivityMetric::kMinZ: return kMinZ;
    case SensitivityMetric::kMaxOmy: return kMaxOmy;
  }
  return kPeakTens;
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
         "ceres::Jet through the integration; central differences beside; rho: the sweep's "
         "rank correlation where the parameter is dispersed):\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %12s %-7s %8s  %-26s %14s %14s %7s\n", "metric",
                "value", "unit", "at T", "parameter (value)", "d/dp exact", "central diff",
                "rho");
  out << line;
  for (int k = 0; k < kSensitivityMetricCount; ++k) {
    const auto sm = static_cast<SensitivityMetric>(k);
    const MetricSensitivity& m = s.metrics[static_cast<std::size_t>(k)];
    const MetricInfo& info = Metrics()[MetricOf(sm)];
    const std::string unit(units::UnitSymbol(info.dimension, system));
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      const double r = RhoOf(rho, o, SensitivityMetricName(sm), s.keys[i]);
      char rs[16] = "-";
      if (!std::isnan(r)) std::snprintf(rs, sizeof rs, "%+.3f", r);
      const std::string param = s.keys[i] + " (" + io::FormatNumber(s.base_values[i]) + ")";
      std::snprintf(line, sizeof line, "%-10s %12.6g %-7s %8.3f  %-26s %14.7g %14.7g %7s\n",
                    i == 0 ? SensitivityMetricName(sm) : "",
                    units::FromSi(m.value, info.dimension, system), unit.c_str(), m.time,
                    param.c_str(), units::FromSi(m.exact[i], info.dimension, system),
                    units::FromSi(m.central[i], info.dimension, system), rs);
      out << line;
    }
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

void UnwrapAngles(std::vector<double>* degrees) {
  constexpr double kFullTurn = 360.0;
  double s = 0, c = 0;
  for (double v : *degrees) {
    if (!std::isfinite(v)) continue;
    s += std::sin(v * units::kPi / 180.0);
    c += std::cos(v * units::kPi / 180.0);
  }
  if (s == 0 && c == 0) return;  // no value, or no mean direction: left as they are
  const double mean = std::atan2(s, c) * 180.0 / units::kPi;
  for (double& v : *degrees) {
    if (std::isfinite(v)) v = mean + std::remainder(v - mean, kFullTurn);
  }
}

std::vector<MetricColumn> MetricColumns(const SweepOutcome& o) {
  const units::UnitSystem system = o.prepared->base.units;
  const double kNaN = std::nan("");
  std::vector<MetricColumn> out;
  for (const MetricGroup& g : GroupsOf(o.model)) {
    for (const auto& [k, info] : g.metrics) {
      MetricColumn col{g.name + "." + std::string(info.name),
                       std::string(units::UnitSymbol(info.dimension, system)), {}};
      col.values.reserve(o.results->size());
      for (const SampleResult& r : *o.results) {
        const double* v = g.values(r);
        col.values.push_back(v ? units::FromSi(v[k], info.dimension, system) : kNaN);
      }
      if (info.circular) UnwrapAngles(&col.values);
      out.push_back(std::move(col));
    }
  }
  return out;
}

std::vector<MetricStatistics> SummarizeMetrics(const SweepTable& t) {
  std::vector<MetricStatistics> out;
  for (const MetricColumn& c : t.columns) out.push_back({c.name, c.unit, Summarize(c.values)});
  return out;
}

std::vector<MetricStatistics> SummarizeMetrics(const SweepOutcome& o) { return SummarizeMetrics(TableOf(o)); }

std::vector<MetricCorrelations> RankCorrelations(const SweepTable& t) {
  const std::size_t np = t.spec->parameters.size();
  std::vector<MetricCorrelations> out;
  for (const MetricColumn& c : t.columns) {
    MetricCorrelations m{c.name, {}, {}};
    for (std::size_t p = 0; p < np; ++p) {
      m.rho.push_back(SpearmanRho(t.inputs[p], c.values));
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

/// summary.json up to the rank correlations: the header, every metric's statistics, ρ.
nlohmann::ordered_json SummaryJsonHead(const SweepTable& t, const SweepHeader& h) {
  nlohmann::ordered_json j;
  j["spec"] = t.spec->source;
  j["base_case"] = t.spec->base_case_path;
  j["title"] = h.title;
  j["units"] = h.units;
  j["model"] = h.model;
  j["samples"] = t.ok.size();
  j["seed"] = t.spec->seed;
  j["latin_hypercube"] = t.spec->latin_hypercube;
  j["percentile_definition"] =
      "Hyndman-Fan type 7: linear interpolation between order statistics, h = (n-1)p";
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const MetricStatistics& m : SummarizeMetrics(t)) {
    nlohmann::ordered_json e;
    e["unit"] = m.unit;
    e["count"] = m.summary.count;
    if (m.summary.count > 0) {
      e["mean"] = m.summary.mean;
      e["sigma"] = m.summary.sigma;
      e["min"] = m.summary.min;
      e["max"] = m.summary.max;
      for (std::size_t i = 0; i < kPercentiles.size(); ++i) {
        e[kPercentileNames[i]] = m.summary.percentiles[i];
      }
    }
    metrics[m.name] = e;
  }
  j["metrics"] = metrics;
  nlohmann::ordered_json rank = nlohmann::ordered_json::object();
  for (const MetricCorrelations& m : RankCorrelations(t)) {
    nlohmann::ordered_json e = nlohmann::ordered_json::object();
    for (std::size_t p : m.ranking) {
      e[t.spec->parameters[p].key] =
          std::isnan(m.rho[p]) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.rho[p]);
    }
    rank[m.metric] = e;
  }
  j["rank_correlation"] = "Spearman (ties at their average rank), inputs by decreasing |rho|";
  j["rank_correlations"] = rank;
  return j;
}

/// summary.json's failures, and the document written.
void WriteSummaryJsonTail(std::ostream& out, nlohmann::ordered_json& j, const SweepTable& t) {
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < t.ok.size(); ++i) {
    if (!t.ok[i]) failures.push_back({{"index", i}, {"error", t.errors[i]}});
  }
  j["failed"] = failures.size();
  j["failures"] = failures;
  // replace: a spec or base path that is not UTF-8 is written with U+FFFD, not a type_error.
  out << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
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
  out << "\nparameters:  ";
  for (const io::SweepParameter& p : t.spec->parameters) out << ' ' << p.key;
  out << "\npercentiles:  Hyndman-Fan type 7 (linear between order statistics)\n\n";
  const int width = NameWidth(t);
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %-8s %6s %12s %12s %12s %12s %12s %12s %12s %12s %12s\n",
                width, "metric", "unit", "n", "mean", "sigma", "min", "P1", "P50", "P95", "P99",
                "P99.865", "max");
  out << line;
  for (const MetricStatistics& m : SummarizeMetrics(t)) {
    const MetricSummary& s = m.summary;
    if (s.count == 0) {
      std::snprintf(line, sizeof line, "%-*s %-8s %6zu\n", width, m.name.c_str(), m.unit.c_str(), s.count);
    } else {
      std::snprintf(line, sizeof line,
                    "%-*s %-8s %6zu %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g\n",
                    width, m.name.c_str(), m.unit.c_str(), s.count, s.mean, s.sigma, s.min,
                    s.percentiles[0], s.percentiles[1], s.percentiles[2], s.percentiles[3],
                    s.percentiles[4], s.max);
    }
    out << line;
  }
  WriteRankCorrelationText(out, t);
}

/// summary.txt's list of failures (the first kListed).
void WriteFailuresText(std::ostream& out, const SweepTable& t) {
  const std::size_t failed = Failures(t);
  if (failed == 0) return;
  constexpr std::size_t kListed = 20;  // the rest are in samples.csv and summary.json
  out << "\nfailures (" << failed << "):\n";
  std::size_t listed = 0;
  for (std::size_t i = 0; i < t.ok.size() && listed < kListed; ++i) {
    if (t.ok[i]) continue;
    out << "  sample " << i << ": " << t.errors[i] << "\n";
    ++listed;
  }
  if (failed > kListed) out << "  … " << failed - kListed << " more in samples.csv\n";
}

SweepHeader HeaderOf(const SweepOutcome& o) {
  return {o.prepared->base.title,
          o.prepared->base.units == units::UnitSystem::kMetric ? "metric" : "english",
          ModelName(o.model)};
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

void WriteSummaryJson(std::ostream& out, const SweepOutcome& o) {
  const SweepTable t = TableOf(o);
  nlohmann::ordered_json j = SummaryJsonHead(t, HeaderOf(o));
  if (o.sensitivities != nullptr) {
    const Sensitivities& sv = *o.sensitivities;
    const units::UnitSystem system = o.prepared->base.units;
    nlohmann::ordered_json js = nlohmann::ordered_json::object();
    for (int k = 0; k < kSensitivityMetricCount; ++k) {
      const auto sm = static_cast<SensitivityMetric>(k);
      const MetricSensitivity& m = sv.metrics[static_cast<std::size_t>(k)];
      const MetricInfo& info = Metrics()[MetricOf(sm)];
      nlohmann::ordered_json e;
      e["unit"] = std::string(units::UnitSymbol(info.dimension, system));
      e["value"] = units::FromSi(m.value, info.dimension, system);
      e["t_s"] = m.time;
      for (std::size_t i = 0; i < sv.keys.size(); ++i) {
        e["d_d"][sv.keys[i]] = {{"exact", units::FromSi(m.exact[i], info.dimension, system)},
                                {"central_difference", units::FromSi(m.central[i], info.dimension, system)},
                                {"base_value", sv.base_values[i]},
                                {"half_step", sv.steps[i]}};
      }
      js[SensitivityMetricName(sm)] = e;
    }
    j["sensitivities"] = js;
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
