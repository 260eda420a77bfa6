#pragma once
/// @file
/// Decelerator mass properties as the drag area grows (NASA-CR-120261 SUBR lines 2170–2410
/// and main-program initialisation lines 2150–2220): the inflated diameter and suspension-line
/// cone, the longitudinal and lateral added air masses from two-point log–log fits, the rate
/// of the longitudinal added mass (DMD) and the mass-flux load QMAXPB = DMD·XPBDR, the
/// apparent masses MPL, MPS and the apparent moments of inertia IXPB, IYPB about the
/// decelerator c.g.
///
/// All geometric and mass relations are dimensionally homogeneous, so they are evaluated in SI
/// (a power law fitted through two SI points is the same curve as through the same two points
/// in English units). Density enters only as the ratio RHO/RHO0; the caller supplies RHO (the
/// 1962 atmosphere lives in core/models/atmosphere.h). The reconstruction of the garbled IYPB line
/// and of the lost DMD line is in docs/legacy-reconstruction.md.

#include <cmath>

#include "core/models/scalar_part.h"
#include "core/models/units.h"

namespace drogue::core::models {

/// The listing's reference density RHO0 = 0.002378 slug/ft³ (metric branch: 1.22557 kg/m³),
/// the divisor of the added-mass density ratio RHO000 [kg/m³]. Not the 1962 sea-level value
/// 1.2250 kg/m³: the 1974 fits were made against this one.
inline constexpr double kListingReferenceDensity =
    0.002378 * (units::kNewtonPerPoundForce / units::kMetrePerFoot) /
    (units::kMetrePerFoot * units::kMetrePerFoot * units::kMetrePerFoot);

/// Immutable parameters of the decelerator's mass model (SI).
struct DeceleratorMassParams {
  bool added_mass = true;  ///< include added air mass (1974: OPAM = 1)
  double amax1 = 0;  ///< [kg] longitudinal added mass at the larger diameter (AMAX1)
  double amax2 = 0;  ///< [kg] longitudinal added mass at the smaller diameter (AMAX2)
  double dsx1 = 0;   ///< [m] larger diameter of the longitudinal fit (DSX1)
  double dsx2 = 0;   ///< [m] smaller diameter of the longitudinal fit (DSX2)
  double amay1 = 0;  ///< [kg] lateral added mass at the larger diameter (AMAY1)
  double amay2 = 0;  ///< [kg] lateral added mass at the smaller diameter (AMAY2)
  double dsy1 = 0;   ///< [m] larger diameter of the lateral fit (DSY1)
  double dsy2 = 0;   ///< [m] smaller diameter of the lateral fit (DSY2)
  double canopy_mass = 0;  ///< [kg] canopy mass (1974: WTCM = WTC/32.17)
  double line_mass = 0;    ///< [kg] suspension-line mass (1974: WTLM = WTL/32.17)
  double line_length = 0;  ///< [m] suspension line length (LS)
  double nominal_diameter = 0;  ///< [m] decelerator reference length (DP)
  double reference_density = kListingReferenceDensity;  ///< [kg/m³] (RHO0)
};

/// The model derived once from the parameters (main program lines 2150–2220): the fits'
/// exponents and coefficients and the fixed confluence-point distance. Build it with
/// MakeDeceleratorMassModel; it never changes during a run.
struct DeceleratorMassModel {
  DeceleratorMassParams params;
  double ax = 0;  ///< [-] longitudinal exponent (AX)
  double bx = 0;  ///< [kg/m^AX] longitudinal coefficient (BX; lost in the OCR)
  double ay = 0;  ///< [-] lateral exponent (AY)
  double by = 0;  ///< [kg/m^AY] lateral coefficient (BY)
  double real_mass = 0;  ///< [kg] canopy + lines (1974: MP = WTP/GO)
  /// [m] c.g. to confluence point along X_pb, for the fully open canopy (AP); the listing
  /// keeps it fixed during inflation.
  double confluence_distance = 0;
};

/// Validates (InputError naming the field and value) and derives the model. The fit needs
/// positive masses and diameters with DSX1 ≠ DSX2 and DSY1 ≠ DSY2 (only when added_mass);
/// masses and lengths must be positive and LS > 0.319·DP (the open canopy's skirt radius).
DeceleratorMassModel MakeDeceleratorMassModel(const DeceleratorMassParams& params);

/// Full-open suspension-line cone length along the axis, LSCLO = √(LS² − 0.10176·DP²) [m],
/// 0.10176 = (0.638/2)²: the skirt radius of the open canopy is 0.319·DP.
double FullOpenConeLength(const DeceleratorMassParams& params);

/// Confluence distance AP = (WTC·(0.1595·DP + LSCLO) + 0.5·LSCLO·WTL)/(WTC + WTL) [m]: the
/// canopy's c.m. lies 0.1595·DP (a quarter of the projected diameter) beyond the skirt plane,
/// the lines' c.m. halfway along the cone.
double ConfluenceDistance(const DeceleratorMassParams& params);

/// Decelerator mass properties at one instant (1974 names in brackets).
template <typename T>
struct DeceleratorMassProperties {
  T ds{};      ///< [m] diameter of a disc of area SP, √(4·SP/π) (DS)
  T dsp{};     ///< [m] projected (skirt) diameter, 0.638·DS (DSP)
  T lscl{};    ///< [m] confluence point to the skirt plane along X_pb (LSCL)
  T csigp{};   ///< [-] cosine of the lines' cone half-angle, LSCL/LS (CSIGP)
  T mpal{};    ///< [kg] longitudinal added mass (MPAL)
  T mpas{};    ///< [kg] lateral added mass (MPAS)
  T dmd{};     ///< [kg/s] d(MPAL)/dt at constant density (DMD)
  T qmaxpb{};  ///< [N] mass-flux load along −X_pb, DMD·XPBDR (QMAXPB)
  T mpl{};     ///< [kg] apparent longitudinal mass MP + MPAL (MPL)
  T mps{};     ///< [kg] apparent lateral mass MP + MPAS (MPS)
  T ixpb{};    ///< [kg m²] apparent moment of inertia about X_pb through the c.g. (IXPB)
  T iypb{};    ///< [kg m²] apparent moment of inertia about Y_pb (= Z_pb) (IYPB)
  /// [m] decelerator c.g. Po to the canopy c.m. along X_pb, where the lateral added mass
  /// MPAS rides (its MPAS·d² is in IYPB)
  T canopy_arm{};
};

/// Evaluates the mass properties for drag area sp [m²] and its rate spd [m²/s], air density
/// rho [kg/m³] at the decelerator and inflow velocity xpbdr [m/s] (from EvaluateInflation).
/// Templated for ceres::Jet. Throws RunError when sp < 0 or the canopy is wider than the lines
/// allow (DSP ≥ 2·LS). At sp = 0 the diameter's derivative is unbounded; the scalar part is
/// tested and DS, DMD are then exactly 0 (with zero derivative), which is their limit.
template <typename T>
DeceleratorMassProperties<T> CalcDeceleratorMassProperties(const DeceleratorMassModel& model,
                                                           const T& sp, const T& spd,
                                                           const T& rho, const T& xpbdr);

/// Listing constants of the inertia formulas (SUBR lines 2340–2390), kept as printed.
namespace added_mass_constants {
inline constexpr double kFourOverPi = 4.0 / units::kPi;  ///< listing: 1.2732405
inline constexpr double kProjectedDiameterRatio = 0.638; ///< DSP/DS
inline constexpr double kCanopyCmBeyondSkirt = 0.1595;   ///< canopy c.m. past the skirt, ×DS
inline constexpr double kCanopyPitchInertia = 0.104167;  ///< ICYO/(WTCM·DSP²) (≈ 5/48)
inline constexpr double kCanopyRollToPitch = 0.625;      ///< ICXO/ICYO
inline constexpr double kLinePitchLength = 0.08333;      ///< ILYO: rod term ×LS² (≈ 1/12)
inline constexpr double kLinePitchRadius = 0.03125;      ///< ILYO: cone term ×DSP² (1/32)
inline constexpr double kLineRoll = 0.125;               ///< ILXO/(WTLM·DSP²) (1/8)
}  // namespace added_mass_constants

/// Throws RunError for a value outside the mass model (used by the template above).
[[noreturn]] void ThrowMassPropertiesError(const char* what, double value);

template <typename T>
DeceleratorMassProperties<T> CalcDeceleratorMassProperties(const DeceleratorMassModel& model,
                                                           const T& sp, const T& spd,
                                                           const T& rho, const T& xpbdr) {
  using std::pow;
  using std::sqrt;
  namespace k = added_mass_constants;
  const DeceleratorMassParams& p = model.params;
  const double sp_value = ScalarPart(sp);
  if (!(sp_value >= 0)) ThrowMassPropertiesError("SP", sp_value);

  DeceleratorMassProperties<T> out;
  const T ds2 = k::kFourOverPi * sp;  // DS²
  out.ds = sp_value > 0 ? T(sqrt(ds2)) : T(0.0);
  out.dsp = k::kProjectedDiameterRatio * out.ds;
  const T dsp2 = (k::kProjectedDiameterRatio * k::kProjectedDiameterRatio) * ds2;
  const double ls = p.line_length;
  const T lscl2 = ls * ls - 0.25 * dsp2;
  if (!(ScalarPart(lscl2) > 0)) ThrowMassPropertiesError("DSP/2 (not below LS)", ScalarPart(out.dsp) / 2);
  out.lscl = sqrt(lscl2);
  out.csigp = out.lscl / ls;

  if (p.added_mass) {
    const T rho_ratio = rho / p.reference_density;  // RHO000
    if (sp_value > 0) {
      // MPAL = RHO000·BX·DS^AX written as (DS²)^(AX/2), avoiding the root.
      out.mpal = rho_ratio * model.bx * pow(ds2, 0.5 * model.ax);
      out.mpas = rho_ratio * model.by * pow(ds2, 0.5 * model.ay);
      // DMD = dMPAL/dt at constant RHO000 (the listing's lost line 2250; the printed sample
      // pins it): AX·MPAL·(dDS/dt)/DS = AX·MPAL·SPD/(2·SP).
      out.dmd = 0.5 * model.ax * out.mpal * spd / sp;
    } else {
      out.mpal = out.mpas = out.dmd = T(0.0);
    }
  } else {
    out.mpal = out.mpas = out.dmd = T(0.0);
  }
  out.qmaxpb = out.dmd * xpbdr;
  out.mpl = model.real_mass + out.mpal;
  out.mps = model.real_mass + out.mpas;

  // Apparent inertias about the decelerator c.g. (reconstructed line 2380): canopy shell and
  // line cone about their own c.m., transferred by the parallel-axis theorem to the c.g. at
  // AP from the confluence point; the lateral added mass rides with the canopy.
  const double wtcm = p.canopy_mass;
  const double wtlm = p.line_mass;
  const double ap = model.confluence_distance;
  const T icyo = k::kCanopyPitchInertia * wtcm * dsp2;
  const T icxo = k::kCanopyRollToPitch * icyo;
  const T ilyo = wtlm * (k::kLinePitchLength * ls * ls + k::kLinePitchRadius * dsp2);
  const T ilxo = k::kLineRoll * wtlm * dsp2;
  const T lines_arm = ap - 0.5 * out.lscl;
  const T canopy_arm = out.lscl + k::kCanopyCmBeyondSkirt * out.ds - ap;
  out.iypb = icyo + ilyo + wtlm * lines_arm * lines_arm +
             (out.mpas + wtcm) * canopy_arm * canopy_arm;
  out.ixpb = icxo + ilxo;
  out.canopy_arm = canopy_arm;
  return out;
}

}  // namespace drogue::core::models
