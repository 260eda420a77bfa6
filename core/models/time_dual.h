#pragma once
/// @file
/// A value and its time rate, x + ẋ·ε with ε² = 0: forward-mode differentiation along one
/// direction, over any scalar T (double or ceres::Jet). Evaluating a templated model with
/// its inputs as TimeDual{value, rate} gives the model's exact time rate by the chain rule,
/// d/dt f(u(t)) = f'(u)·u̇, from the model's one copy of the formulas. ceres::Jet<Jet> cannot
/// serve here (a nested Jet has no constructor from double, which the models use for their
/// constants), and the rates are needed for T = Jet as well (Jacobians of the rates).
///
/// Supported: what core/models/added_mass.h and core/models/atmosphere.h use: + − × ÷ with
/// TimeDual or double, unary minus, sqrt, pow(·, double), exp. ScalarPart reads `.a`.

#include <cmath>

#include "core/models/scalar_part.h"

namespace drogue::core::models {

/// x + ẋ·ε: `a` the value, `d` its time rate (units of a per second).
template <typename T>
struct TimeDual {
  T a{};  ///< value
  T d{};  ///< time rate
  TimeDual() = default;
  /// A constant (zero rate).
  explicit TimeDual(double value) : a(value), d(0.0) {}
  TimeDual(const T& value, const T& rate) : a(value), d(rate) {}
};

/// The value part (for the models' branches), recursively through a Jet inside.
template <typename T>
double ScalarPart(const TimeDual<T>& x) {
  return ScalarPart(x.a);
}

template <typename T>
TimeDual<T> operator+(const TimeDual<T>& x, const TimeDual<T>& y) {
  return {x.a + y.a, x.d + y.d};
}
template <typename T>
TimeDual<T> operator+(const TimeDual<T>& x, double s) {
  return {x.a + s, x.d};
}
template <typename T>
TimeDual<T> operator+(double s, const TimeDual<T>& x) {
  return {s + x.a, x.d};
}
template <typename T>
TimeDual<T> operator-(const TimeDual<T>& x) {
  return {-x.a, -x.d};
}
template <typename T>
TimeDual<T> operator-(const TimeDual<T>& x, const TimeDual<T>& y) {
  return {x.a - y.a, x.d - y.d};
}
template <typename T>
TimeDual<T> operator-(const TimeDual<T>& x, double s) {
  return {x.a - s, x.d};
}
template <typename T>
TimeDual<T> operator-(double s, const TimeDual<T>& x) {
  return {s - x.a, -x.d};
}
template <typename T>
TimeDual<T> operator*(const TimeDual<T>& x, const TimeDual<T>& y) {
  return {x.a * y.a, x.d * y.a + x.a * y.d};
}
template <typename T>
TimeDual<T> operator*(const TimeDual<T>& x, double s) {
  return {x.a * s, x.d * s};
}
template <typename T>
TimeDual<T> operator*(double s, const TimeDual<T>& x) {
  return {s * x.a, s * x.d};
}
template <typename T>
TimeDual<T> operator/(const TimeDual<T>& x, const TimeDual<T>& y) {
  const T q = x.a / y.a;
  return {q, (x.d - q * y.d) / y.a};
}
template <typename T>
TimeDual<T> operator/(const TimeDual<T>& x, double s) {
  return {x.a / s, x.d / s};
}
template <typename T>
TimeDual<T> operator/(double s, const TimeDual<T>& x) {
  const T q = s / x.a;
  return {q, -q * x.d / x.a};
}

/// √x; its rate ẋ/(2√x) is unbounded at x = 0: callers guard that point (as the models do).
template <typename T>
TimeDual<T> sqrt(const TimeDual<T>& x) {
  using std::sqrt;
  const T r = sqrt(x.a);
  return {r, x.d / (2.0 * r)};
}

/// x^p for a constant exponent p, x > 0.
template <typename T>
TimeDual<T> pow(const TimeDual<T>& x, double p) {
  using std::pow;
  const T y = pow(x.a, p);
  return {y, p * y * x.d / x.a};
}

template <typename T>
TimeDual<T> exp(const TimeDual<T>& x) {
  using std::exp;
  const T y = exp(x.a);
  return {y, y * x.d};
}

}  // namespace drogue::core::models
