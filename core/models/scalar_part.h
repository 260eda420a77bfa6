#pragma once
/// @file
/// The one helper through which value-dependent branches (table segment, clamping, a zero
/// velocity guard, an atmosphere layer) read a scalar: the identity for double, the value
/// part `.a` for ceres::Jet (recursively, so nested Jets work).

namespace drogue::core::models {

/// The value part of a scalar; never use it to compute a returned quantity.
inline double ScalarPart(double x) { return x; }
template <typename J>
auto ScalarPart(const J& x) -> decltype(ScalarPart(x.a)) {
  return ScalarPart(x.a);
}

}  // namespace drogue::core::models
