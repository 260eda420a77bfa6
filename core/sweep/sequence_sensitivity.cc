#include "core/sweep/sequence_sensitivity.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>

#include "core/models/error.h"

using drogue::core::models::RunError;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The metrics of one run of `c`, or the reason it gave none.
std::optional<SequenceMetricValues> MetricsOf(const PreparedSequenceSweep& p,
                                              const sequence::SequenceCase& c,
                                              const sequence::SequenceOptions& options,
                                              std::string* why) {
  SequenceMetricsAccumulator acc(p.metrics);
  const sequence::SequenceResult r =
      sequence::RunSequence(c, options, [&](const sequence::SequenceRow& row) { acc.Observe(row); });
  if (r.end == sequence::SequenceEnd::kError) {
    *why = r.error;
    return std::nullopt;
  }
  acc.Finish(r);
  return acc.values();
}

bool Differentiated(const std::string& name) { return name.rfind("t_peak_", 0) != 0; }

}  // namespace

SequenceSensitivities CalcSequenceSensitivities(const PreparedSequenceSweep& p,
                                                const sequence::SequenceOptions& options) {
  SequenceSensitivities s;
  std::string why;
  const std::optional<SequenceMetricValues> base = MetricsOf(p, p.base.sequence, options, &why);
  if (!base) throw RunError("sensitivities: the base case's run failed: " + why);
  const std::vector<SequenceMetricInfo>& info = p.metrics.metrics();
  for (std::size_t m = 0; m < info.size(); ++m) {
    if (!Differentiated(info[m].name)) continue;
    SequenceMetricSensitivity ms;
    ms.metric = m;
    ms.value = (*base)[m];
    s.metrics.push_back(ms);
  }
  for (const SequenceOverlayTarget& target : p.sensitivity_targets) {
    const double b = target.BaseValue(p.base.sequence);
    const double h = b == 0 ? kSequenceAbsoluteStep : kSequenceRelativeStep * std::abs(b);
    s.keys.push_back(target.key());
    s.base_values.push_back(b);
    s.steps.push_back(h);
    // m(b − 2h), m(b − h), m(b + h), m(b + 2h).
    std::vector<std::optional<SequenceMetricValues>> runs;
    std::string failure;
    for (const double offset : {-2.0, -1.0, 1.0, 2.0}) {
      sequence::SequenceCase c = p.base.sequence;
      std::string run_why;
      try {
        target.Apply(c, b + offset * h);
        runs.push_back(MetricsOf(p, c, options, &run_why));
      } catch (const std::exception& e) {
        run_why = e.what();
        runs.push_back(std::nullopt);
      }
      if (!runs.back() && failure.empty()) failure = target.key() + " = b" + (offset < 0 ? "" : "+") +
                                                     std::to_string(static_cast<int>(offset)) + "h: " + run_why;
    }
    s.failures.push_back(failure);
    for (SequenceMetricSensitivity& ms : s.metrics) {
      const auto at = [&](int k) { return runs[static_cast<std::size_t>(k)] ? (*runs[static_cast<std::size_t>(k)])[ms.metric] : kNaN; };
      const double d1 = (at(2) - at(1)) / (2 * h);
      const double d2 = (at(3) - at(0)) / (4 * h);
      ms.at_h.push_back(d1);
      ms.at_2h.push_back(d2);
      const double scale = std::max(std::abs(d1), std::abs(d2));
      // NaN (a failed run, a metric undefined in one run) is flagged too.
      ms.flagged.push_back(!(std::abs(d1 - d2) <= kSequenceStepAgreement * scale));
    }
  }
  return s;
}

}  // namespace drogue::core::sweep
