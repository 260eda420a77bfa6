// Tests core/models/environment.h: the atmosphere choice, the tabulated atmosphere, the wind
// models and the air-relative velocity.
#include "core/models/environment.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "core/models/error.h"

using drogue::core::models::AtmosphereModel;
using drogue::core::models::AtmosphereSample;
using drogue::core::models::CalcAtmosphere1962;
using drogue::core::models::CalcAtmosphere1976;
using drogue::core::models::Environment;
using drogue::core::models::RunError;
using drogue::core::models::WindModel;

namespace drogue::core {
namespace {

Environment WithAtmosphereTable() {
  Environment e;
  e.atmosphere.model = AtmosphereModel::kTable;
  e.atmosphere.table_name = "air.csv";
  e.atmosphere.altitude = {0.0, 1000.0, 3000.0};
  e.atmosphere.temperature = {288.0, 282.0, 270.0};
  e.atmosphere.pressure = {101000.0, 90000.0, 70000.0};
  e.atmosphere.density = {1.2, 1.1, 0.9};
  e.atmosphere.speed_of_sound = {340.0, 337.0, 330.0};
  return e;
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

TEST(Environment, DefaultIsThe1962AtmosphereAndStillAir) {
  const Environment e;
  for (double z : {0.0, 5000.0, 20000.0}) {
    const AtmosphereSample<double> a = e.Atmosphere(z), b = CalcAtmosphere1962(z);
    EXPECT_EQ(a.density, b.density);  // the same call: bit for bit
    EXPECT_EQ(a.speed_of_sound, b.speed_of_sound);
  }
  EXPECT_FALSE(e.has_wind());
  const Eigen::Vector3d v(1.0, -2.0, 3.0);
  EXPECT_EQ(e.AirRelative(v, 100.0), v);
}

TEST(Environment, The1976Choice) {
  Environment e;
  e.atmosphere.model = AtmosphereModel::k1976;
  EXPECT_EQ(e.Atmosphere(60000.0).density, CalcAtmosphere1976(60000.0).density);
  EXPECT_NE(e.Atmosphere(60000.0).density, CalcAtmosphere1962(60000.0).density);
}

TEST(Environment, TableIsLinearBetweenRowsAndExactAtThem) {
  const Environment e = WithAtmosphereTable();
  EXPECT_EQ(e.Atmosphere(1000.0).density, 1.1);
  EXPECT_EQ(e.Atmosphere(3000.0).temperature, 270.0);
  const AtmosphereSample<double> mid = e.Atmosphere(2000.0);
  constexpr double kRoundingRel = 1e-15;  // one interpolation: a few ε
  EXPECT_NEAR(mid.temperature, 276.0, 276.0 * kRoundingRel);
  EXPECT_NEAR(mid.pressure, 80000.0, 80000.0 * kRoundingRel);
  EXPECT_NEAR(mid.density, 1.0, kRoundingRel);
  EXPECT_NEAR(mid.speed_of_sound, 333.5, 333.5 * kRoundingRel);
  EXPECT_NEAR(e.Atmosphere(250.0).density, 1.175, kRoundingRel);
  // The derivative through a Jet is the segment's slope.
  using Jet = ceres::Jet<double, 1>;
  EXPECT_NEAR(e.Atmosphere(Jet(2000.0, 0)).density.v[0], -0.2 / 2000.0, 1e-18);
}

TEST(Environment, OutsideTheTableNamesTheAltitudeAndTheTable) {
  const Environment e = WithAtmosphereTable();
  const std::string m = MessageOf([&] { e.Atmosphere(3500.0); });
  EXPECT_NE(m.find("atmosphere_table air.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("3500 m"), std::string::npos) << m;
  EXPECT_NE(m.find("[0 m, 3000 m]"), std::string::npos) << m;
  EXPECT_THROW(e.Atmosphere(-0.5), RunError);
  EXPECT_THROW(e.Atmosphere(std::nan("")), RunError);
}

TEST(Environment, SteadyShearAndTableWinds) {
  Environment e;
  e.wind.model = WindModel::kSteady;
  e.wind.velocity = {3.0, -4.0, 0.5};
  EXPECT_TRUE(e.has_wind());
  EXPECT_EQ(e.Wind(1234.0), Eigen::Vector3d(3.0, -4.0, 0.5));
  const Eigen::Vector3d v(10.0, 0.0, -50.0);
  EXPECT_EQ(e.AirRelative(v, 0.0), Eigen::Vector3d(7.0, 4.0, -50.5));

  e.wind.model = WindModel::kShear;
  e.wind.velocity = {0.0, -70.0, 0.0};
  e.wind.altitude = 9000.0;
  e.wind.gradient = {0.0, -0.003, 0.001};
  EXPECT_EQ(e.Wind(9000.0), Eigen::Vector3d(0.0, -70.0, 0.0));
  constexpr double kRounding = 1e-12;  // [m/s] on ~70 m/s
  EXPECT_NEAR(e.Wind(8000.0).y(), -67.0, kRounding);
  EXPECT_NEAR(e.Wind(8000.0).z(), -1.0, kRounding);
  using Jet = ceres::Jet<double, 1>;
  const Eigen::Matrix<Jet, 3, 1> w = e.Wind(Jet(5000.0, 0));
  EXPECT_DOUBLE_EQ(w.y().v[0], -0.003);  // dw/dZ is the gradient

  e.wind.model = WindModel::kTable;
  e.wind.table_name = "wind.csv";
  e.wind.table_altitude = {0.0, 1000.0};
  e.wind.table_velocity = {{0.0, 0.0, 0.0}, {10.0, -20.0, 2.0}};
  EXPECT_NEAR(e.Wind(250.0).x(), 2.5, kRounding);
  EXPECT_NEAR(e.Wind(250.0).y(), -5.0, kRounding);
  EXPECT_NEAR(e.Wind(250.0).z(), 0.5, kRounding);
  const std::string m = MessageOf([&] { e.Wind(1000.5); });
  EXPECT_NE(m.find("wind table wind.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("1000.5 m"), std::string::npos) << m;
}

}  // namespace
}  // namespace drogue::core
