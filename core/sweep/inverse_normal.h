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

/// ln Φ(x), finite for every finite x: ln ½erfc(−x/√2) down to x = −30 (Φ ≈ 5e-198), below
/// it the asymptotic series ln Φ(x) = −x²/2 − ln(−x√(2π)) + ln(1 − 1/x² + 3/x⁴ − …)
/// (Abramowitz & Stegun 26.2.12) to the x⁻¹² term, whose relative error there is under 1e-14;
/// Φ itself underflows below x ≈ −38.
double LogNormalCdf(double x);

/// The z with ln Φ(z) = log_p (log_p < 0): Newton's method on LogNormalCdf from the
/// asymptotic guess z₀ = −√(−2 log_p − ln(−2 log_p) − ln 2π), so quantiles far below the
/// doubles' range of probabilities (a truncated normal 40σ out) are exact to rounding.
/// Meant for log_p ≤ ln Φ(−5); uses only +, −, ×, ÷, sqrt, exp, log and erfc.
double InverseLogNormalCdf(double log_p);

}  // namespace drogue::core::sweep
