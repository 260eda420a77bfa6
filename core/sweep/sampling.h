#pragma once
/// @file
/// The inputs of every sample of a sweep, drawn reproducibly: sample i's value of parameter p
/// depends only on (seed, i, p) through the counter-based streams of random_stream.h, and
/// is mapped from a uniform u ∈ (0, 1) by the distribution's inverse CDF. Results are then
/// the same for any thread count; across machines they are the same wherever log, exp and
/// erfc (the only libm calls on the way) round alike — sqrt and arithmetic are IEEE-exact.
///
/// Latin hypercube (McKay, Beckman, Conover 1979): per parameter p, a permutation π_p of the
/// n strata drawn from the seed (Fisher–Yates on the kLatinPermutation stream of p), and
/// u = (π_p(i) + v_i,p) / n with v_i,p the sample's own uniform: each stratum [k/n, (k+1)/n)
/// of every parameter's probability is hit exactly once.

#include <cstdint>
#include <vector>

#include "core/io/sweep_spec.h"

namespace drogue::core::sweep {

/// The value of `d` at probability u ∈ (0, 1) (its quantile function). Truncated normals
/// invert the CDF between Φ(min) and Φ(max) (reflected when both bounds lie above the mean,
/// so the upper tail keeps its precision); choice picks the first value whose cumulative
/// weight exceeds u·Σw.
double Quantile(const io::Distribution& d, double u);

/// The uniform of sample `sample`, parameter `parameter` (open interval (0, 1)).
double SampleUniform(std::uint64_t seed, std::uint64_t sample, std::uint64_t parameter);

/// A permutation of 0 … n−1 for parameter `parameter`: the Latin hypercube strata.
std::vector<std::int64_t> LatinPermutation(std::uint64_t seed, std::uint64_t parameter,
                                           std::int64_t n);

/// The inputs of all samples: value(i, p) in the base case's units; NaN means "the base's
/// own value" (a one-at-a-time grid keeps the other parameters there).
struct SampleDesign {
  std::int64_t samples = 0;
  std::size_t parameters = 0;
  std::vector<double> values;  ///< row-major [sample][parameter]
  double value(std::int64_t i, std::size_t p) const {
    return values[static_cast<std::size_t>(i) * parameters + p];
  }
};

/// Draws (monte-carlo) or enumerates (grids) every sample's inputs.
SampleDesign DesignSamples(const io::SweepSpec& spec);

}  // namespace drogue::core::sweep
