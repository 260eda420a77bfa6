#pragma once
// Test helper: field-by-field comparison of two Cases (scalars through the shared field
// table, then options, tables and arrays), naming the first differing quantity.

#include <cmath>
#include <functional>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "core/models/case.h"
#include "core/io/case_fields.h"
#include "core/models/error.h"

namespace drogue::core::io::testing {

inline bool Near(double a, double b, double rel) {
  return a == b || std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

inline void ExpectSameVector(const std::vector<double>& a, const std::vector<double>& b,
                             const std::string& what, double rel) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(Near(a[i], b[i], rel)) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
  }
}

inline void ExpectSameTable(const models::Table3& a, const models::Table3& b, const std::string& what, double rel) {
  ExpectSameVector(a.roll, b.roll, what + ".roll", rel);
  ExpectSameVector(a.alpha, b.alpha, what + ".alpha", rel);
  ExpectSameVector(a.mach, b.mach, what + ".mach", rel);
  ExpectSameVector(a.values, b.values, what + ".values", rel);
}

inline void ExpectSameTable(const models::Table2& a, const models::Table2& b, const std::string& what, double rel) {
  ExpectSameVector(a.alpha, b.alpha, what + ".alpha", rel);
  ExpectSameVector(a.mach, b.mach, what + ".mach", rel);
  ExpectSameVector(a.values, b.values, what + ".values", rel);
}

template <std::size_t N>
std::vector<double> Vec(const std::array<double, N>& a) { return {a.begin(), a.end()}; }

/// Expects `a` and `b` to be the same case; `rel` 0 demands bit-identical numbers.
inline void ExpectSameCase(const models::Case& a_in, const models::Case& b_in, double rel = 0.0) {
  models::Case a = a_in, b = b_in;  // accessors take Case&
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.units, b.units);
  EXPECT_EQ(a.print_tables, b.print_tables);
  EXPECT_EQ(a.plot, b.plot);
  EXPECT_EQ(a.forebody.general, b.forebody.general);
  ASSERT_EQ(a.forebody_aero.has_value(), b.forebody_aero.has_value());
  ASSERT_EQ(a.decelerator.has_value(), b.decelerator.has_value());
  for (const ScalarField& f : ScalarFields()) {
    if (f.section == Section::kForebodyAero && !a.forebody_aero) continue;
    if ((f.section == Section::kDecelerator || f.section == Section::kTether ||
         f.section == Section::kInflation || f.section == Section::kInitialDecel) && !a.decelerator) continue;
    EXPECT_TRUE(Near(*f.ref(a), *f.ref(b), rel)) << f.name << ": " << *f.ref(a) << " vs " << *f.ref(b);
  }
  if (a.forebody_aero) {
    const models::ForebodyAeroData& x = *a.forebody_aero;
    const models::ForebodyAeroData& y = *b.forebody_aero;
    EXPECT_EQ(x.symmetric, y.symmetric);
    EXPECT_EQ(x.tabulated_damping, y.tabulated_damping);
    ExpectSameTable(x.ca, y.ca, "CCA", rel);
    ExpectSameTable(x.cn, y.cn, "CCN", rel);
    ExpectSameTable(x.clm, y.clm, "CCLM", rel);
    ExpectSameTable(x.cy, y.cy, "CCY", rel);
    ExpectSameTable(x.cll, y.cll, "CCLL", rel);
    ExpectSameTable(x.cln, y.cln, "CCLN", rel);
    ExpectSameTable(x.cllp_table, y.cllp_table, "CCLLP", rel);
    ExpectSameTable(x.clmq_table, y.clmq_table, "CCLMQ", rel);
    ExpectSameTable(x.clnr_table, y.clnr_table, "CCLNR", rel);
  }
  if (a.decelerator) {
    const models::Case::Decelerator& p = *a.decelerator;
    const models::Case::Decelerator& q = *b.decelerator;
    EXPECT_EQ(p.body.added_mass, q.body.added_mass);
    EXPECT_EQ(p.inflation.automatic, q.inflation.automatic);
    ASSERT_EQ(p.aero.has_value(), q.aero.has_value());
    if (p.aero) {
      ExpectSameTable(p.aero->cap, q.aero->cap, "CCAP", rel);
      ExpectSameTable(p.aero->cnp, q.aero->cnp, "CCNP", rel);
      ExpectSameTable(p.aero->cmp, q.aero->cmp, "CCMP", rel);
    }
    ExpectSameVector(Vec(p.tether.ps), Vec(q.tether.ps), "PS", rel);
    ExpectSameVector(Vec(p.tether.pt), Vec(q.tether.pt), "PT", rel);
    ExpectSameVector(Vec(p.tether.epl), Vec(q.tether.epl), "EPL", rel);
    ExpectSameVector(Vec(p.tether.ept), Vec(q.tether.ept), "EPT", rel);
    ASSERT_EQ(p.tether.constant.has_value(), q.tether.constant.has_value());
    if (p.tether.constant) {
      EXPECT_TRUE(Near(p.tether.constant->stiffness, q.tether.constant->stiffness, rel)) << "KS";
      EXPECT_TRUE(Near(p.tether.constant->damping, q.tether.constant->damping, rel)) << "CS";
    }
    ExpectSameVector(Vec(p.inflation.ttip), Vec(q.inflation.ttip), "TTIP", rel);
    ExpectSameVector(Vec(p.inflation.ssp), Vec(q.inflation.ssp), "SSP", rel);
  }
  EXPECT_EQ(a.control.automatic_step, b.control.automatic_step);
  // The environment (TOML [environment]).
  EXPECT_EQ(a.atmosphere.model, b.atmosphere.model);
  ExpectSameVector(a.atmosphere.altitude, b.atmosphere.altitude, "atmosphere altitude", rel);
  ExpectSameVector(a.atmosphere.temperature, b.atmosphere.temperature, "temperature", rel);
  ExpectSameVector(a.atmosphere.pressure, b.atmosphere.pressure, "pressure", rel);
  ExpectSameVector(a.atmosphere.density, b.atmosphere.density, "density", rel);
  ExpectSameVector(a.atmosphere.speed_of_sound, b.atmosphere.speed_of_sound, "speed of sound", rel);
  EXPECT_EQ(a.wind.model, b.wind.model);
  ExpectSameVector(Vec(a.wind.velocity), Vec(b.wind.velocity), "wind velocity", rel);
  EXPECT_TRUE(Near(a.wind.altitude, b.wind.altitude, rel)) << "wind altitude";
  ExpectSameVector(Vec(a.wind.gradient), Vec(b.wind.gradient), "wind gradient", rel);
  ExpectSameVector(a.wind.table_altitude, b.wind.table_altitude, "wind table altitude", rel);
  ASSERT_EQ(a.wind.table_velocity.size(), b.wind.table_velocity.size());
  for (std::size_t i = 0; i < a.wind.table_velocity.size(); ++i) {
    ExpectSameVector(Vec(a.wind.table_velocity[i]), Vec(b.wind.table_velocity[i]), "wind table", rel);
  }
}

/// Expects `f` to throw InputError with every one of `parts` in its message.
inline void ExpectInputError(const std::function<void()>& f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one mentioning " << *parts.begin();
  } catch (const models::InputError& e) {
    const std::string message = e.what();
    for (const char* part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

}  // namespace drogue::core::io::testing
