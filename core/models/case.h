#pragma once
/// @file
/// The Case: one validated simulation case, in SI units and radians, as both formulations
/// read it. It holds exactly what a 1974 card deck (items a–nn of NASA-CR-120261 Ch. III §2)
/// can say, plus what only a TOML case can say (no decelerator, no aerodynamic tables, a
/// constant-stiffness tether, bodies given directly, a gravity choice). Readers (core/io/) build it; nothing mutates it during a run.
///
/// Field comments give the SI unit and the 1974 name. Angles are radians here; decks and TOML
/// files carry degrees, converted at the boundary (core/models/units.h).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/models/case_bodies.h"
#include "core/models/gravity.h"
#include "core/models/units.h"

namespace drogue::core::models {

/// A tabulated coefficient over (aerodynamic roll angle φ_i, angle of attack α, Mach), as the
/// 1974 arrays CCA(I,J,K): I roll, J α, K Mach. Axes hold only the used, strictly increasing
/// entries (a deck's zero padding is dropped by the reader).
struct Table3 {
  std::vector<double> roll;   ///< [rad] φ_i nodes (1974: PPHIE or PPHIDE)
  std::vector<double> alpha;  ///< [rad] α nodes (1974: AALPFE, AALPME or AALPDE)
  std::vector<double> mach;   ///< [-] Mach nodes (1974: AAM or AAMD)
  /// values[(k * alpha.size() + j) * roll.size() + i] = C(roll i, alpha j, mach k).
  std::vector<double> values;
  double at(std::size_t i, std::size_t j, std::size_t k) const {
    return values[(k * alpha.size() + j) * roll.size() + i];
  }
};

/// A decelerator coefficient over (Mach, α), as CCAP(I,J): I Mach, J α.
struct Table2 {
  std::vector<double> mach;   ///< [-] (1974: AAMP)
  std::vector<double> alpha;  ///< [rad] (1974: AALPPE)
  /// values[j * mach.size() + i] = C(mach i, alpha j).
  std::vector<double> values;
  double at(std::size_t i, std::size_t j) const { return values[j * mach.size() + i]; }
};

/// Forebody aerodynamics (items a–r).
struct ForebodyAeroData {
  bool symmetric = false;            ///< CY = CLL = CLN = 0 (1974: OPSYM = 1)
  bool tabulated_damping = false;    ///< damping from tables (1974: OPDA = 1)
  Table3 ca, cn, clm;                ///< force α axis for CA, CN; moment α axis for CLM
  Table3 cy, cll, cln;               ///< empty when symmetric
  double cllp = 0, clmq = 0, clnr = 0;  ///< [1/rad] constant damping (OPDA = 0)
  Table3 cllp_table, clmq_table, clnr_table;  ///< (OPDA = 1)
};

/// Decelerator aerodynamics (items s–w).
struct DeceleratorAeroData {
  Table2 cap, cnp, cmp;  ///< axial, normal, pitching-moment coefficients (1974: CCAP …)
};

/// Forebody mass, geometry and aerodynamic reference (items z, aa, cc).
struct ForebodyData {
  double weight = 0;        ///< [N] (1974: WT); mass = weight / G0
  /// [kg m²] about the body axes at O (IXB …): eq. (18) is the exact kinetic energy only so.
  double ixb = 0, iyb = 0, izb = 0;
  double ixyb = 0, ixzb = 0, iyzb = 0;  ///< [kg m²] products of inertia (IXYB …)
  double ref_area = 0;      ///< [m²] (1974: S)
  double ref_length = 0;    ///< [m] (1974: D)
  std::array<double, 3> p_BoBcm_B{};  ///< [m] c.g. from O in body axes (XBAR, YBAR, ZBAR)
  std::array<double, 3> p_BoBt_B{};   ///< [m] tether attachment from O (A, B, C)
  bool general = false;     ///< offsets or products present: general equations (OPOS = 1)
};

/// Parachute geometry, weights and added-mass fit (items cc, ee, ff, gg).
struct DeceleratorData {
  bool added_mass = false;  ///< (1974: OPAM = 1)
  double ls = 0;            ///< [m] suspension line length (LS)
  double ns = 0;            ///< [-] number of suspension lines (NS)
  double dp = 0;            ///< [m] aerodynamic reference length, nominal diameter (DP)
  double wtc = 0;           ///< [N] canopy weight (WTC)
  double wtl = 0;           ///< [N] suspension line weight (WTL)
  double amax1 = 0, amax2 = 0;  ///< [kg] longitudinal added mass fit ordinates (AMAX1, AMAX2)
  double dsx1 = 0, dsx2 = 0;    ///< [m] their abscissae (DSX1, DSX2)
  double amay1 = 0, amay2 = 0;  ///< [kg] lateral added mass fit ordinates (AMAY1, AMAY2)
  double dsy1 = 0, dsy2 = 0;    ///< [m] their abscissae (DSY1, DSY2)
};

/// Tether and suspension-line spring (items x, ee).
struct TetherData {
  double lto = 0;   ///< [m] unstretched tether length (LTO)
  double dlto = 0;  ///< [m] initial elongation beyond LTO (DLTO)
  double nt = 0;    ///< [-] number of tether lines (NT)
  double ccrit = 0; ///< [-] damping ratio c/c_cr (CCRIT)
  std::array<double, 8> ps{};   ///< [N] suspension line load array (PS)
  std::array<double, 8> epl{};  ///< [-] suspension line strain array (EPL)
  std::array<double, 8> pt{};   ///< [N] tether line load array (PT)
  std::array<double, 8> ept{};  ///< [-] tether line strain array (EPT)
  /// TOML only: a constant spring-damper instead of the load–strain arrays.
  struct Constant {
    double stiffness = 0;  ///< [N/m]
    double damping = 0;    ///< [N s/m]
  };
  std::optional<Constant> constant;
};

/// Drag-area history (items gg–kk).
struct InflationData {
  bool automatic = false;        ///< reefed-stage inflation model (OPSP = 1)
  std::array<double, 16> ttip{}; ///< [s] time nodes (TTIP), OPSP = 0
  std::array<double, 16> ssp{};  ///< [m²] drag area at the nodes (SSP), OPSP = 0
  std::array<double, 4> tr{};    ///< [s] stage start times after T0 (TR0 … TR3)
  std::array<double, 4> spr{};   ///< [m²] stage drag areas (SPR0 … SPR3)
  std::array<double, 3> pct0{};  ///< [-] overinflation of stages 1–3 (PCT01 … PCT03)
  double poros = 0;              ///< [-] canopy porosity (POROS)
};

/// Step control and termination (items y, ll, mm).
struct RunControl {
  bool automatic_step = false;  ///< DT1 from the system frequency estimate (OPDT = 1)
  double dt1 = 0;      ///< [s] integration step (DT1); derived when automatic_step
  double gload = 0;    ///< [-] limit load factor (GLOAD), OPDT = 1
  double fsult = 0;    ///< [-] ultimate factor of safety (FSULT), OPDT = 1
  double aerato = 0;   ///< [-] suspension line AE ratio (AERATO), OPDT = 1
  double t0 = 0;       ///< [s] initial time (TO)
  double dtp = 1;      ///< [-] integrations between output rows (DTP1)
  double ttt = 0;      ///< [s] end time (TTT)
  double hhh = 0;      ///< [m] end altitude (HHH)
  double epsi = 0;     ///< [-] freeze window: 1 − |sin θ| < EPSI (EPSI)
  double eta1 = 0;     ///< [-] step cut to DT1/5: 1 − |sin θ| < ETA1 (ETA1)
};

/// Initial state (items y, bb, dd) in SI and radians.
struct InitialState {
  std::array<double, 3> p_IBo_I{};  ///< [m] O of the forebody (X, Y, Z)
  double v = 0;                     ///< [m/s] forebody speed (V)
  double gam = 0, chi = 0;          ///< [rad] flight path angles (GAME, CHIE)
  double psi = 0, theta = 0, phi = 0;  ///< [rad] Euler angles (PSIE, THEE, PHIE)
  std::array<double, 3> w_IB_B{};   ///< [rad/s] body rates (OMXBE, OMYBE, OMZBE)
  double psi_p = 0, theta_p = 0;    ///< [rad] decelerator attitude (PSIPE, THEPE)
  double psi_p_dot = 0, theta_p_dot = 0;  ///< [rad/s] (PSIPDE, THEPDE)
  double vp = 0;                    ///< [m/s] decelerator speed (VP)
  double gam_p = 0, chi_p = 0;      ///< [rad] (GAMPE, CHIPE)
};

/// Which atmosphere a case flies in (TOML [environment] atmosphere).
enum class AtmosphereModel {
  k1962,   ///< the 1962 U.S. Standard Atmosphere as the 1974 listing (DENS); the default
  k1976,   ///< the 1976 U.S. Standard Atmosphere, −5 km to 86 km geometric
  kTable,  ///< a tabulated profile (atmosphere_table), linear between its rows
};

/// The atmosphere of a case. A deck always has the 1962 one.
struct AtmosphereData {
  AtmosphereModel model = AtmosphereModel::k1962;
  std::string table_name;  ///< the table file as the case names it (messages, round trips)
  /// kTable: one entry per row, altitude strictly increasing. SI inside ([m], [K], [Pa],
  /// [kg/m³], [m/s]); the case file gives them in its units (temperature always in K).
  std::vector<double> altitude, temperature, pressure, density, speed_of_sound;
};

/// Which wind a case has (TOML [environment.wind] model).
enum class WindModel {
  kNone,    ///< still air; the default (and every deck)
  kSteady,  ///< one velocity at every altitude
  kShear,   ///< linear in altitude: velocity + gradient·(Z − altitude)
  kTable,   ///< tabulated against altitude, linear between its rows
};

/// The wind of a case: the air's velocity w(Z) in the inertial axes ("wind toward"), a
/// function of geometric altitude Z only.
struct WindData {
  WindModel model = WindModel::kNone;
  std::array<double, 3> velocity{};  ///< [m/s] steady: w; shear: w at `altitude`
  double altitude = 0;               ///< [m] shear: the altitude where w = velocity
  std::array<double, 3> gradient{};  ///< [1/s] shear: dw/dZ
  std::string table_name;            ///< table: the file as the case names it
  std::vector<double> table_altitude;                 ///< [m] table rows, strictly increasing
  std::vector<std::array<double, 3>> table_velocity;  ///< [m/s] w at each row
};

/// One simulation case.
struct Case {
  std::string title;  ///< the 80-column COM card
  units::UnitSystem units = units::UnitSystem::kEnglish;  ///< output units (OMETRC)
  bool print_tables = false;  ///< (OPPRIN)
  bool plot = false;          ///< (OPPLOT); kept for round trips only
  ForebodyData forebody;
  /// Absent: no aerodynamic load on the forebody (TOML only).
  std::optional<ForebodyAeroData> forebody_aero;
  /// Absent: single-body case, no decelerator and no tether (TOML only).
  struct Decelerator {
    DeceleratorData body;
    std::optional<DeceleratorAeroData> aero;  ///< absent: no aerodynamic load (TOML only)
    TetherData tether;
    InflationData inflation;
  };
  std::optional<Decelerator> decelerator;
  RunControl control;
  InitialState initial;
  /// TOML only: bodies given directly (core/models/case_bodies.h); the 1974 items of a
  /// directly given body are unused.
  DirectBodies bodies;
  /// TOML only ([environment] gravity): the listing's inverse-square law by default.
  GravityData gravity;
  AtmosphereData atmosphere;  ///< TOML only (a deck: the 1962 atmosphere)
  WindData wind;              ///< TOML only (a deck: still air)
};

/// Standard gravity at the surface as the listing sets it (GO = 32.17 ft/s²).
inline constexpr double kListingG0 = 32.17 * units::kMetrePerFoot;  ///< [m/s²]

}  // namespace drogue::core::models
