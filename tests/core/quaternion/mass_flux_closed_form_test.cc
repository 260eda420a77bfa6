// The decelerator's growing apparent mass against the closed form each mass-rate model
// implies, run through the whole quaternion path (RunQuaternion: CaseLoads, CaseApparentMass,
// core/models/added_mass.h's DMD and QMAXPB, the Kirchhoff equations of
// core/quaternion/tethered_system.h).
//
// The case: the sample's decelerator with no aerodynamic tables and a slack tether, its axis
// X_pb pointing straight down and falling along it at XPBD = v, its drag area growing by a
// table (OPSP = 0). Gravity acts along X_pb on the real mass MP only. The momentum along the
// axis, P = (MP + MPAL)·v, then obeys
//
//   1974 mass flux (ApparentMassRates::kLegacyMassFlux): MPAL frozen in the equations, the
//     load QMAXPB = DMD·XPBDR with XPBDR = v while the area grows:
//       (MP + MPAL) v̇ = MP g − DMD v;
//   Kirchhoff (kKirchhoff): d/dt((MP + MPAL) v) = MP g − (Ṁ − DMD) v with Ṁ_axial = DMD;
//
// and with DMD = dMPAL/dt (the listing's DMD, at constant density) both reduce to
//       P(t) = P(0) + MP g t,
// however SP(t) grows. A wrong sign of QMAXPB or of −Ṁv, or a wrong factor of DMD, breaks it
// by O(ΔMPAL·v/P) — here O(1). The density the listing uses is the forebody's (DENS(Z) at O):
// the forebody is thrown up at g·T/2, so its altitude returns to Z0 at T and stays within
// g·T²/8 of it; DMD does not see that density change, and the tolerance is its bound.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/atmosphere.h"
#include "core/models/units.h"
#include "core/quaternion/quaternion_simulation.h"

namespace drogue::core {
namespace {

namespace c = col;

constexpr double kDuration = 0.6;        ///< [s] T
constexpr double kStep = 1e-3;           ///< [s] RK4 step: the run is smooth on 0.1 s
constexpr double kAltitude = 3000.0;     ///< [m] Z0 of O
constexpr double kFallSpeed = 100.0;     ///< [m/s] v(0), along X_pb
constexpr double kAreaStart = 0.75;      ///< [m²] SP(0) (≈ the sample's SPR0 = 8 ft²)
constexpr double kAreaEnd = 210.0;       ///< [m²] SP(T) (≈ the sample's SPR2 = 2290 ft²)
/// [m] tether LTO: far longer than the two bodies' approach (≈ 60 m) ever shortens it to.
constexpr double kSlackTether = 2000.0;

Case FallingDecelerator() {
  Case k = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  k.forebody_aero.reset();
  Case::Decelerator& d = *k.decelerator;
  d.aero.reset();
  d.tether.lto = kSlackTether;
  d.tether.dlto = -500.0;  // starts 500 m short of taut
  d.inflation = InflationData{};
  d.inflation.automatic = false;  // OPSP = 0: SP linear in t between the two nodes
  d.inflation.ttip[0] = 0.0;
  d.inflation.ttip[1] = kDuration;
  d.inflation.ssp[0] = kAreaStart;
  d.inflation.ssp[1] = kAreaEnd;
  RunControl& rc = k.control;
  rc.automatic_step = false;
  rc.dt1 = kStep;
  rc.dtp = 100;
  rc.t0 = 0.0;
  rc.ttt = kDuration;
  rc.hhh = 0.0;
  InitialState& ic = k.initial;
  ic = InitialState{};
  ic.p_IBo_I = {0.0, 0.0, kAltitude};
  ic.v = 0.5 * CalcGravity(kAltitude) * kDuration;  // up: O is back at Z0 at T
  ic.gam = 0.5 * units::kPi;
  ic.theta_p = -0.5 * units::kPi;  // X_pb down
  ic.vp = kFallSpeed;
  ic.gam_p = -0.5 * units::kPi;
  return k;
}

struct MomentumHistory {
  double p0 = 0, p_end = 0;  ///< [kg m/s] (MP + MPAL)·XPBD at 0 and T
  double mpal0 = 0, mpal_end = 0;  ///< [kg]
  double t_end = 0;          ///< [s]
};

MomentumHistory Run(ApparentMassRates rates) {
  QuaternionOptions o;
  o.mass_rates = rates;
  const Case k = FallingDecelerator();
  const QuaternionModel m = MakeQuaternionModel(k, o);
  std::vector<OutputRow> rows;
  const QuaternionRunSummary s =
      RunQuaternion(m, o, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, QuaternionEndReason::kTime) << s.error;
  EXPECT_GE(rows.size(), 2u);
  MomentumHistory h;
  if (rows.size() < 2) return h;
  const double mp = m.mass_model.real_mass;
  // XPBD = −ZPD: X_pb is −Z (to 6e-17) and the motion stays on it (no lateral force).
  h.p0 = (mp + rows.front()[c::MPAL]) * -rows.front()[c::ZPD];
  h.p_end = (mp + rows.back()[c::MPAL]) * -rows.back()[c::ZPD];
  h.mpal0 = rows.front()[c::MPAL];
  h.mpal_end = rows.back()[c::MPAL];
  h.t_end = rows.back()[c::T];
  EXPECT_LT(std::abs(rows.back()[c::TENS]), 1e-12) << "the tether stays slack";
  return h;
}

/// The relative momentum error the density drift can cause: ∫ MPAL·v·d(ln ρ) ≤ P·2·|Δ ln ρ|
/// over the forebody's altitude band [Z0, Z0 + g·T²/8] (up and back), with a factor 2 margin
/// for the RK4 error (~1e-12) and the bound's crudeness.
double DensityDriftBound() {
  const double g = CalcGravity(kAltitude);
  const double band = g * kDuration * kDuration / 8.0;
  const double rho0 = CalcAtmosphere1962(kAltitude).density;
  const double rho1 = CalcAtmosphere1962(kAltitude + band).density;
  return 2.0 * 2.0 * std::abs(std::log(rho1 / rho0));
}

void ExpectClosedForm(ApparentMassRates rates) {
  const MomentumHistory h = Run(rates);
  const Case k = FallingDecelerator();
  const double mp = MakeQuaternionModel(k, {}).mass_model.real_mass;
  const double g = CalcGravity(kAltitude);
  // Not trivial: the apparent mass grows by a large fraction of the body's, so the flux term
  // moves the momentum by far more than the tolerance.
  ASSERT_GT(h.mpal_end - h.mpal0, 0.5 * mp);
  ASSERT_NEAR(h.t_end, kDuration, 1e-9);
  const double expected = h.p0 + mp * g * h.t_end;
  std::printf("P(T) vs P(0) + MP g T: %.2e relative (bound %.1e); MPAL %.1f -> %.1f kg, MP %.1f kg\n",
              std::abs(h.p_end - expected) / expected, DensityDriftBound(), h.mpal0, h.mpal_end,
              mp);
  EXPECT_NEAR(h.p_end, expected, DensityDriftBound() * expected)
      << "P(0) = " << h.p0 << ", MP g T = " << mp * g * h.t_end
      << ", MPAL " << h.mpal0 << " → " << h.mpal_end << " kg";
  // The flux term matters: without it v̇ = MP g/M ≥ 0, so P(T) ≥ (MP + MPAL(T))·v(0), far
  // from the closed form.
  const double without_flux_at_least = (mp + h.mpal_end) * kFallSpeed;
  EXPECT_GT(without_flux_at_least - expected, 100.0 * DensityDriftBound() * expected);
}

TEST(MassFluxClosedForm, ListingMassFluxKeepsAxialMomentumPlusImpulse) {
  ExpectClosedForm(ApparentMassRates::kLegacyMassFlux);
}

TEST(MassFluxClosedForm, KirchhoffKeepsAxialMomentumPlusImpulse) {
  ExpectClosedForm(ApparentMassRates::kKirchhoff);
}

}  // namespace
}  // namespace drogue::core
