#pragma once
/// @file
/// The output schema (docs/conventions.md, README's output section): the 98 variables of the 1974 output block under their
/// 1974 names, in the report's order (7 print lines × 14), then FROZEN, then the quaternion
/// columns Q0..Q3 (forebody, body → inertial) and QP0..QP3 (decelerator). Values are held
/// in SI and radians; each column knows its dimension so writers convert to case units.

#include <array>
#include <cstddef>
#include <string_view>

#include "core/models/units.h"

namespace drogue::core::output {

/// One output column.
struct OutputColumn {
  std::string_view name;   ///< 1974 name (or FROZEN, Q0 …)
  models::units::Dimension dimension;
};

/// Number of 1974 output variables.
inline constexpr std::size_t kNumLegacyColumns = 98;
/// 98 + FROZEN + Q0..Q3 + QP0..QP3.
inline constexpr std::size_t kNumColumns = kNumLegacyColumns + 1 + 8;

/// All columns in output order.
const std::array<OutputColumn, kNumColumns>& OutputColumns();

/// Index of a column by name; throws std::out_of_range for an unknown name.
std::size_t ColumnIndex(std::string_view name);

/// Named indices for the columns the code writes directly (report order).
namespace col {
// clang-format off
enum : std::size_t {
  T, X, XD, XDD, FX, CA, V, TENS, XP, XPD, XPDD, FXP, CDAP, CMP,
  TXB, Y, YD, YDD, FY, CN, AM, LT, YP, YPD, YPDD, FYP, CNP, AMP,
  TYB, Z, ZD, ZDD, FZ, CY, DYPR, TPD, ZP, ZPD, ZPDD, FZP, TYPB, DYPRP,
  TZB, PSIE, PSIDE, PSIDDE, QPSI, CLN, ALPE, OMXBE, PSIPE, PSIPDE, PSPDDE, QPSIP, TZPB, ALPPE,
  GAME, THEE, THEDE, THEDDE, QTHE, CLM, PHIIE, OMYBE, THEPE, THEPDE, THPDDE, QTHEP, TPDXB, GAMPE,
  CHIE, PHIE, PHIDE, PHIDDE, QPHI, CLL, PHIAE, OMZBE, KS, CLLP, CLMQ, CLNR, TPDRB, PULAN,
  MPAL, MPAS, DMD, QMAXPB, IXPB, IYPB, SPD, SP, SPRU, SPRL, TINT, TNINY, TFI, XPBDI,
  FROZEN, Q0, Q1, Q2, Q3, QP0, QP1, QP2, QP3,
};
// clang-format on
}  // namespace col

/// One output row, SI and radians.
using OutputRow = std::array<double, kNumColumns>;

}  // namespace drogue::core::output
