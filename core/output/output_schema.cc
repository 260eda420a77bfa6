#include "core/output/output_schema.h"

#include <stdexcept>
#include <string>

namespace units = drogue::core::models::units;

namespace drogue::core::output {
namespace {

using units::Dimension;
constexpr Dimension kN = Dimension::kNone, kL = Dimension::kLength, kA = Dimension::kArea,
                    kV = Dimension::kVelocity, kAc = Dimension::kAcceleration,
                    kM = Dimension::kMass, kMr = Dimension::kMassRate, kF = Dimension::kForce,
                    kTq = Dimension::kTorque, kI = Dimension::kInertia,
                    kP = Dimension::kPressure, kK = Dimension::kStiffness,
                    kAr = Dimension::kAreaRate, kAn = Dimension::kAngle,
                    kW = Dimension::kAngularRate, kWd = Dimension::kAngularAccel,
                    kT = Dimension::kTime;

// Report Ch. III §3, output lines 1–7, with the nomenclature's units.
constexpr std::array<OutputColumn, kNumColumns> kColumns{{
    {"T", kT}, {"X", kL}, {"XD", kV}, {"XDD", kAc}, {"FX", kF}, {"CA", kN}, {"V", kV},
    {"TENS", kF}, {"XP", kL}, {"XPD", kV}, {"XPDD", kAc}, {"FXP", kF}, {"CDAP", kA},
    {"CMP", kN},
    {"TXB", kTq}, {"Y", kL}, {"YD", kV}, {"YDD", kAc}, {"FY", kF}, {"CN", kN}, {"AM", kN},
    {"LT", kL}, {"YP", kL}, {"YPD", kV}, {"YPDD", kAc}, {"FYP", kF}, {"CNP", kN},
    {"AMP", kN},
    {"TYB", kTq}, {"Z", kL}, {"ZD", kV}, {"ZDD", kAc}, {"FZ", kF}, {"CY", kN},
    {"DYPR", kP}, {"TPD", kF}, {"ZP", kL}, {"ZPD", kV}, {"ZPDD", kAc}, {"FZP", kF},
    {"TYPB", kTq}, {"DYPRP", kP},
    {"TZB", kTq}, {"PSIE", kAn}, {"PSIDE", kW}, {"PSIDDE", kWd}, {"QPSI", kTq},
    {"CLN", kN}, {"ALPE", kAn}, {"OMXBE", kW}, {"PSIPE", kAn}, {"PSIPDE", kW},
    {"PSPDDE", kWd}, {"QPSIP", kTq}, {"TZPB", kTq}, {"ALPPE", kAn},
    {"GAME", kAn}, {"THEE", kAn}, {"THEDE", kW}, {"THEDDE", kWd}, {"QTHE", kTq},
    {"CLM", kN}, {"PHIIE", kAn}, {"OMYBE", kW}, {"THEPE", kAn}, {"THEPDE", kW},
    {"THPDDE", kWd}, {"QTHEP", kTq}, {"TPDXB", kF}, {"GAMPE", kAn},
    {"CHIE", kAn}, {"PHIE", kAn}, {"PHIDE", kW}, {"PHIDDE", kWd}, {"QPHI", kTq},
    {"CLL", kN}, {"PHIAE", kAn}, {"OMZBE", kW}, {"KS", kK}, {"CLLP", kN}, {"CLMQ", kN},
    {"CLNR", kN}, {"TPDRB", kF}, {"PULAN", kAn},
    {"MPAL", kM}, {"MPAS", kM}, {"DMD", kMr}, {"QMAXPB", kF}, {"IXPB", kI}, {"IYPB", kI},
    {"SPD", kAr}, {"SP", kA}, {"SPRU", kA}, {"SPRL", kA}, {"TINT", kT}, {"TNINY", kT},
    {"TFI", kT}, {"XPBDI", kV},
    {"FROZEN", kN}, {"Q0", kN}, {"Q1", kN}, {"Q2", kN}, {"Q3", kN}, {"QP0", kN},
    {"QP1", kN}, {"QP2", kN}, {"QP3", kN},
}};

static_assert(kColumns[col::XPBDI].name == "XPBDI");
static_assert(kColumns[col::FROZEN].name == "FROZEN");
static_assert(kColumns[col::PULAN].name == "PULAN");
static_assert(kColumns[col::QP3].name == "QP3");

}  // namespace

const std::array<OutputColumn, kNumColumns>& OutputColumns() { return kColumns; }

std::size_t ColumnIndex(std::string_view name) {
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (kColumns[i].name == name) return i;
  }
  throw std::out_of_range("no output column named '" + std::string(name) + "'");
}

}  // namespace drogue::core::output
