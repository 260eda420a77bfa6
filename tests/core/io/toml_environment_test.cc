// Tests core/io/toml_environment.h through ParseTomlCase: the [environment] keys (atmosphere,
// atmosphere_table, [environment.wind]), their checks, the TOML round trip, and the deck
// writer's refusal.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/io/deck.h"
#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "tests/core/io/case_compare.h"

using drogue::core::models::AtmosphereModel;
using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::models::WindModel;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;

const std::string kSampleToml = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml";
constexpr double kFt = units::kMetrePerFoot;
/// SI ↔ case units: one multiplication and one division by the same factor.
constexpr double kUnitRoundTripRel = 1e-14;

std::string SampleText() {
  std::ifstream in(kSampleToml, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A folder of its own for the CSV tables (CTest runs tests in parallel), with a copy of the
/// sample's aerodynamic tables, which the sample case names relative to its folder.
std::string Dir() {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_toml_environment_test";
  const fs::path tables = dir / "sample_54ft_drogue_tables";
  if (!fs::exists(tables)) {
    fs::create_directories(dir);
    fs::copy(fs::path(kSampleToml).parent_path() / "sample_54ft_drogue_tables", tables);
  }
  return dir.string();
}

void WriteFile(const std::string& name, const std::string& text) {
  std::ofstream(Dir() + "/" + name, std::ios::binary) << text;
}

/// The sample case (english units) with `environment` appended.
Case Parse(const std::string& environment) {
  return ParseTomlCase(SampleText() + "\n" + environment, Dir(), "env.toml");
}

void ExpectError(const std::string& environment, std::initializer_list<const char*> parts) {
  testing::ExpectInputError([&] { Parse(environment); }, parts);
}

TEST(TomlEnvironment, AbsentIsThe1962AtmosphereAndStillAir) {
  const Case c = Parse("");
  EXPECT_EQ(c.atmosphere.model, AtmosphereModel::k1962);
  EXPECT_EQ(c.wind.model, WindModel::kNone);
  EXPECT_EQ(Parse("[environment]\natmosphere = \"1962\"\n").atmosphere.model, AtmosphereModel::k1962);
  // A default environment writes nothing: the TOML of every existing case is unchanged.
  EXPECT_EQ(WriteTomlCase(c).toml.find("[environment]"), std::string::npos);
}

TEST(TomlEnvironment, The1976AtmosphereAndASteadyWindInCaseUnits) {
  const Case c = Parse(
      "[environment]\natmosphere = \"1976\"\n[environment.wind]\nmodel = \"steady\"\n"
      "velocity = [0.0, -20.0, 1.0]\n");
  EXPECT_EQ(c.atmosphere.model, AtmosphereModel::k1976);
  EXPECT_EQ(c.wind.model, WindModel::kSteady);
  EXPECT_NEAR(c.wind.velocity[1], -20.0 * kFt, 20.0 * kFt * kUnitRoundTripRel);
  EXPECT_NEAR(c.wind.velocity[2], kFt, kFt * kUnitRoundTripRel);
  testing::ExpectSameCase(ParseTomlCase(WriteTomlCase(c).toml, Dir()), c, kUnitRoundTripRel);
}

TEST(TomlEnvironment, ShearGradientIsVelocityPerLength) {
  const Case c = Parse(
      "[environment.wind]\nmodel = \"shear\"\nvelocity = [0, -70, 0]\naltitude = 30000\n"
      "gradient = [0, -0.003, 0]\n");
  EXPECT_EQ(c.wind.model, WindModel::kShear);
  EXPECT_NEAR(c.wind.altitude, 30000.0 * kFt, 30000.0 * kFt * kUnitRoundTripRel);
  EXPECT_NEAR(c.wind.gradient[1], -0.003, 0.003 * kUnitRoundTripRel);  // (ft/s)/ft = 1/s
  testing::ExpectSameCase(ParseTomlCase(WriteTomlCase(c).toml, Dir()), c, kUnitRoundTripRel);
}

TEST(TomlEnvironment, TablesFromCsvAndInline) {
  WriteFile("air.csv", "# altitude, T [K], p, rho, a\n0, 288.15, 2116.2, 0.0023769, 1116.4\n"
                       "10000, 268.34, 1455.6, 0.0017556, 1077.4\n");
  WriteFile("wind.csv", "0, 0, 0, 0\n10000, 0, -30, 0\n");
  const Case c = Parse(
      "[environment]\natmosphere = \"table\"\natmosphere_table = \"air.csv\"\n"
      "[environment.wind]\nmodel = \"table\"\ntable = \"wind.csv\"\n");
  ASSERT_EQ(c.atmosphere.altitude.size(), 2u);
  EXPECT_EQ(c.atmosphere.table_name, "air.csv");
  EXPECT_NEAR(c.atmosphere.altitude[1], 10000.0 * kFt, 1e-9);
  EXPECT_EQ(c.atmosphere.temperature[1], 268.34);  // kelvin in either unit system
  const double slug_ft3 = units::kKilogramPerSlug / (kFt * kFt * kFt);
  EXPECT_NEAR(c.atmosphere.density[0], 0.0023769 * slug_ft3, 1e-12);
  ASSERT_EQ(c.wind.table_velocity.size(), 2u);
  EXPECT_NEAR(c.wind.table_velocity[1][1], -30.0 * kFt, 1e-12);
  // Written inline, read back the same.
  testing::ExpectSameCase(ParseTomlCase(WriteTomlCase(c).toml, Dir()), c, kUnitRoundTripRel);
}

TEST(TomlEnvironment, BadValuesNameTheKeyAndTheValue) {
  ExpectError("[environment]\natmosphere = \"1975\"\n",
              {"env.toml", "environment.atmosphere = \"1975\" must be \"1962\", \"1976\" or \"table\""});
  ExpectError("[environment]\natmosphere_table = \"air.csv\"\n",
              {"environment.atmosphere_table is not used unless atmosphere = \"table\""});
  ExpectError("[environment]\natmosphere = \"table\"\n", {"environment.atmosphere_table is missing"});
  ExpectError("[environment]\natmsphere = \"1976\"\n", {"environment.atmsphere is not a known key"});
  ExpectError("[environment.wind]\nmodel = \"gusty\"\n",
              {"environment.wind.model = \"gusty\" must be \"steady\", \"shear\" or \"table\""});
  ExpectError("[environment.wind]\nmodel = \"steady\"\nvelocity = [1, 2]\n",
              {"environment.wind.velocity has 2 entries; expected 3"});
  ExpectError("[environment.wind]\nmodel = \"steady\"\nvelocity = [1, nan, 0]\n",
              {"environment.wind.velocity[2] = nan is not a finite number"});
  ExpectError("[environment.wind]\nmodel = \"steady\"\nvelocity = [1, 0, 0]\ngradient = [0, 0, 0]\n",
              {"environment.wind.gradient is not used with model = \"steady\""});
  ExpectError("[environment.wind]\nmodel = \"shear\"\nvelocity = [1, 0, 0]\ngradient = [0, 0, 0]\n",
              {"environment.wind.altitude is missing"});
  ExpectError("[environment.wind]\nmodel = \"table\"\ntable = [[0, 1, 2, 3]]\n",
              {"environment.wind.table has 1 rows; a table needs at least 2"});
}

TEST(TomlEnvironment, BadTablesNameTheRowAndTheFile) {
  WriteFile("down.csv", "0, 288, 2116, 0.00237, 1116\n-100, 288, 2116, 0.00237, 1116\n");
  ExpectError("[environment]\natmosphere = \"table\"\natmosphere_table = \"down.csv\"\n",
              {"environment.atmosphere_table: down.csv line 2: altitude -100 after 0 is not strictly increasing"});
  WriteFile("negative.csv", "0, 288, 2116, -0.00237, 1116\n100, 288, 2116, 0.00237, 1116\n");
  ExpectError("[environment]\natmosphere = \"table\"\natmosphere_table = \"negative.csv\"\n",
              {"environment.atmosphere_table: row 1: density = -0.00237 must be positive"});
  WriteFile("short.csv", "0, 288, 2116, 0.00237\n100, 288, 2116, 0.00237\n");
  ExpectError("[environment]\natmosphere = \"table\"\natmosphere_table = \"short.csv\"\n",
              {"short.csv line 1 has 4 values, expected 5"});
  WriteFile("nan.csv", "0, 0, nan, 0\n100, 0, 0, 0\n");
  ExpectError("[environment.wind]\nmodel = \"table\"\ntable = \"nan.csv\"\n",
              {"environment.wind.table: nan.csv line 1, column 3: 'nan' is not a finite number"});
  // Table paths resolve and are refused as every table file of a case.
  ExpectError("[environment.wind]\nmodel = \"table\"\ntable = \"/etc/passwd\"\n",
              {"environment.wind.table = \"/etc/passwd\": refused"});
  ExpectError("[environment.wind]\nmodel = \"table\"\ntable = \"missing.csv\"\n",
              {"environment.wind.table = \"missing.csv\""});
}

TEST(TomlEnvironment, ADeckCannotExpressThemAndSaysWhich) {
  const auto deck_error = [](const Case& c) {
    try {
      WriteDeck({c});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NO_THROW(WriteDeck({Parse("[environment]\natmosphere = \"1962\"\n")}));
  EXPECT_NE(deck_error(Parse("[environment]\natmosphere = \"1976\"\n")).find("environment.atmosphere = \"1976\""),
            std::string::npos);
  const std::string m = deck_error(Parse("[environment.wind]\nmodel = \"steady\"\nvelocity = [1, 0, 0]\n"));
  EXPECT_NE(m.find("environment.wind.model = \"steady\""), std::string::npos) << m;
  EXPECT_NE(m.find("a 1974 deck has the 1962 atmosphere and no wind"), std::string::npos) << m;
}

}  // namespace
}  // namespace drogue::core::io
