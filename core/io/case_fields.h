#pragma once
/// @file
/// The scalar quantities of a Case under their 1974 names: where each lives in the Case, its
/// dimension at the boundary, the TOML section that holds it and the check it must pass. The
/// deck and TOML readers and writers share this table, so both formats name, convert and
/// validate every quantity the same way, and a new quantity is added in one place.
///
/// Readers fill a Case in *boundary units* (the case's unit system, angles in degrees), then
/// call ConvertCase(…, kToSi) once the unit system is known (a deck states OMETRC only on
/// item cc, after items a–bb). Writers convert a copy back with kFromSi.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/models/case.h"
#include "core/models/units.h"

namespace drogue::core::io {

/// Which TOML table holds a quantity (and which Case sub-struct must exist to hold it).
enum class Section {
  kTop,             ///< top level
  kForebody,        ///< [forebody]
  kForebodyAero,    ///< [forebody.aero]
  kDecelerator,     ///< [decelerator]
  kTether,          ///< [tether]
  kInflation,       ///< [inflation]
  kControl,         ///< [control]
  kInitial,         ///< [initial] (forebody state)
  kInitialDecel,    ///< [initial] (decelerator state; only with a decelerator)
};

/// The TOML table name of a section ("forebody.aero", "" for the top level).
std::string_view SectionName(Section section);

/// Whether `c` has the sub-struct that holds a section's quantities (a decelerator for
/// [decelerator], [tether], [inflation] and its initial state; [forebody.aero]).
bool SectionPresent(const models::Case& c, Section section);

/// The sign check a value must pass, in boundary units (the factors are positive).
enum class Check {
  kAny,
  kPositive,
  kNonNegative,
  kPositiveWhole,  ///< a count (NS, NT): positive and a whole number
};

/// One scalar quantity of a Case.
struct ScalarField {
  std::string_view name;        ///< 1974 name: the deck variable and the TOML key
  Section section;              ///< TOML table holding it
  models::units::Dimension dimension;   ///< boundary unit
  Check check;                  ///< sign check
  bool required;                ///< TOML: must be given (otherwise 0)
  double* (*ref)(models::Case&);        ///< its place in a Case; sub-structs must be engaged
};

/// All scalar quantities, in deck order (items y … mm, then item l).
const std::vector<ScalarField>& ScalarFields();

/// The scalar quantity called `name`, or nullptr.
const ScalarField* FindScalarField(std::string_view name);

/// The option flags (0/1 in a deck, booleans in TOML) under their 1974 names.
bool IsOptionName(std::string_view name);

/// Empty if |value| <= kMaxCaseMagnitude, else the reason. Both readers check every number.
std::string CheckMagnitude(double value);

/// Empty if `value` passes `check`, else the reason ("must be positive").
std::string CheckMessage(double value, Check check);

/// The longest title [characters]: the 80 columns of a deck's title card (item nn).
inline constexpr std::size_t kMaxTitleChars = 80;

/// Empty when `title` can be written in both formats and read back unchanged (printable
/// ASCII, at most kMaxTitleChars, no trailing blank: a deck card drops them), else the reason.
std::string CheckTitle(std::string_view title);

/// The largest magnitude a case number may have, in boundary units: beyond every physical
/// value of this program's cases (weights ~1e5 lbf, stiffnesses ~1e6 N/m, inertias ~1e7
/// kg·m²), and small enough that products of two never overflow.
inline constexpr double kMaxCaseMagnitude = 1e10;

/// A number as messages show it: shortest form that reads back the same, e.g. "-5", "0.06".
std::string FormatNumber(double value);

/// Whether ConvertCase goes boundary → SI or SI → boundary.
enum class Direction { kToSi, kFromSi };

/// Converts every dimensioned quantity of `c` (scalars, axes in degrees, load arrays, drag
/// areas, constant tether) between boundary units of `system` and SI.
void ConvertCase(models::Case& c, models::units::UnitSystem system, Direction direction);

/// Index of the first entry of `values` that is not greater than its predecessor, or
/// values.size() when they strictly increase.
std::size_t FirstNotIncreasing(const std::vector<double>& values);

}  // namespace drogue::core::io
