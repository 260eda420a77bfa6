// The decelerator's growing apparent mass against the closed form each mass-rate model
// implies, run through the whole quaternion path (RunQuaternion: CaseLoads, CaseApparentMass,
// core/models/added_mass.h's DMD and QMAXPB, the Kirchhoff equations of
// core/multibody/multibody_system.h).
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
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/atmosphere.h"
#include "core/models/units.h"
#include "core/quaternion/quaternion_simulation.h"

using drogue::core::models::AddedMassTerms;
using drogue::core::models::ApparentMassRates;
using drogue::core::models::CalcAtmosphere1962;
using drogue::core::models::CalcGravity;
using drogue::core::models::Case;
using drogue::core::models::InflationData;
using drogue::core::models::InitialState;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::output::OutputRow;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::models::RunControl;
using drogue::core::quaternion::RunQuaternion;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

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

MomentumHistory Run(ApparentMassRates rates, const AddedMassTerms& terms = {}) {
  QuaternionOptions o;
  o.mass_rates = rates;
  o.added_mass_terms = terms;
  const Case k = FallingDecelerator();
  const QuaternionModel m = MakeQuaternionModel(k, o);
  std::vector<OutputRow> rows;
  const quaternion::RunSummary s =
      RunQuaternion(m, o, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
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

/// The closed form's relative error with DMD the whole dMPAL/dt (AddedMassTerms::
/// density_rate): what remains is gravity, taken (as the density) at O and so varying over
/// the forebody's altitude band: |MP·T·Δg|/P with Δg = g(Z0) − g(Z0 + g·T²/8), ×2 margin,
/// plus the RK4 error (~1e-12 at 1 ms on this 0.1 s-smooth run).
double GravityDriftBound(double mp, double p) {
  const double g = CalcGravity(kAltitude);
  const double band = g * kDuration * kDuration / 8.0;
  const double dg = std::abs(g - CalcGravity(kAltitude + band));
  return 2.0 * mp * kDuration * dg / p + 1e-11;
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

/// With the density's rate in DMD the momentum closes to the integration error: DMD is then
/// dMPAL/dt of the density the run uses (at O), to the gravity drift at O. The listing's DMD
/// misses it by ~1e-5, which this tolerance sees.
void ExpectClosedFormWithDensityRate(ApparentMassRates rates) {
  AddedMassTerms terms;
  terms.density_rate = true;
  const Case k = FallingDecelerator();
  const double mp = MakeQuaternionModel(k, {}).mass_model.real_mass;
  const double g = CalcGravity(kAltitude);
  const MomentumHistory h = Run(rates, terms);
  const double expected = h.p0 + mp * g * h.t_end;
  const double tolerance = GravityDriftBound(mp, expected);
  std::printf("with the density rate: %.2e relative (bound %.1e)\n",
              std::abs(h.p_end - expected) / expected, tolerance);
  EXPECT_NEAR(h.p_end, expected, tolerance * expected);
  const MomentumHistory listing = Run(rates);
  const double expected_listing = listing.p0 + mp * g * listing.t_end;
  EXPECT_GT(std::abs(listing.p_end - expected_listing), 10.0 * tolerance * expected)
      << "the listing's DMD (constant density) must miss the tight closed form";
}

TEST(MassFluxClosedForm, ListingMassFluxWithDensityRateClosesTheDensityGap) {
  ExpectClosedFormWithDensityRate(ApparentMassRates::kLegacyMassFlux);
}

TEST(MassFluxClosedForm, KirchhoffWithDensityRateClosesTheDensityGap) {
  ExpectClosedFormWithDensityRate(ApparentMassRates::kKirchhoff);
}

/// Along a run whose forebody dives at 300 m/s (ρ̇/ρ ~ 3 %/s at O), the row's DMD with the
/// density rate equals the central difference of the rows' MPAL, to that difference's error
/// (Richardson: |FD_2h − FD_h|·2/3, plus rounding 4·ε·MPAL/h); the listing's DMD misses it.
double WorstDmdMismatch(const AddedMassTerms& terms, double* worst_bound) {
  Case k = FallingDecelerator();
  k.control.dtp = 1;  // a row per 1 ms step
  k.initial.v = 300.0;
  k.initial.gam = -0.5 * units::kPi;  // diving: the density at O rises
  QuaternionOptions o;
  o.added_mass_terms = terms;
  const QuaternionModel m = MakeQuaternionModel(k, o);
  std::vector<OutputRow> rows;
  RunQuaternion(m, o, [&](const OutputRow& r) { rows.push_back(r); });
  double worst = 0;
  *worst_bound = 0;
  const double h = kStep;
  for (std::size_t i = 100; i + 100 < rows.size(); i += 50) {  // inside the table segment
    const double fd_h = (rows[i + 1][c::MPAL] - rows[i - 1][c::MPAL]) / (2 * h);
    const double fd_2h = (rows[i + 2][c::MPAL] - rows[i - 2][c::MPAL]) / (4 * h);
    const double bound = std::abs(fd_2h - fd_h) * 2.0 / 3.0 +
                         4.0 * std::numeric_limits<double>::epsilon() * rows[i][c::MPAL] / h;
    const double mismatch = std::abs(rows[i][c::DMD] - fd_h);
    if (mismatch / bound > worst) {
      worst = mismatch / bound;
      *worst_bound = bound / std::abs(fd_h);
    }
  }
  return worst;
}

TEST(MassFluxClosedForm, DensityRateDmdIsTheRateOfMpalAlongARun) {
  AddedMassTerms terms;
  terms.density_rate = true;
  double bound = 0;
  EXPECT_LT(WorstDmdMismatch(terms, &bound), 1.0) << "relative bound " << bound;
  EXPECT_GT(WorstDmdMismatch(AddedMassTerms{}, &bound), 10.0)
      << "the listing's DMD must miss dMPAL/dt by more than the difference's error";
}

}  // namespace
}  // namespace drogue::core
