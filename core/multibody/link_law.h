#pragma once
/// @file
/// The tension and strain energy of a multibody::LinkLaw (core/multibody/multibody_model.h),
/// templated on the scalar (double, ceres::Jet). Table segments are chosen from scalar parts
/// and interpolated by the tether spring's own helpers (core/models/tether_spring.h).

#include <sstream>

#include "core/models/error.h"
#include "core/models/scalar_part.h"
#include "core/models/tether_spring.h"
#include "core/multibody/multibody_model.h"

namespace drogue::core::multibody {

/// [N] The law's load at length L > L0 and rate L̇, before the tension-only clamp (it may be
/// ≤ 0 when the damper outruns the spring; the caller clamps). kLinear: k·(L − L0) + c·L̇ in
/// LinearTetherLaw's operation order; kTable: F((L − L0)/L0) + c·L̇.
template <typename T>
T CalcLinkTension(const LinkLaw& law, const T& length, const T& length_rate) {
  if (law.form == LinkLaw::Form::kLinear) {
    return law.stiffness_N_per_m * (length - law.rest_length_m) +
           law.damping_Ns_per_m * length_rate;
  }
  const T strain = (length - law.rest_length_m) / law.rest_length_m;
  // FindSegment clamps to the last segment: past the last point F goes on with its slope
  // (CheckLinkStrain refuses that unless the law extrapolates).
  return models::tether_internal::Interpolate(law.strain, law.load_N, strain) +
         law.damping_Ns_per_m * length_rate;
}

/// Throws RunError when a kTable law that does not extrapolate is strained past its table's
/// last point: the link's name, the strain and that point (issue 22, item 6). The integrator
/// refuses such a trial step and retries a shorter one, so the run stops only when the
/// solution itself reaches the end of the table.
template <typename T>
void CheckLinkStrain(const Link& link, const T& length) {
  const LinkLaw& law = link.law;
  if (law.form != LinkLaw::Form::kTable || law.extrapolate) return;
  const double strain = (models::ScalarPart(length) - law.rest_length_m) / law.rest_length_m;
  if (!(strain > law.strain.back())) return;
  std::ostringstream s;
  s.precision(6);
  s << "link " << link.name << ": strain " << strain
    << " is past the last point of its load-strain table (strain " << law.strain.back()
    << ", load " << law.load_N.back() << " N; " << law.strain.size()
    << " points); extend the table or give the link extrapolate = true";
  throw models::RunError(s.str());
}

/// [J] The spring's strain energy at length L: ∫ F dL from L0, i.e. ½k(L − L0)² (kLinear) or
/// L0·∫₀^ε F(e) de (kTable, exact for the piecewise-linear F); 0 for L ≤ L0. The damper
/// stores none.
template <typename T>
T CalcLinkStrainEnergy(const LinkLaw& law, const T& length) {
  if (!(models::ScalarPart(length) > law.rest_length_m)) return T(0.0);
  const T stretch = length - law.rest_length_m;
  if (law.form == LinkLaw::Form::kLinear) {
    return 0.5 * law.stiffness_N_per_m * stretch * stretch;
  }
  const T strain = stretch / law.rest_length_m;
  const std::size_t i = models::tether_internal::FindSegment(law.strain, strain);
  double full = 0.0;  // [N] ∫ F de over the whole segments before i (trapezoids: F is linear)
  for (std::size_t j = 1; j < i; ++j) {
    full += 0.5 * (law.load_N[j - 1] + law.load_N[j]) * (law.strain[j] - law.strain[j - 1]);
  }
  const T f = models::tether_internal::OnSegment(law.strain, law.load_N, strain, i);
  const T partial = 0.5 * (law.load_N[i - 1] + f) * (strain - law.strain[i - 1]);
  return law.rest_length_m * (full + partial);
}

}  // namespace drogue::core::multibody
