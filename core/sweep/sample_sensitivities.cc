#include "core/sweep/sample_sensitivities.h"

#include <cmath>
#include <limits>

#include "core/models/error.h"
#include "core/sweep/sample_pool.h"
#include "core/sweep/sensitivity.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The standard deviation (n − 1) of parameter p's values over the design.
double SigmaOf(const SampleDesign& design, std::size_t p) {
  if (design.samples < 2) return kNaN;
  double mean = 0;
  for (std::int64_t i = 0; i < design.samples; ++i) mean += design.value(i, p);
  mean /= static_cast<double>(design.samples);
  double ss = 0;
  for (std::int64_t i = 0; i < design.samples; ++i) {
    const double d = design.value(i, p) - mean;
    ss += d * d;
  }
  return std::sqrt(ss / static_cast<double>(design.samples - 1));
}

}  // namespace

SampleSensitivities CalcSampleSensitivities(const io::SweepSpec& spec, const PreparedSweep& prepared,
                                            const std::vector<SampleResult>& results, int threads) {
  SampleSensitivities s;
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    if (!IsJetKey(spec.parameters[p].key)) continue;
    s.keys.push_back(spec.parameters[p].key);
    s.parameter.push_back(p);
    s.sigma.push_back(SigmaOf(prepared.design, p));
  }
  if (s.keys.empty()) {
    throw InputError("--sensitivities all-samples: no dispersed parameter has an exact derivative "
                     "(every one is central only)");
  }
  const std::size_t nk = s.keys.size();
  s.samples = static_cast<std::int64_t>(results.size());
  s.exact.assign(static_cast<std::size_t>(s.samples) * kNumMetrics * nk, kNaN);
  std::vector<char> jet_failed(results.size(), 0);
  RunOnPool(
      s.samples, threads,
      [&](std::int64_t i) {
        const SampleResult& r = results[static_cast<std::size_t>(i)];
        if (!r.ok || !r.quaternion) return;
        try {
          const Case c = SampleCase(prepared.base, prepared.targets, prepared.design, i);
          const std::vector<MetricSensitivity> m = CalcExactSensitivities(c, s.keys);
          for (std::size_t k = 0; k < kNumMetrics; ++k) {
            for (std::size_t q = 0; q < nk; ++q) {
              s.exact[(static_cast<std::size_t>(i) * kNumMetrics + k) * nk + q] = m[k].exact[q];
            }
          }
        } catch (const std::runtime_error&) {  // a Jet run failing where the plain one did not
          jet_failed[static_cast<std::size_t>(i)] = 1;
        }
      },
      {});
  for (char f : jet_failed) s.jet_failures += f;
  // The importance, summed in sample order (the same digits for any thread count).
  s.used.assign(kNumMetrics, 0);
  s.importance.assign(kNumMetrics * nk, kNaN);
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    std::vector<double> sum(nk, 0.0);
    std::int64_t n = 0;
    for (std::int64_t i = 0; i < s.samples; ++i) {
      bool all = true;
      for (std::size_t q = 0; q < nk; ++q) all = all && std::isfinite(s.at(i, k, q));
      if (!all) continue;
      ++n;
      for (std::size_t q = 0; q < nk; ++q) sum[q] += std::abs(s.at(i, k, q)) * s.sigma[q];
    }
    double total = 0;
    for (double v : sum) total += v;
    if (n == 0 || !(total > 0) || !std::isfinite(total)) continue;
    s.used[k] = n;
    for (std::size_t q = 0; q < nk; ++q) s.importance[k * nk + q] = sum[q] / total;
  }
  return s;
}

}  // namespace drogue::core::sweep
