#include "core/io/case_fields.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

using drogue::core::models::AtmosphereData;
using drogue::core::models::Case;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::Table2;
using drogue::core::models::Table3;
using drogue::core::models::WindData;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

using units::Dimension;

Case::Decelerator& Dec(Case& c) { return c.decelerator.value(); }
ForebodyAeroData& Aero(Case& c) { return c.forebody_aero.value(); }

// Deck order: items y, z, aa, bb, cc, dd, ee, ff, gg, hh, jj, ll, mm, then l. A field is
// `required` in TOML unless it is an offset, a product of inertia or a lateral attachment
// coordinate (0 by default), or belongs to a group the options switch on (checked by the
// readers: AMAX1… with OPAM, TR0… with OPSP, GLOAD… with OPDT, DT1 without OPDT, CLLP…
// without OPDA).
std::vector<ScalarField> MakeFields() {
  using S = Section;
  using D = Dimension;
  using K = Check;
  return {
      // item y
      {"X", S::kInitial, D::kLength, K::kAny, true, [](Case& c) { return &c.initial.p_IBo_I[0]; }},
      {"Y", S::kInitial, D::kLength, K::kAny, true, [](Case& c) { return &c.initial.p_IBo_I[1]; }},
      {"Z", S::kInitial, D::kLength, K::kAny, true, [](Case& c) { return &c.initial.p_IBo_I[2]; }},
      {"V", S::kInitial, D::kVelocity, K::kNonNegative, true, [](Case& c) { return &c.initial.v; }},
      {"GAME", S::kInitial, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.gam; }},
      {"CHIE", S::kInitial, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.chi; }},
      {"EPSI", S::kControl, D::kNone, K::kNonNegative, true, [](Case& c) { return &c.control.epsi; }},
      {"ETA1", S::kControl, D::kNone, K::kNonNegative, true, [](Case& c) { return &c.control.eta1; }},
      // item z
      {"WT", S::kForebody, D::kForce, K::kPositive, true, [](Case& c) { return &c.forebody.weight; }},
      {"IXB", S::kForebody, D::kInertia, K::kPositive, true, [](Case& c) { return &c.forebody.ixb; }},
      {"IYB", S::kForebody, D::kInertia, K::kPositive, true, [](Case& c) { return &c.forebody.iyb; }},
      {"IZB", S::kForebody, D::kInertia, K::kPositive, true, [](Case& c) { return &c.forebody.izb; }},
      {"IXYB", S::kForebody, D::kInertia, K::kAny, false, [](Case& c) { return &c.forebody.ixyb; }},
      {"IXZB", S::kForebody, D::kInertia, K::kAny, false, [](Case& c) { return &c.forebody.ixzb; }},
      {"IYZB", S::kForebody, D::kInertia, K::kAny, false, [](Case& c) { return &c.forebody.iyzb; }},
      // item aa (OPPRIN, OPPLOT, OPOS are options)
      {"S", S::kForebody, D::kArea, K::kPositive, true, [](Case& c) { return &c.forebody.ref_area; }},
      {"D", S::kForebody, D::kLength, K::kPositive, true, [](Case& c) { return &c.forebody.ref_length; }},
      {"XBAR", S::kForebody, D::kLength, K::kAny, false, [](Case& c) { return &c.forebody.p_BoBcm_B[0]; }},
      {"YBAR", S::kForebody, D::kLength, K::kAny, false, [](Case& c) { return &c.forebody.p_BoBcm_B[1]; }},
      {"ZBAR", S::kForebody, D::kLength, K::kAny, false, [](Case& c) { return &c.forebody.p_BoBcm_B[2]; }},
      // item bb
      {"PSIE", S::kInitial, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.psi; }},
      {"THEE", S::kInitial, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.theta; }},
      {"PHIE", S::kInitial, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.phi; }},
      {"OMXBE", S::kInitial, D::kAngularRate, K::kAny, true, [](Case& c) { return &c.initial.w_IB_B[0]; }},
      {"OMYBE", S::kInitial, D::kAngularRate, K::kAny, true, [](Case& c) { return &c.initial.w_IB_B[1]; }},
      {"OMZBE", S::kInitial, D::kAngularRate, K::kAny, true, [](Case& c) { return &c.initial.w_IB_B[2]; }},
      // item cc (OPAM, OMETRC are options)
      {"A", S::kForebody, D::kLength, K::kAny, true, [](Case& c) { return &c.forebody.p_BoBt_B[0]; }},
      {"B", S::kForebody, D::kLength, K::kAny, false, [](Case& c) { return &c.forebody.p_BoBt_B[1]; }},
      {"C", S::kForebody, D::kLength, K::kAny, false, [](Case& c) { return &c.forebody.p_BoBt_B[2]; }},
      // item dd
      {"PSIPE", S::kInitialDecel, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.psi_p; }},
      {"THEPE", S::kInitialDecel, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.theta_p; }},
      {"PSIPDE", S::kInitialDecel, D::kAngularRate, K::kAny, true, [](Case& c) { return &c.initial.psi_p_dot; }},
      {"THEPDE", S::kInitialDecel, D::kAngularRate, K::kAny, true, [](Case& c) { return &c.initial.theta_p_dot; }},
      {"VP", S::kInitialDecel, D::kVelocity, K::kNonNegative, true, [](Case& c) { return &c.initial.vp; }},
      {"GAMPE", S::kInitialDecel, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.gam_p; }},
      {"CHIPE", S::kInitialDecel, D::kAngle, K::kAny, true, [](Case& c) { return &c.initial.chi_p; }},
      // item ee
      {"LS", S::kDecelerator, D::kLength, K::kPositive, true, [](Case& c) { return &Dec(c).body.ls; }},
      {"LTO", S::kTether, D::kLength, K::kPositive, true, [](Case& c) { return &Dec(c).tether.lto; }},
      {"DLTO", S::kTether, D::kLength, K::kAny, true, [](Case& c) { return &Dec(c).tether.dlto; }},
      {"NS", S::kDecelerator, D::kNone, K::kPositiveWhole, true, [](Case& c) { return &Dec(c).body.ns; }},
      {"NT", S::kTether, D::kNone, K::kPositiveWhole, true, [](Case& c) { return &Dec(c).tether.nt; }},
      {"DP", S::kDecelerator, D::kLength, K::kPositive, true, [](Case& c) { return &Dec(c).body.dp; }},
      {"CCRIT", S::kTether, D::kNone, K::kNonNegative, true, [](Case& c) { return &Dec(c).tether.ccrit; }},
      // item ff (needed with OPAM = 1)
      {"AMAX1", S::kDecelerator, D::kMass, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.amax1; }},
      {"AMAX2", S::kDecelerator, D::kMass, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.amax2; }},
      {"DSX1", S::kDecelerator, D::kLength, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.dsx1; }},
      {"DSX2", S::kDecelerator, D::kLength, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.dsx2; }},
      {"AMAY1", S::kDecelerator, D::kMass, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.amay1; }},
      {"AMAY2", S::kDecelerator, D::kMass, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.amay2; }},
      {"DSY1", S::kDecelerator, D::kLength, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.dsy1; }},
      {"DSY2", S::kDecelerator, D::kLength, K::kNonNegative, false, [](Case& c) { return &Dec(c).body.dsy2; }},
      // item gg (OPSP, OPDT are options)
      {"WTC", S::kDecelerator, D::kForce, K::kPositive, true, [](Case& c) { return &Dec(c).body.wtc; }},
      {"WTL", S::kDecelerator, D::kForce, K::kNonNegative, true, [](Case& c) { return &Dec(c).body.wtl; }},
      // item hh (OPSP = 1)
      {"TR0", S::kInflation, D::kTime, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.tr[0]; }},
      {"TR1", S::kInflation, D::kTime, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.tr[1]; }},
      {"TR2", S::kInflation, D::kTime, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.tr[2]; }},
      {"TR3", S::kInflation, D::kTime, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.tr[3]; }},
      // item jj (OPSP = 1)
      {"SPR0", S::kInflation, D::kArea, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.spr[0]; }},
      {"SPR1", S::kInflation, D::kArea, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.spr[1]; }},
      {"SPR2", S::kInflation, D::kArea, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.spr[2]; }},
      {"SPR3", S::kInflation, D::kArea, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.spr[3]; }},
      {"PCT01", S::kInflation, D::kNone, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.pct0[0]; }},
      {"PCT02", S::kInflation, D::kNone, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.pct0[1]; }},
      {"PCT03", S::kInflation, D::kNone, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.pct0[2]; }},
      {"POROS", S::kInflation, D::kNone, K::kNonNegative, false, [](Case& c) { return &Dec(c).inflation.poros; }},
      // item ll (GLOAD, FSULT, AERATO with OPDT = 1) and mm (DT1 with OPDT = 0)
      {"GLOAD", S::kControl, D::kNone, K::kPositive, false, [](Case& c) { return &c.control.gload; }},
      {"FSULT", S::kControl, D::kNone, K::kPositive, false, [](Case& c) { return &c.control.fsult; }},
      {"AERATO", S::kControl, D::kNone, K::kPositive, false, [](Case& c) { return &c.control.aerato; }},
      {"DT1", S::kControl, D::kTime, K::kPositive, false, [](Case& c) { return &c.control.dt1; }},
      {"TO", S::kControl, D::kTime, K::kAny, true, [](Case& c) { return &c.control.t0; }},
      {"DTP1", S::kControl, D::kNone, K::kPositive, true, [](Case& c) { return &c.control.dtp; }},
      {"TTT", S::kControl, D::kTime, K::kAny, true, [](Case& c) { return &c.control.ttt; }},
      {"HHH", S::kControl, D::kLength, K::kAny, true, [](Case& c) { return &c.control.hhh; }},
      // item l (OPDA = 0); coefficients per radian, no unit conversion
      {"CLLP", S::kForebodyAero, D::kNone, K::kAny, false, [](Case& c) { return &Aero(c).cllp; }},
      {"CLMQ", S::kForebodyAero, D::kNone, K::kAny, false, [](Case& c) { return &Aero(c).clmq; }},
      {"CLNR", S::kForebodyAero, D::kNone, K::kAny, false, [](Case& c) { return &Aero(c).clnr; }},
  };
}

constexpr std::array<std::string_view, 9> kOptionNames = {
    "OPSYM", "OPDA", "OPPRIN", "OPPLOT", "OPOS", "OPAM", "OMETRC", "OPSP", "OPDT"};


void ConvertValues(std::vector<double>& values, double factor) {
  for (double& v : values) v *= factor;
}

void ConvertTable3(Table3& t, double angle_factor) {
  ConvertValues(t.roll, angle_factor);
  ConvertValues(t.alpha, angle_factor);
}


/// The atmosphere table's and the wind's values by the factors of length, velocity, pressure
/// and density (temperature is in K in either unit system; the shear's gradient is
/// velocity per length).
void ConvertEnvironment(Case& c, double length, double velocity, double pressure, double density) {
  AtmosphereData& a = c.atmosphere;
  for (double& v : a.altitude) v *= length;
  for (double& v : a.pressure) v *= pressure;
  for (double& v : a.density) v *= density;
  for (double& v : a.speed_of_sound) v *= velocity;
  WindData& w = c.wind;
  for (double& v : w.velocity) v *= velocity;
  w.altitude *= length;
  for (double& v : w.gradient) v *= velocity / length;
  for (double& v : w.table_altitude) v *= length;
  for (auto& row : w.table_velocity) {
    for (double& v : row) v *= velocity;
  }
}

}  // namespace

bool SectionPresent(const Case& c, Section section) {
  switch (section) {
    case Section::kForebodyAero: return c.forebody_aero.has_value();
    case Section::kDecelerator:
    case Section::kTether:
    case Section::kInflation:
    case Section::kInitialDecel: return c.decelerator.has_value();
    default: return true;
  }
}

std::string_view SectionName(Section section) {
  switch (section) {
    case Section::kTop: return "";
    case Section::kForebody: return "forebody";
    case Section::kForebodyAero: return "forebody.aero";
    case Section::kDecelerator: return "decelerator";
    case Section::kTether: return "tether";
    case Section::kInflation: return "inflation";
    case Section::kControl: return "control";
    case Section::kInitial:
    case Section::kInitialDecel: return "initial";
  }
  return "";
}

const std::vector<ScalarField>& ScalarFields() {
  static const std::vector<ScalarField> fields = MakeFields();
  return fields;
}

const ScalarField* FindScalarField(std::string_view name) {
  for (const ScalarField& f : ScalarFields()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

bool IsOptionName(std::string_view name) {
  return std::find(kOptionNames.begin(), kOptionNames.end(), name) != kOptionNames.end();
}

std::string CheckTitle(std::string_view title) {
  if (title.size() > kMaxTitleChars) {
    return "is longer than " + std::to_string(kMaxTitleChars) + " characters (a deck's title card)";
  }
  for (std::size_t i = 0; i < title.size(); ++i) {
    const auto byte = static_cast<unsigned char>(title[i]);
    if (byte < 0x20 || byte > 0x7e) {
      return "has a character outside printable ASCII at position " + std::to_string(i + 1) +
             " (a title is one line of a deck card)";
    }
  }
  if (!title.empty() && title.back() == ' ') return "ends in a blank (a deck card drops them)";
  return {};
}

std::string CheckMagnitude(double value) {
  if (std::abs(value) <= kMaxCaseMagnitude) return {};
  return "is beyond ±" + FormatNumber(kMaxCaseMagnitude) +
         ", the largest magnitude a case number may have";
}

std::string CheckMessage(double value, Check check) {
  switch (check) {
    case Check::kAny: return {};
    case Check::kPositive: return value > 0 ? std::string{} : "must be positive";
    case Check::kNonNegative: return value >= 0 ? std::string{} : "must not be negative";
    case Check::kPositiveWhole:
      if (!(value > 0)) return "must be positive";
      return value == std::floor(value) ? std::string{} : "must be a whole number";
  }
  return {};
}

std::string FormatNumber(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buffer[32];
  constexpr double kLargestPlainInteger = 1e15;  // beyond, %.0f would print float noise
  if (value == std::floor(value) && std::abs(value) < kLargestPlainInteger) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
  }
  // Shortest of %.1g … %.17g that reads back the same double.
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    double back = 0;
    std::from_chars(buffer, buffer + std::char_traits<char>::length(buffer), back);
    if (back == value) break;
  }
  return buffer;
}

void ConvertCase(Case& c, units::UnitSystem system, Direction direction) {
  auto factor = [&](Dimension d) {
    const double f = units::ToSiFactor(d, system);
    return direction == Direction::kToSi ? f : 1.0 / f;
  };
  for (const ScalarField& f : ScalarFields()) {
    if (!SectionPresent(c, f.section)) continue;
    *f.ref(c) *= factor(f.dimension);
  }
  const double angle = factor(Dimension::kAngle);
  if (c.forebody_aero) {
    ForebodyAeroData& a = *c.forebody_aero;
    for (Table3* t : {&a.ca, &a.cn, &a.clm, &a.cy, &a.cll, &a.cln, &a.cllp_table,
                      &a.clmq_table, &a.clnr_table}) {
      ConvertTable3(*t, angle);
    }
  }
  if (c.decelerator) {
    Case::Decelerator& d = *c.decelerator;
    if (d.aero) {
      for (Table2* t : {&d.aero->cap, &d.aero->cnp, &d.aero->cmp}) ConvertValues(t->alpha, angle);
    }
    const double force = factor(Dimension::kForce);
    for (double& v : d.tether.ps) v *= force;
    for (double& v : d.tether.pt) v *= force;
    if (d.tether.constant) {
      d.tether.constant->stiffness *= factor(Dimension::kStiffness);
      d.tether.constant->damping *= factor(Dimension::kDamping);
    }
    const double time = factor(Dimension::kTime);
    const double area = factor(Dimension::kArea);
    for (double& v : d.inflation.ttip) v *= time;
    for (double& v : d.inflation.ssp) v *= area;
  }
  ConvertEnvironment(c, factor(Dimension::kLength), factor(Dimension::kVelocity),
                     factor(Dimension::kPressure), factor(Dimension::kDensity));
}

std::size_t FirstNotIncreasing(const std::vector<double>& values) {
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (!(values[i] > values[i - 1])) return i;
  }
  return values.size();
}

}  // namespace drogue::core::io
