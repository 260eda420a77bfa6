#include "core/io/input_echo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/case_fields.h"
#include "core/models/case_models.h"

using drogue::core::models::CalcAutomaticStep;
using drogue::core::models::Case;
using drogue::core::models::CaseStep;
using drogue::core::models::ConfluenceDistance;
using drogue::core::models::DeceleratorAeroData;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::MakeAutomaticStepParams;
using drogue::core::models::MakeDeceleratorMassParams;
using drogue::core::models::Table2;
using drogue::core::models::Table3;
using drogue::core::models::TetherData;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

constexpr int kColumn = 10;  // the listing's F10.x fields
constexpr int kTableColumn = 8;  // FORMAT 10: 16F8.3
constexpr std::size_t kAlphaSlotCard = 8;  // α axes are read in cards of 8 (AJALPF = 8 or 16)
constexpr std::size_t kDampingAlphaSlots = 8;  // AJALPD is fixed at 8 (nomenclature)
constexpr std::size_t kDeceleratorSlots = 8;   // AALPPE(8), AAMP(8), CCAP(8,8)

/// One printed quantity: its label and its value with the decimals the listing prints.
struct Item {
  std::string_view label;
  double value;
  int decimals;
};

void Row(std::ostream& out, const std::vector<Item>& items) {
  std::string labels = " ";
  std::string values = " ";
  char buf[32];
  for (const Item& it : items) {
    std::snprintf(buf, sizeof buf, "%*s", kColumn, std::string(it.label).c_str());
    labels += buf;
    values += FortranFixed(it.value, kColumn, it.decimals);
  }
  out << labels << '\n' << values << '\n';
}

void Values(std::ostream& out, const std::vector<double>& values, std::size_t slots, int width,
            int decimals) {
  out << ' ';
  for (std::size_t i = 0; i < slots; ++i) {
    out << FortranFixed(i < values.size() ? values[i] : 0.0, width, decimals);
  }
  out << '\n';
}

// AJALPF, AJALPM: the α slots a deck reads (8 or 16); a TOML case may have more entries.
std::size_t Slots(std::size_t n) {
  if (n <= kAlphaSlotCard) return kAlphaSlotCard;
  return std::max(n, 2 * kAlphaSlotCard);
}

double Flag(bool b) { return b ? 1.0 : 0.0; }

// A coefficient table over (roll, α, Mach) for each Mach, one row of α values per roll angle
// (FORMATs 14/17 and 10; the damping tables FORMAT 34).
void Table(std::ostream& out, const char* heading, const Table3& t, std::size_t alpha_slots,
           int width) {
  for (std::size_t k = 0; k < t.mach.size(); ++k) {
    out << "\n\n" << std::string(40, ' ') << heading << '\n';
    out << std::string(40, ' ') << "MACH NO.= " << FortranFixed(t.mach[k], 6, 3) << "\n\n";
    for (std::size_t i = 0; i < t.roll.size(); ++i) {
      std::vector<double> row;
      for (std::size_t j = 0; j < t.alpha.size(); ++j) row.push_back(t.at(i, j, k));
      Values(out, row, alpha_slots, width, 3);
    }
  }
}

void Axis(std::ostream& out, const char* heading, const std::vector<double>& values,
          std::size_t slots) {
  out << "\n" << std::string(10, ' ') << heading << "\n\n";
  Values(out, values, slots, kTableColumn, 3);
}

// CCAP(I,J) printed as the listing's 8(10X,8F10.3): a row of 8 Mach values per α slot.
void DeceleratorTable(std::ostream& out, const char* heading, const Table2& t) {
  out << "\n" << std::string(20, ' ') << heading << "\n\n";
  for (std::size_t j = 0; j < std::max(kDeceleratorSlots, t.alpha.size()); ++j) {
    std::vector<double> row;
    if (j < t.alpha.size()) {
      for (std::size_t i = 0; i < t.mach.size(); ++i) row.push_back(t.at(i, j));
    }
    out << std::string(9, ' ');
    Values(out, row, std::max(kDeceleratorSlots, t.mach.size()), kColumn, 3);
  }
}

void AeroTables(std::ostream& out, const Case& c) {
  if (c.forebody_aero) {
    const ForebodyAeroData& a = *c.forebody_aero;
    const std::size_t slots_f = Slots(a.ca.alpha.size());
    const std::size_t slots_m = Slots(a.clm.alpha.size());
    out << "\n" << std::string(30, ' ') << "AERODYNAMIC COEFFICIENTS OF FOREBODY\n";
    Axis(out, "PPHIE (ROLL ANGLE-DEGREES)", a.ca.roll, a.ca.roll.size());
    Axis(out, "AALPFE (ANGLE OF ATTACK-DEGREES)", a.ca.alpha, slots_f);
    Axis(out, "AALPME (ANGLE OF ATTACK-DEGREES)", a.clm.alpha, slots_m);
    Axis(out, "AAM (MACH NUMBER)", a.ca.mach, a.ca.mach.size());
    Table(out, "CA (AXIAL COEF. ARRAY (IPHI,JALPF,KAM))", a.ca, slots_f, kTableColumn);
    Table(out, "CN (NORMAL COEF. ARRAY(IPHI,JALPF,KAM))", a.cn, slots_f, kTableColumn);
    Table(out, "CLM (PITCH MOM. COEF. ARRAY(IPHI,JALPM,KAM))", a.clm, slots_m, kTableColumn);
    if (!a.symmetric) {
      Table(out, "CY (LATERAL COEF. ARRAY(IPHI,JALPF,KAM))", a.cy, slots_f, kTableColumn);
      Table(out, "CLL (ROLL MOM. COEF. ARRAY(IPHI,JALPM,KAM))", a.cll, slots_m, kTableColumn);
      Table(out, "CLN (YAW MOM. COEF. ARRAY(IPHI,JALPM,KAM))", a.cln, slots_m, kTableColumn);
    }
    if (a.tabulated_damping) {
      const Table3& d = a.cllp_table;
      Axis(out, "PPHIDE (ROLL ANGLE-DEGREES)", d.roll, d.roll.size());
      Axis(out, "AALPDE (ANGLE OF ATTACK-DEGREES)", d.alpha, kDampingAlphaSlots);
      Axis(out, "AAMD (MACH NUMBER)", d.mach, d.mach.size());
      constexpr int kDampingColumn = 15;  // FORMAT 34: 8F15.3
      Table(out, "CLLP (ROLL DAMPING MOM. COEF. ARRAY(IPHID,JALPD,KAMD))", a.cllp_table,
            kDampingAlphaSlots, kDampingColumn);
      Table(out, "CLMQ (PITCH DAMPING MOM. COEF. ARRAY(IPHID,JALPD,KAMD))", a.clmq_table,
            kDampingAlphaSlots, kDampingColumn);
      Table(out, "CLNR (YAW DAMPING MOM. COEF. ARRAY(IPHID,JALPD,KAMD))", a.clnr_table,
            kDampingAlphaSlots, kDampingColumn);
    }
  }
  if (c.decelerator && c.decelerator->aero) {
    const DeceleratorAeroData& p = *c.decelerator->aero;
    out << "\n\n" << std::string(30, ' ') << "AERODYNAMICS OF PARACHUTE\n\n";
    out << std::string(20, ' ') << "ANGLE OF ATTACK ARRAY (AALPPE(8))\n\n" << std::string(9, ' ');
    Values(out, p.cap.alpha, std::max(kDeceleratorSlots, p.cap.alpha.size()), kColumn, 3);
    out << '\n' << std::string(20, ' ') << "MACH NUMBER ARRAY(AAMP(8))\n\n" << std::string(9, ' ');
    Values(out, p.cap.mach, std::max(kDeceleratorSlots, p.cap.mach.size()), kColumn, 3);
    DeceleratorTable(out, "AXIAL COEFF. ARRAY (CCAP(8,8))", p.cap);
    DeceleratorTable(out, "NORMAL COEFF. ARRAY (CCNP(8,8))", p.cnp);
    DeceleratorTable(out, "PITCH MOM. COEFF. ARRAY (CCMP(8,8))", p.cmp);
  }
}

}  // namespace

std::string FortranFixed(double value, int width, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (decimals == 0) s += '.';
  // F editing prints no zero before the point: "0.0100" → ".0100", "-0.5" → "-.5".
  if (s.rfind("0.", 0) == 0 && s.size() > 2) {
    s.erase(0, 1);
  } else if (s.rfind("-0.", 0) == 0 && s.size() > 3) {
    s.erase(1, 1);
  }
  if (static_cast<int>(s.size()) < width) s.insert(0, static_cast<std::size_t>(width) - s.size(), ' ');
  return s;
}

void WriteInputEcho(std::ostream& out, const Case& si) {
  Case c = si;  // printed in the case's units, as read
  ConvertCase(c, c.units, Direction::kFromSi);
  auto v = [&](std::string_view name) { return *FindScalarField(name)->ref(c); };
  auto length = [&](double metres) { return units::FromSi(metres, units::Dimension::kLength, c.units); };

  const ForebodyAeroData* a = c.forebody_aero ? &*c.forebody_aero : nullptr;
  const bool damping_tables = a && a->tabulated_damping;
  const double iphi = a ? static_cast<double>(a->ca.roll.size()) : 0.0;
  const double jalpf = a ? static_cast<double>(Slots(a->ca.alpha.size())) : 0.0;
  const double kam = a ? static_cast<double>(a->ca.mach.size()) : 0.0;
  // AIPHID, AKAMD are 2 (the minimum) when the damping is constant, as the deck writer's.
  const double iphid = damping_tables ? static_cast<double>(a->cllp_table.roll.size()) : 2.0;
  const double kamd = damping_tables ? static_cast<double>(a->cllp_table.mach.size()) : 2.0;
  const double dt1 = CaseStep(si);

  Row(out, {{"IXB", v("IXB"), 1}, {"IXYB", v("IXYB"), 1}, {"XBAR", v("XBAR"), 3}, {"S", v("S"), 3},
            {"CLLP", v("CLLP"), 3}, {"OPPRIN", Flag(c.print_tables), 0}, {"OPSYM", Flag(a && a->symmetric), 0},
            {"IPHI", iphi, 0}, {"IPHID", iphid, 0}, {"DT1", dt1, 4}, {"EPSI", v("EPSI"), 7}});
  Row(out, {{"IYB", v("IYB"), 1}, {"IXZB", v("IXZB"), 1}, {"YBAR", v("YBAR"), 3}, {"D", v("D"), 3},
            {"CLMQ", v("CLMQ"), 3}, {"OPPLOT", Flag(c.plot), 0}, {"OPDA", Flag(damping_tables), 0},
            {"JALPF", jalpf, 0}, {"JALPD", static_cast<double>(kDampingAlphaSlots), 0},
            {"TTT", v("TTT"), 4}, {"ETA1", v("ETA1"), 6}});
  Row(out, {{"IZB", v("IZB"), 1}, {"IYZB", v("IYZB"), 1}, {"ZBAR", v("ZBAR"), 3},
            {"WEIGHT", v("WT"), 2}, {"CLNR", v("CLNR"), 3}, {"OPOS", Flag(c.forebody.general), 0},
            {"OMETRC", Flag(c.units == units::UnitSystem::kMetric), 0}, {"KAM", kam, 0},
            {"KAMD", kamd, 0}, {"HHH", v("HHH"), 1}});
  if (!c.decelerator) return;

  const Case::Decelerator& d = *c.decelerator;
  const double ap = length(ConfluenceDistance(MakeDeceleratorMassParams(si)));
  const double freqp = si.control.automatic_step
                           ? CalcAutomaticStep(MakeAutomaticStepParams(si)).frequency
                           : 0.0;  // the listing computes FREQP only with OPDT = 1
  out << "\n\n\n";
  Row(out, {{"A", v("A"), 3}, {"LTO", v("LTO"), 3}, {"LS", v("LS"), 3}, {"AMAX1", v("AMAX1"), 3},
            {"AMAX2", v("AMAX2"), 3}, {"AMAY1", v("AMAY1"), 3}, {"AMAY2", v("AMAY2"), 3},
            {"AP", ap, 3}, {"GLOAD", v("GLOAD"), 3}, {"FREQP", freqp, 3},
            {"OPAM", Flag(d.body.added_mass), 3}, {"PCT01", v("PCT01"), 3}});
  Row(out, {{"B", v("B"), 3}, {"NT", v("NT"), 3}, {"NS", v("NS"), 3}, {"DSX1", v("DSX1"), 3},
            {"DSX2", v("DSX2"), 3}, {"DSY1", v("DSY1"), 3}, {"DSY2", v("DSY2"), 3},
            {"CHIPE", v("CHIPE"), 3}, {"FSULT", v("FSULT"), 3}, {"POROS", v("POROS"), 3},
            {"OPDT", Flag(c.control.automatic_step), 3}, {"PCT02", v("PCT02"), 3}});
  Row(out, {{"C", v("C"), 3}, {"DLTO", v("DLTO"), 3}, {"DP", v("DP"), 3}, {"WTC", v("WTC"), 3},
            {"WTL", v("WTL"), 3}, {"WTP", v("WTC") + v("WTL"), 3}, {"CCRIT", v("CCRIT"), 3},
            {"VP", v("VP"), 3}, {"AERATO", v("AERATO"), 3}, {"TO", v("TO"), 3},
            {"OPSP", Flag(d.inflation.automatic), 3}, {"PCT03", v("PCT03"), 3}});
  Row(out, {{"TR0", v("TR0"), 3}, {"TR1", v("TR1"), 3}, {"TR2", v("TR2"), 3}, {"TR3", v("TR3"), 3},
            {"SPR0", v("SPR0"), 3}, {"SPR1", v("SPR1"), 3}, {"SPR2", v("SPR2"), 3},
            {"SPR3", v("SPR3"), 3}});

  const TetherData& t = d.tether;
  auto array = [&](const char* label, const std::array<double, 8>& values, int decimals) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%9s", label);
    out << buf;
    Values(out, {values.begin(), values.end()}, values.size(), kColumn, decimals);
  };
  out << "\n\n     PARACHUTE SUSPENSION LINE LOAD AND STRAIN ARRAYS\n\n";
  array("PS(8)", t.ps, 2);
  array("EPL(8)", t.epl, 4);
  out << "\n               TETHER LINE LOAD AND STRAIN ARRAYS\n";
  array("PT(8)", t.pt, 2);
  array("EPT(8)", t.ept, 4);

  out << "\n\n" << std::string(20, ' ') << "PARACHUTE INFLATION TIME HISTORY ARRAY,TTIP\n\n ";
  Values(out, {d.inflation.ttip.begin(), d.inflation.ttip.end()}, d.inflation.ttip.size(),
         kTableColumn, 4);
  out << "\n" << std::string(20, ' ') << "PARACHUTE AERODYNAMIC REF. AREA ARRAY, SSP\n\n ";
  Values(out, {d.inflation.ssp.begin(), d.inflation.ssp.end()}, d.inflation.ssp.size(),
         kTableColumn, 2);

  if (c.print_tables) AeroTables(out, c);
}

}  // namespace drogue::core::io
