#pragma once
/// @file
/// The apparent mass of a sequence canopy as it inflates (issue 22 item 3; docs/inflation.md,
/// "Apparent mass"): the air the canopy carries moves with it, so the momentum of canopy +
/// air is m·v + m_a·(v − w), and Newton's law for the canopy node reads
///   d/dt[m·v + m_a·u] = F,  u = v − w(Z)  ⇒  (m + m_a)·v̇ = F − ṁ_a·u + m_a·ẇ,
/// F every load but the air's inertia (gravity, drag, links), ẇ = (dw/dZ)·Ż the wind's rate
/// along the path (0 in still air), the form of the pair's Kirchhoff node law in a wind
/// (core/multibody/kirchhoff_decelerator.h) with an isotropic M_a = m_a·E. The opening shock
/// of entraining air is the −ṁ_a·u term.
///
/// Volume: D_p = 0.638·D₀·√(CdS/CdS_full), the projected diameter of the canopy whose drag
/// area is CdS — the 1974 program's DSP = 0.638·DS, DS = √(4·SP/π) (NASA-CR-120261, SUBR
/// lines 2170–2180) with the drag area in place of SP (CdS ∝ projected area at constant CD);
/// V = (π/6)·D_p³, the sphere of that diameter, the reference volume k_a is given against;
///   m_a = k_a·ρ·V = k_a·ρ·V_full·(CdS/CdS_full)^(3/2),  V_full = (π/6)·(0.638·D₀)³,
///   ṁ_a = k_a·V_full·[ρ·(3/2)·(CdS/CdS_full)^(1/2)·(dCdS/dt)/CdS_full + ρ̇·(CdS/CdS_full)^(3/2)],
/// the ρ̇ term only with CanopyInflation::apparent_mass_density_rate (1974: constant density).
///
/// Isotropic for a point canopy: a point canopy has no axis but its air-relative velocity,
/// and an axial apparent mass m_a·ûûᵀ along û = u/|u| has momentum m_a·u and rate
/// ṁ_a·u + m_a·u̇ (ė ⊥ ê), the same law. A rigid canopy takes the same M_a = m_a·E: in
/// Kirchhoff's equations an isotropic M_a adds no moment (v × M_a·v = 0), so its rotation is
/// the rigid body's and its c.g. moves by the law above; an axial/lateral split, the coupling
/// block and apparent inertias need the 1974 decelerator law (issue 21 item 4).

#include <cmath>

#include <Eigen/Core>

#include "core/models/added_mass.h"
#include "core/models/atmosphere.h"
#include "core/models/environment.h"
#include "core/models/scalar_part.h"
#include "core/models/units.h"
#include "core/multibody/multibody_model.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::multibody {

/// [m³] V_full = (π/6)·(0.638·D₀)³: the volume of the full-open canopy's projected sphere.
inline double CanopyFullVolume(const CanopyInflation& canopy) {
  const double d_p = models::added_mass_constants::kProjectedDiameterRatio * canopy.diameter_m;
  return models::units::kPi / 6.0 * d_p * d_p * d_p;
}

/// The apparent mass and its rate at one instant.
template <typename T>
struct CanopyAirMass {
  T mass{0.0};  ///< [kg] m_a
  T rate{0.0};  ///< [kg/s] ṁ_a
};

/// m_a and ṁ_a of canopy `aero` (has_apparent_mass) at time t [s] in air of density rho
/// [kg/m³] changing at rho_rate [kg/m³/s] (read with apparent_mass_density_rate only).
template <typename T>
CanopyAirMass<T> CalcCanopyAirMass(const NodeAero& aero, double t, const T& rho,
                                   const T& rho_rate) {
  using std::sqrt;
  const CanopyInflation& c = aero.canopy;
  if (c.law_1974 && c.law_1974->mass_model) {
    // The 1974 MPAL and DMD of the reference area SP = CdS/CCAP0 (SUBR; core/models/
    // added_mass.h), DMD at constant density, MPAL·ρ̇/ρ with the density's rate.
    const Canopy1974& l = *c.law_1974;
    const models::DeceleratorMassProperties<T> p = models::CalcDeceleratorMassProperties(
        *l.mass_model, T(aero.drag_area.At(t) / l.drag_coefficient),
        T(aero.drag_area.Rate(t) / l.drag_coefficient), rho, T(0.0));
    CanopyAirMass<T> a;
    a.mass = p.mpal;
    a.rate = p.dmd;
    if (c.apparent_mass_density_rate) a.rate += p.mpal * rho_rate / rho;
    return a;
  }
  const double full = c.stages.back().drag_area_m2;  // > 0 (ValidateModel)
  const double s = aero.drag_area.At(t) / full;
  const double root = s > 0.0 ? std::sqrt(s) : 0.0;
  const double k_v = c.apparent_mass_coefficient * CanopyFullVolume(c);
  CanopyAirMass<T> a;
  a.mass = k_v * s * root * rho;
  a.rate = k_v * 1.5 * root * aero.drag_area.Rate(t) / full * rho;
  if (c.apparent_mass_density_rate) a.rate += k_v * s * root * rho_rate;
  return a;
}

/// [m/s²] The inertial c.g. acceleration of a canopy node with apparent mass:
/// (F − ṁ_a·u + m_a·ẇ)/(m + m_a), F_I the resultant of every other load (inertial axes),
/// `body` the node's kinematics; `rho_cg`: the air density at its c.g. when the caller has it
/// (AddNodeAero's), nullptr: taken here.
template <typename T>
models::Vector3<T> CalcCanopyAcceleration(const Node& node, const models::Environment& environment, double t,
                                  const models::RigidBodyKinematics<T>& body, const models::Vector3<T>& F_I,
                                  const T* rho_cg = nullptr) {
  const T z = body.p_IBcm_I.z();
  const T climb = body.v_IBcm_I.z();
  const T rho = rho_cg != nullptr ? *rho_cg : environment.Atmosphere(z).density;
  const T rho_rate = node.aero.canopy.apparent_mass_density_rate
                         ? T(models::CalcDensityRate1962(z, climb))
                         : T(0.0);
  const CanopyAirMass<T> a = CalcCanopyAirMass(node.aero, t, rho, rho_rate);
  const models::Vector3<T> u = environment.AirRelative(body.v_IBcm_I, z);
  models::Vector3<T> rhs = F_I - a.rate * u;
  if (environment.has_wind()) rhs += a.mass * environment.WindRate(z, climb);
  return rhs / (node.mass_kg + a.mass);
}

}  // namespace drogue::core::multibody
