#pragma once
/// @file
/// The sample problem's aerodynamic tables ("54-FT. DROGUE DEPLOYMENT", NASA-CR-120261
/// seed lines ~3900–4210) as test fixtures, in radians. The two roll rows (0°, 360°) are
/// printed identical. OCR notes (docs/legacy-reconstruction.md): the CLM Mach
/// headings are garbled (".800 .900 .600 .900 …") and are AAM; CN at Mach 1.96 is headed
/// "1.760"; CN at Mach 0.4, α = 100° reads 5.600 / 5.800 in the two rows (5.800 taken, as
/// the other Mach numbers' rows). CA at Mach 0.6 has only 10 of 11 values legible and is
/// not used.

#include <vector>

#include "core/models/case.h"
#include "core/models/units.h"

namespace drogue::core::testing {

inline std::vector<double> Deg(std::vector<double> deg) {
  for (double& d : deg) d *= models::units::kRadianPerDegree;
  return deg;
}

/// Table3 with identical rows for each roll node; rows[k][j] = C(alpha j, mach k).
inline models::Table3 MakeTable3(const std::vector<double>& roll_deg, const std::vector<double>& alpha_deg,
                         const std::vector<double>& mach,
                         const std::vector<std::vector<double>>& rows) {
  models::Table3 t;
  t.roll = Deg(roll_deg);
  t.alpha = Deg(alpha_deg);
  t.mach = mach;
  for (std::size_t k = 0; k < mach.size(); ++k)
    for (std::size_t j = 0; j < alpha_deg.size(); ++j)
      for (std::size_t i = 0; i < roll_deg.size(); ++i) t.values.push_back(rows[k][j]);
  return t;
}

inline const std::vector<double> kSampleAlphaDeg = {0, 30, 60, 80, 85, 90, 95, 100, 120, 150, 180};
inline const std::vector<double> kSampleMach = {0, .4, .6, .9, 1.2, 1.96};

inline models::Table3 SampleCn() {
  return MakeTable3({0, 360}, kSampleAlphaDeg, kSampleMach,
                    {{0, 3.2, 7.6, 5.8, 5.7, 5.7, 5.7, 5.8, 8.2, 3.2, 0},
                     {0, 3.2, 7.6, 5.8, 5.7, 5.7, 5.7, 5.8, 9.2, 3.2, 0},
                     {0, 3.5, 9.6, 10.8, 10.8, 10.7, 10.6, 10.5, 9.5, 3.6, 0},
                     {0, 4.6, 14.2, 17.4, 18.1, 18.3, 17.9, 17.2, 13.7, 4.3, 0},
                     {0, 5.8, 16.5, 20.4, 20.8, 21.0, 20.7, 20.3, 15.9, 6.0, 0},
                     {0, 7.2, 16.1, 20.2, 20.6, 20.8, 20.5, 20.0, 15.7, 6.1, 0}});
}

inline models::Table3 SampleClm() {
  return MakeTable3({0, 360}, kSampleAlphaDeg, kSampleMach,
                    {{0, 5.1, 10.0, 5.2, 4.3, 2.5, .2, -2.1, -8.2, -3.6, 0},
                     {0, 5.1, 10.0, 5.7, 4.3, 2.5, .2, -2.1, -8.2, -3.6, 0},
                     {0, 4.7, 12.9, 10.7, 9.2, 7.1, 4.9, 2.6, -8.3, -3.0, 0},
                     {0, 7.6, 23.1, 14.0, 11.2, 8.2, 5.3, .8, -9.5, -3.3, 0},
                     {0, 8.0, 19.0, 12.1, 10.7, 9.4, 7.7, 6.0, -2.9, -5.7, 0},
                     {0, 7.4, 10.8, 11.4, 10.6, 9.6, 8.4, 7.0, 2.8, -1.3, 0}});
}

/// CA at Mach 0 and 0.4 as printed; the Mach 0.6 … 1.96 rows as printed where legible.
inline models::Table3 SampleCa() {
  return MakeTable3({0, 360}, kSampleAlphaDeg, {0, .4},
                    {{.8, .75, .2, .2, .35, .25, .05, -.2, -1.55, -2.4, -.8},
                     {.8, .75, .2, .2, .35, .25, .05, -.2, -1.55, -2.4, -.8}});
}

/// Decelerator tables: AALPPE 0 10 40 90 140 170 180 deg, AAMP 0 10; CCAP(I = Mach, J = α).
inline models::Table2 MakeTable2(const std::vector<double>& by_alpha) {
  models::Table2 t;
  t.mach = {0, 10};
  t.alpha = Deg({0, 10, 40, 90, 140, 170, 180});
  for (double c : by_alpha) {
    t.values.push_back(c);  // Mach 0
    t.values.push_back(c);  // Mach 10 (printed equal)
  }
  return t;
}
inline models::Table2 SampleCap() { return MakeTable2({.55, .5, .3, .1, -.3, -.5, -.55}); }
inline models::Table2 SampleCnp() { return MakeTable2({0, .05, .32, 1.0, .32, .05, 0}); }
inline models::Table2 SampleCmp() { return MakeTable2({0, -.05, -.32, -1.0, -.32, -.05, 0}); }

}  // namespace drogue::core::testing
