#pragma once
/// @file
/// The aerodynamic load of one multibody node by its NodeAero kind, in the air of the
/// model's Environment (atmosphere at the node's altitude, air-relative velocity v − w(Z)).
/// Templated on the scalar; the forebody tables go through CalcForebodyAeroLoadsInAir, the
/// same evaluation as the quaternion case loads.

#include <cmath>

#include <Eigen/Core>

#include "core/models/aero_loads.h"
#include "core/models/environment.h"
#include "core/models/scalar_part.h"
#include "core/multibody/multibody_model.h"
#include "core/multibody/node_kinematics.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::multibody {

/// [m/s] |u| guarded so that a Jet never takes the square root of 0.
template <typename T>
T GuardedNorm(const models::Vector3<T>& u) {
  using std::sqrt;
  const T u2 = u.squaredNorm();
  return models::ScalarPart(u2) > 0.0 ? T(sqrt(u2)) : T(0.0);
}

/// Adds node `node`'s aerodynamic load at time t [s] to `total` (node axes: body axes for a
/// rigid body — moment about its c.g. —, inertial for a point mass). `chord_I` is the unit
/// local riser direction of a kRiserCrossflow node (nullptr: none known, no cross-flow load).
/// Returns true when it took the air at the node's c.g., with its density in *rho_cg [kg/m³]
/// (a canopy's apparent mass reads it there: one atmosphere per node and evaluation).
template <typename T>
bool AddNodeAero(const Node& node, const models::Environment& environment, double t,
                 const NodeKinematics<T>& k, const models::Vector3<T>* chord_I,
                 models::ForceTorqueAboutCm<T>* total, T* rho_cg) {
  const NodeAero& aero = node.aero;
  switch (aero.kind) {
    case NodeAero::Kind::kNone:
      return false;
    case NodeAero::Kind::kDragArea: {
      // ½ρ|u|² CdS along −u, at the c.g.
      const T z = k.body.p_IBcm_I.z();
      const models::Vector3<T> u_I = environment.AirRelative(k.body.v_IBcm_I, z);
      const T rho = environment.Atmosphere(z).density;
      const T scale = 0.5 * rho * aero.drag_area.At(t) * GuardedNorm(u_I);
      total->f_B += k.ToNodeAxes(models::Vector3<T>(-scale * u_I));
      *rho_cg = rho;
      return true;
    }
    case NodeAero::Kind::kRiserCrossflow: {
      if (chord_I == nullptr) return false;
      // ½ρ (Cd d ℓ) |u_n| u_n against the velocity normal to the riser; no axial friction.
      const T z = k.body.p_IBcm_I.z();
      const models::Vector3<T> u_I = environment.AirRelative(k.body.v_IBcm_I, z);
      const models::Vector3<T> u_n = u_I - u_I.dot(*chord_I) * (*chord_I);
      const T rho = environment.Atmosphere(z).density;
      const T scale = 0.5 * rho * aero.crossflow_area_m2 * GuardedNorm(u_n);
      total->f_B += k.ToNodeAxes(models::Vector3<T>(-scale * u_n));
      *rho_cg = rho;
      return true;
    }
    case NodeAero::Kind::kForebodyTables: {
      // The tables' force acts at O, their moment about O is a couple; air taken at O.
      const ForebodyTablesAero& f = aero.forebody;
      const models::Vector3<T> v_IBo_I = k.PointVelocity(f.p_BcmBo_B);
      const T z = k.PointPosition(f.p_BcmBo_B).z();
      const models::Vector3<T> u_I = environment.AirRelative(v_IBo_I, z);
      const models::AtmosphereSample<T> atm = environment.Atmosphere(z);
      const models::ForebodyAeroLoads<T> loads = models::CalcForebodyAeroLoadsInAir<T>(
          f.params, *f.tables, k.R_BI, u_I, k.body.w_IB_B, atm.density, atm.speed_of_sound);
      total->AddForceAt(loads.f_Bo_B, models::Vector3<T>(f.p_BcmBo_B.template cast<T>()));
      total->tau_Bcm_B += loads.t_Bo_B;
      return false;  // the air at O, not at the c.g.
    }
    case NodeAero::Kind::kForebody1974:
    case NodeAero::Kind::kDecelerator1974:
      return false;  // the pair's CaseLoads, evaluated once for both (MultibodySystem::Evaluate)
  }
  return false;
}

/// [Pa] ½ρ|u|² at node's c.g. (u air-relative).
template <typename T>
T CalcNodeDynamicPressure(const models::Environment& environment, const NodeKinematics<T>& k) {
  const T z = k.body.p_IBcm_I.z();
  const models::Vector3<T> u_I = environment.AirRelative(k.body.v_IBcm_I, z);
  return 0.5 * environment.Atmosphere(z).density * u_I.squaredNorm();
}

}  // namespace drogue::core::multibody
