#pragma once
/// @file
/// One-sided nonparametric tolerance bounds by order statistics (Wilks, "Determination of
/// sample sizes for setting tolerance limits", Ann. Math. Statist. 12(1), 1941; docs/
/// design-loads.md). Of n independent samples sorted x_(1) ≤ … ≤ x_(n), the r-th largest
/// x_(n+1−r) is at or above the p-quantile Q_p exactly when at least r samples are, so
///   P(x_(n+1−r) ≥ Q_p) = P(Bin(n, 1 − p) ≥ r),
/// whatever the distribution (continuous). The bound at confidence γ is the r-th largest with
/// r the largest order for which that probability is ≥ γ; the lower bound of Q_p likewise the
/// r-th smallest with Bin(n, p). No r ≥ 1 exists when 1 − p^n < γ: n is then too small.

#include <cstdint>

namespace drogue::core::sweep {

/// P(Bin(n, q) ≥ r) for 0 ≤ q ≤ 1, summed in log space from the top term down (the small
/// terms first, so the tail is not a difference of nearly equal numbers).
double BinomialUpperTail(std::int64_t n, double q, std::int64_t r);

/// The Wilks order: the largest r ≥ 1 with P(Bin(n, tail) ≥ r) ≥ γ, tail = 1 − p for the
/// upper bound of Q_p (p for the lower); 0 when there is none (n too small).
std::int64_t WilksOrder(std::int64_t n, double tail, double gamma);

/// The smallest n with WilksOrder(n, tail, γ) ≥ 1: ⌈ln(1 − γ) / ln(1 − tail)⌉.
std::int64_t WilksSamplesNeeded(double tail, double gamma);

}  // namespace drogue::core::sweep
