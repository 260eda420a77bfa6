#include "core/sweep/sweep_until.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/models/error.h"
#include "core/sweep/statistics.h"
#include "core/sweep/sweep_report.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

std::string Percent(double fraction) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g %%", 100 * fraction);
  return b;
}

std::string G6(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

/// Whether `rule` holds over `results`; `why` says how far it is.
bool Met(const io::SweepSpec& spec, const PreparedSweep& prepared, SweepModel model,
         const std::vector<SampleResult>& results, const StopRule& rule, std::string* why) {
  SweepOutcome o;
  o.spec = &spec;
  o.prepared = &prepared;
  o.model = model;
  o.results = &results;
  const std::string what = std::string(kConfidenceNames[rule.confidence]) + " bound of " +
                           kUpperBoundNames[rule.quantile] + " of " + rule.metric;
  for (const MetricStatistics& m : SummarizeMetrics(o)) {
    if (m.name != rule.metric) continue;
    const Estimate& bound = m.summary.bounds[rule.quantile][rule.confidence];
    // The percentile of kPercentiles with the same level (P95, P99, P99.865 are its last 3).
    const Estimate& q = m.summary.percentile_estimates[rule.quantile + 2];
    if (bound.standing != Standing::kValue || q.standing != Standing::kValue) {
      *why = "the " + what + " has no plain value at n = " + std::to_string(results.size()) +
             (bound.standing == Standing::kUnsupported
                  ? " (it needs n >= " + std::to_string(bound.needed) + ")"
                  : " (a failed sample decides it)");
      return false;
    }
    const double width = (bound.value - q.value) / std::abs(q.value);
    *why = "the " + what + ", " + G6(bound.value) + " " + m.unit + ", is " + Percent(width) +
           " above the percentile " + G6(q.value) + " at n = " + std::to_string(results.size()) +
           " (target " + Percent(rule.relative_width) + ")";
    return width <= rule.relative_width;
  }
  throw InputError("--until: no metric " + rule.metric + " in this sweep");
}

}  // namespace

StopRule ParseStopRule(const std::string& text, const std::string& option) {
  const auto fail = [&](const std::string& why) -> StopRule {
    throw InputError(option + " " + text + ": " + why +
                     " (expected PERCENTILE:CONFIDENCE:WIDTH, e.g. P99.865:0.9:2%)");
  };
  const std::size_t a = text.find(':');
  const std::size_t b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos) return fail("three parts separated by ':'");
  StopRule r;
  const std::string p = text.substr(0, a), c = text.substr(a + 1, b - a - 1), w = text.substr(b + 1);
  bool found = false;
  for (std::size_t i = 0; i < kUpperBoundNames.size(); ++i) {
    if (p == kUpperBoundNames[i]) {
      r.quantile = i;
      found = true;
    }
  }
  if (!found) return fail("percentile '" + p + "': one of P95, P99, P99.865");
  char* end = nullptr;
  const double conf = std::strtod(c.c_str(), &end);
  found = false;
  for (std::size_t i = 0; i < kConfidences.size() && end != c.c_str() && *end == '\0'; ++i) {
    if (conf == kConfidences[i]) {
      r.confidence = i;
      found = true;
    }
  }
  if (!found) return fail("confidence '" + c + "': 0.9 or 0.95");
  const bool percent = !w.empty() && w.back() == '%';
  const std::string number = percent ? w.substr(0, w.size() - 1) : w;
  const double width = std::strtod(number.c_str(), &end);
  if (number.empty() || *end != '\0' || !(width > 0) || !std::isfinite(width)) {
    return fail("width '" + w + "': a positive number, a fraction or a percentage");
  }
  r.relative_width = percent ? width / 100 : width;
  return r;
}

UntilOutcome RunSweepUntil(const io::SweepSpec& spec, const PreparedSweep& prepared,
                           const SweepRunOptions& options, SweepModel model,
                           const StopRule& rule, std::int64_t block) {
  if (block < 1) throw InputError("--until-block " + std::to_string(block) + ": must be at least 1");
  UntilOutcome out;
  const std::int64_t budget = prepared.design.samples;
  std::string why;
  for (std::int64_t first = 0; first < budget;) {
    const std::int64_t last = std::min(budget, first + block);
    std::vector<SampleResult> r =
        RunSweepRange(prepared.base, prepared.targets, prepared.design, first, last, options);
    const bool cut_short = static_cast<std::int64_t>(r.size()) < last - first;
    for (SampleResult& s : r) out.results.push_back(std::move(s));
    if (cut_short) {  // a stop request (a signal): the samples so far, none judged
      out.interrupted = true;
      out.stopped = "interrupted after " + std::to_string(out.results.size()) + " of " +
                    std::to_string(budget) + " samples";
      return out;
    }
    first = last;
    if (Met(spec, prepared, model, out.results, rule, &why)) {
      out.stopped = "stopped after " + std::to_string(out.results.size()) + " of " +
                    std::to_string(budget) + " samples: " + why;
      return out;
    }
  }
  out.stopped = "the budget of " + std::to_string(budget) + " samples (the spec's) is spent: " + why;
  return out;
}

}  // namespace drogue::core::sweep
