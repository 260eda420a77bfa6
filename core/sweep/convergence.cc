#include "core/sweep/convergence.h"

namespace drogue::core::sweep {

std::vector<std::size_t> ConvergenceCounts(std::size_t samples) {
  std::vector<std::size_t> out;
  for (std::size_t decade = 10; decade < samples; decade *= 10) {
    for (const std::size_t m : {5u, 10u, 20u}) {
      const std::size_t n = decade * m;
      if (n < samples && (out.empty() || n > out.back())) out.push_back(n);
    }
  }
  out.push_back(samples);
  return out;
}

std::vector<ConvergenceRow> Convergence(const MetricSample& sample) {
  std::vector<ConvergenceRow> out;
  for (const std::size_t n : ConvergenceCounts(sample.values.size())) {
    MetricSample first{{sample.values.begin(), sample.values.begin() + static_cast<std::ptrdiff_t>(n)},
                       {},
                       sample.tail,
                       sample.bootstrap_key};
    if (!sample.censored.empty()) {
      first.censored.assign(sample.censored.begin(), sample.censored.begin() + static_cast<std::ptrdiff_t>(n));
    }
    out.push_back({n, Summarize(first)});
  }
  return out;
}

}  // namespace drogue::core::sweep
