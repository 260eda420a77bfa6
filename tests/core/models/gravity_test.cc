// Tests the gravity laws of core/models/gravity.h: the default is the 1974 law bit for bit,
// the constant law is constant, the table interpolates linearly with the exact derivative
// for Jets, and a lookup outside the table throws RunError naming the altitude.
#include "core/models/gravity.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "core/models/error.h"

using drogue::core::models::CalcGravity;
using drogue::core::models::GravityData;
using drogue::core::models::InputError;
using drogue::core::models::RunError;
using drogue::core::models::ValidateGravity;

namespace drogue::core {
namespace {

GravityData Table() {
  GravityData d;
  d.law = GravityData::Law::kTable;
  d.altitude = {0.0, 1000.0, 5000.0};
  d.g_table = {9.8, 9.79, 9.75};
  d.table_file = "g.csv";
  return d;
}

TEST(Gravity, DefaultIsThe1974LawBitForBit) {
  const GravityData d;
  for (const double z : {-100.0, 0.0, 5791.2, 1e5}) EXPECT_EQ(CalcGravity(d, z), CalcGravity(z)) << z;
}

TEST(Gravity, ConstantAndTable) {
  GravityData c;
  c.law = GravityData::Law::kConstant;
  c.g = 9.81;
  EXPECT_EQ(CalcGravity(c, 12345.0), 9.81);
  const GravityData t = Table();
  constexpr double kInterpolationRounding = 1e-14;  // [m/s²]
  EXPECT_NEAR(CalcGravity(t, 500.0), 9.795, kInterpolationRounding);
  EXPECT_NEAR(CalcGravity(t, 3000.0), 9.77, kInterpolationRounding);
  EXPECT_EQ(CalcGravity(t, 5000.0), 9.75);
  using Jet = ceres::Jet<double, 1>;
  const Jet g = CalcGravity(t, Jet(3000.0, 0));
  EXPECT_NEAR(g.v[0], -0.04 / 4000.0, 1e-18);  // the segment's slope [1/s²]
}

TEST(Gravity, OutsideTheTableIsARunError) {
  try {
    CalcGravity(Table(), 5000.5);
    FAIL() << "no error above the table";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("gravity table 'g.csv': altitude Z = 5000.5 m is outside its rows [0, 5000] m"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(CalcGravity(Table(), -0.1), RunError);
}

TEST(Gravity, ValidationNamesTheProblem) {
  GravityData d = Table();
  d.altitude[2] = 1000.0;
  EXPECT_THROW(ValidateGravity(d, ""), InputError);
  d = Table();
  d.g_table[1] = 0.0;
  EXPECT_THROW(ValidateGravity(d, ""), InputError);
  GravityData c;
  c.law = GravityData::Law::kConstant;
  EXPECT_THROW(ValidateGravity(c, ""), InputError);
  EXPECT_NO_THROW(ValidateGravity(Table(), ""));
}

}  // namespace
}  // namespace drogue::core
