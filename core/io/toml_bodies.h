#pragma once
/// @file
/// Bodies given directly in a TOML case (internal to drogue::io), beside the 1974 items:
///
/// ```toml
/// [forebody]                 # instead of WT IXB … XBAR … A B C OPOS (S, D stay: aero reference)
/// mass = 65000.0             # [slug | kg]
/// inertia = [[232000.0, 0.0, 0.0], [0.0, 11577000.0, 0.0], [0.0, 0.0, 11577000.0]]
///                            # [slug ft² | kg m²] about the c.g., body axes, symmetric
///                            # positive definite (the ordinary tensor, not 1974 products)
/// cg = [0.0, 0.0, 0.0]       # [ft | m] c.g. from O (where the aerodynamics act); default 0
/// attachment = [25.5, 0.0, 0.0]  # [ft | m] tether point from O (needed with a decelerator)
/// [forebody.initial]
/// position = [0.0, 0.0, 3000.0]        # [ft | m] c.g., inertial (Z up)
/// quaternion = [0.7071067811865476, 0.0, -0.7071067811865476, 0.0]  # body→inertial (w, x, y, z)
/// # or euler = [PSIE, THEE, PHIE]      # [deg] the 1974 sequence
/// velocity = [4.0, -1.5, -168.0]       # [ft/s | m/s] c.g., inertial
/// rates = [2.86, 1.15, -1.72]          # [deg/s] body axes
///
/// [decelerator]              # instead of LS NS DP WTC WTL OPAM … and [decelerator.aero]
/// mass = 400.0
/// inertia = [[2400.0, 0.0, 0.0], [0.0, 51000.0, 0.0], [0.0, 0.0, 51000.0]]
/// attachment = [19.5, 0.0, 0.0]  # tether (confluence) point from its c.g.: anywhere
/// drag_area = 12.0           # [ft² | m²] optional constant CdS; absent: no aerodynamic load
/// [decelerator.initial]      # as [forebody.initial]; the decelerator may start anywhere,
///                            # rolled, with any rates
/// ```
///
/// A body given directly takes its initial state from its own table, not from [initial]. A
/// directly given decelerator needs the constant tether ([tether] LTO KS CS [NT], no DLTO:
/// the initial states place the bodies) and has no [inflation]. Checks, each naming the key
/// and value: mass > 0; the inertia symmetric (to kInertiaSymmetryTolerance), positive
/// definite, its principal moments obeying the triangle inequality (a mass distribution
/// exists); the quaternion unit to kQuaternionUnitTolerance (then normalized); a 1974 key of
/// the same body beside a direct one.

#include <array>
#include <string>
#include <string_view>

#include "core/io/toml_table.h"
#include "core/models/case.h"

namespace drogue::core::io {

/// [-] |‖q‖ − 1| allowed of a given initial quaternion: 15 significant digits, as the writer
/// prints, give ~1e-15; a hand-typed quaternion with 7 digits ~1e-7. Beyond 1e-6 a component
/// is wrong, not rounded.
inline constexpr double kQuaternionUnitTolerance = 1e-6;
/// [-] |I_ij − I_ji| allowed relative to the largest |I_kl|: printed digits only.
inline constexpr double kInertiaSymmetryTolerance = 1e-12;

/// The pieces of a body given directly, also read by the sequence case's [[bodies]]
/// (core/io/toml_sequence.h); each in SI, from values in `system`, with the checks above.
/// `mass` (> 0).
double ReadBodyMass(Table& body, models::units::UnitSystem system);
/// `inertia` about the c.g., body axes (symmetric, positive definite, triangle inequality).
std::array<std::array<double, 3>, 3> ReadBodyInertia(Table& body, models::units::UnitSystem system);
/// A 3-vector key of dimension `d` (absent and not `required`: zero).
std::array<double, 3> ReadVector3(Table& t, std::string_view key, bool required,
                                  models::units::Dimension d, models::units::UnitSystem system);
/// The attitude keys of `t`: one of quaternion (unit to kQuaternionUnitTolerance, then
/// normalized) | euler (the 1974 sequence, kept in out->euler) into out->q_IB. Neither:
/// an InputError when `required`, else false (out untouched).
bool ReadAttitude(Table& t, models::units::UnitSystem system, bool required, models::BodyInitialData* out);
/// The table `initial` of `body`: position and velocity, and with `attitude` (a rigid body)
/// the rates and one of quaternion | euler; without (a point mass) those are refused.
models::BodyInitialData ReadBodyInitial(Table& body, models::units::UnitSystem system, bool attitude = true);

/// Whether [forebody] / [decelerator] gives its body directly (mass, inertia, cg or
/// attachment present).
bool GivesBodyDirectly(const Table& body);

/// Reads a directly given forebody ([forebody] mass inertia cg attachment, and
/// [forebody.initial]) into c.bodies.forebody, in SI. `tethered`: the case has a decelerator
/// (the attachment is then required).
void ReadDirectForebody(Table& forebody, bool tethered, models::Case& c);

/// Reads a directly given decelerator ([decelerator] mass inertia attachment drag_area, and
/// [decelerator.initial]) into c.bodies.decelerator and c.bodies.decelerator_drag_area.
void ReadDirectDecelerator(Table& decelerator, models::Case& c);

/// The key lines of a directly given body in `system` (cg only for the forebody), and of
/// its initial table (without the header).
std::string WriteDirectBodyLines(const models::DirectBodyData& body, bool forebody,
                                 models::units::UnitSystem system);
std::string WriteBodyInitialLines(const models::BodyInitialData& initial, models::units::UnitSystem system);

}  // namespace drogue::core::io
