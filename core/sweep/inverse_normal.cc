#include "core/sweep/inverse_normal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drogue::core::sweep {
namespace {

/// Horner evaluation of c[0] + c[1] x + … + c[7] x⁷.
double Poly7(const double (&c)[8], double x) {
  double v = c[7];
  for (int i = 6; i >= 0; --i) v = v * x + c[i];
  return v;
}

// AS 241 coefficients (Wichura 1988), lowest degree first.
constexpr double kCentralA[8] = {3.387132872796366608,   133.14166789178437745,
                                 1971.5909503065514427,  13731.693765509461125,
                                 45921.953931549871457,  67265.770927008700853,
                                 33430.575583588128105,  2509.0809287301226727};
constexpr double kCentralB[8] = {1.0,                    42.313330701600911252,
                                 687.1870074920579083,   5394.1960214247511077,
                                 21213.794301586595867,  39307.89580009271061,
                                 28729.085735721942674,  5226.495278852854561};
constexpr double kNearC[8] = {1.42343711074968357734,  4.6303378461565452959,
                              5.7694972214606914055,   3.64784832476320460504,
                              1.27045825245236838258,  0.24178072517745061177,
                              0.0227238449892691845833, 7.7454501427834140764e-4};
constexpr double kNearD[8] = {1.0,                     2.05319162663775882187,
                              1.6763848301838038494,   0.68976733498510000455,
                              0.14810397642748007459,  0.0151986665636164571966,
                              5.475938084995344946e-4, 1.05075007164441684324e-9};
constexpr double kFarE[8] = {6.6579046435011037772,   5.4637849111641143699,
                             1.7848265399172913358,   0.29656057182850489123,
                             0.026532189526576123093, 0.0012426609473880784386,
                             2.71155556874348757815e-5, 2.01033439929228813265e-7};
constexpr double kFarF[8] = {1.0,                      0.59983220655588793769,
                             0.13692988092273580531,   0.0148753612908506148525,
                             7.868691311456132591e-4,  1.8463183175100546818e-5,
                             1.4215117583164458887e-7, 2.04426310338993978564e-15};
constexpr double kSplitCentral = 0.425;     // |q| ≤ 0.425: central region
constexpr double kCentralConst = 0.180625;  // 0.425²
constexpr double kSplitTail = 5.0;          // r ≤ 5: near tail
constexpr double kNearConst = 1.6;
constexpr double kFarConst = 5.0;

}  // namespace

double InverseNormalCdf(double p) {
  if (!(p > 0 && p < 1)) {
    if (p == 0) return -std::numeric_limits<double>::infinity();
    if (p == 1) return std::numeric_limits<double>::infinity();
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double q = p - 0.5;
  if (std::abs(q) <= kSplitCentral) {
    const double r = kCentralConst - q * q;
    return q * Poly7(kCentralA, r) / Poly7(kCentralB, r);
  }
  double r = std::sqrt(-std::log(q < 0 ? p : 1 - p));
  double z = 0;
  if (r <= kSplitTail) {
    r -= kNearConst;
    z = Poly7(kNearC, r) / Poly7(kNearD, r);
  } else {
    r -= kFarConst;
    z = Poly7(kFarE, r) / Poly7(kFarF, r);
  }
  return q < 0 ? -z : z;
}

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

namespace {

/// Below it LogNormalCdf takes the asymptotic series (see the header).
constexpr double kLogCdfSeriesBelow = -30.0;
/// ln √(2π).
constexpr double kLogSqrtTwoPi = 0.91893853320467274178;

}  // namespace

double LogNormalCdf(double x) {
  if (x > kLogCdfSeriesBelow) return std::log(NormalCdf(x));
  // 1 − 1/x² + 3/x⁴ − 15/x⁶ + 105/x⁸ − 945/x¹⁰ + 10395/x¹²: the terms' coefficients are
  // (2k − 1)!!; at x = −30 the first omitted one, 135135/x¹⁴, is 3e-16.
  const double w = 1.0 / (x * x);
  const double series =
      1 + w * (-1 + w * (3 + w * (-15 + w * (105 + w * (-945 + w * 10395)))));
  return -0.5 * x * x - std::log(-x) - kLogSqrtTwoPi + std::log(series);
}

double InverseLogNormalCdf(double log_p) {
  if (!(log_p < 0)) return log_p == 0 ? std::numeric_limits<double>::infinity()
                                       : std::numeric_limits<double>::quiet_NaN();
  const double two_l = -2 * log_p;
  double z = -std::sqrt(std::max(two_l - std::log(two_l) - 2 * kLogSqrtTwoPi, 1.0));
  // Newton on f(z) = ln Φ(z) − log_p, f'(z) = φ(z)/Φ(z) = exp(ln φ(z) − ln Φ(z)). From the
  // guess (relative error below 1e-2 for log_p ≤ ln Φ(−5)) it converges quadratically: a
  // fixed number of steps keeps the result a pure function of log_p.
  constexpr int kNewtonSteps = 8;
  for (int k = 0; k < kNewtonSteps; ++k) {
    const double lz = LogNormalCdf(z);
    const double slope = std::exp(-0.5 * z * z - kLogSqrtTwoPi - lz);
    z -= (lz - log_p) / slope;
  }
  return z;
}

}  // namespace drogue::core::sweep
