#pragma once
/// @file
/// The benchmark pair (tests/benchmarks/tethered_pair_case.h) as a multibody::Model: the
/// booster and the chute as rigid bodies, the tether as one kLinear link.

#include <vector>

#include "core/multibody/multibody_model.h"
#include "core/quaternion/tethered_system.h"
#include "tests/benchmarks/tethered_pair_case.h"

namespace drogue::core::multibody::test {

/// The pair of `p` with tether `law`; the decelerator divides by its principal moments as
/// TetheredSystem's plain decelerator does, or (general) moves as a general rigid body.
inline Model PairModel(const TetheredSystemParameters& p, const LinearTetherLaw& law) {
  Model m;
  Node booster;
  booster.name = "booster";
  booster.mass_kg = p.forebody.mass;
  booster.I_Bcm_B = p.forebody.I_Bcm_B;
  Node chute;
  chute.name = "chute";
  chute.mass_kg = p.decelerator.mass;
  Eigen::Vector3d p_PoPc_P(p.decelerator.confluence_distance, 0.0, 0.0);
  if (p.decelerator.general) {
    chute.I_Bcm_B = p.decelerator.general->I_Po_P;
    p_PoPc_P = p.decelerator.general->p_PoPc_P;
  } else {
    chute.I_Bcm_B = Eigen::Vector3d(p.decelerator.axial_inertia, p.decelerator.transverse_inertia,
                                    p.decelerator.transverse_inertia)
                        .asDiagonal();
    chute.principal_axes_division = true;
  }
  m.nodes = {booster, chute};
  Link tether;
  tether.name = "tether";
  tether.a = LinkEnd{0, p.p_BoBt_B - p.forebody.p_BoBcm_B};
  tether.b = LinkEnd{1, p_PoPc_P};
  tether.law.form = LinkLaw::Form::kLinear;
  tether.law.stiffness_N_per_m = law.stiffness;
  tether.law.damping_Ns_per_m = law.damping;
  tether.law.rest_length_m = law.rest_length;
  m.links = {tether};
  // The pair's g_I = (0, 0, −g).
  m.gravity.law = GravityData::Law::kConstant;
  m.gravity.g = -p.g_I.z();
  return m;
}

}  // namespace drogue::core::multibody::test
