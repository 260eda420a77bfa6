#pragma once
/// @file
/// The standard normal distribution's quantile function and CDF, written out so sweeps draw
/// the same normals on every machine. std::normal_distribution is not used: its algorithm
/// (Box–Muller, Marsaglia polar, ziggurat …) is left to each standard library, so libstdc++,
/// libc++ and MSVC draw different values from the same engine and seed.

namespace drogue::core::sweep {

/// Φ⁻¹(p) for p in (0, 1): Wichura's algorithm AS 241 (PPND16), "The percentage points of
/// the normal distribution", Applied Statistics 37(3), 477–484 (1988); relative error about
/// 1e-16. Rational approximations in three regions (|p − ½| ≤ 0.425; r = √(−ln min(p, 1−p))
/// ≤ 5; beyond). Uses only +, −, ×, ÷, sqrt and log.
double InverseNormalCdf(double p);

/// Φ(x) = ½ erfc(−x/√2).
double NormalCdf(double x);

}  // namespace drogue::core::sweep
