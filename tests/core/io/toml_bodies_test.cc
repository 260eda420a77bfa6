// Tests the TOML keys of bodies given directly (core/io/toml_bodies.h) and of [environment]
// gravity (core/io/toml_gravity.h): values read in SI, each check's message naming the key
// and value, the TOML round trip, and the deck writer's refusal naming the key.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/core/io/tethered_pair_text.h"

#include "core/io/deck.h"
#include "core/io/read_case.h"
#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::Case;
using drogue::core::models::DirectBodyData;
using drogue::core::models::GravityData;
using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;

using test::kPairPath;
using test::PairText;
using test::With;

/// The InputError message of parsing `text` ("" when it parses).
std::string Error(const std::string& text, const std::string& dir = ".") {
  try {
    ParseTomlCase(text, dir, "case.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TomlBodies, BenchmarkPairReadsInSi) {
  const Case c = ReadCase(kPairPath);
  ASSERT_TRUE(c.bodies.forebody && c.bodies.decelerator && c.decelerator);
  const DirectBodyData& f = *c.bodies.forebody;
  const DirectBodyData& d = *c.bodies.decelerator;
  EXPECT_EQ(f.mass, 65000.0);
  EXPECT_EQ(f.I_Bcm_B[1][1], 11577000.0);
  EXPECT_EQ(f.p_BoBt_B[0], 25.5);
  EXPECT_EQ(d.p_BoBt_B[0], 19.5);
  EXPECT_EQ(f.initial.p_IBcm_I[2], 3000.0);
  EXPECT_EQ(d.initial.v_IBcm_I[2], -165.0);
  // The degree values were chosen so that the conversion gives the rad/s exactly.
  EXPECT_EQ(f.initial.w_IB_B[0], 0.05);
  EXPECT_EQ(f.initial.w_IB_B[2], -0.03);
  EXPECT_EQ(d.initial.w_IB_B[0], 0.2);
  constexpr double kNormalizedRounding = 2.3e-16;  // one ulp near √½ from q/|q|
  EXPECT_NEAR(d.initial.q_IB[2], std::sqrt(0.5), kNormalizedRounding);
  EXPECT_FALSE(c.bodies.decelerator_drag_area.has_value());
  ASSERT_TRUE(c.decelerator->tether.constant);
  EXPECT_EQ(c.decelerator->tether.constant->stiffness, 1.5e6);
  EXPECT_EQ(c.decelerator->tether.constant->damping, 1e4);
  EXPECT_EQ(c.decelerator->tether.lto, 2.0);
  EXPECT_EQ(c.gravity.law, GravityData::Law::kConstant);
  EXPECT_EQ(c.gravity.g, 9.81);
}

TEST(TomlBodies, InertiaChecksNameKeyAndValue) {
  const std::string diag = "inertia = [[2400.0, 0.0, 0.0], [0.0, 51000.0, 0.0], [0.0, 0.0, 51000.0]]";
  std::string e = Error(With(diag, "inertia = [[2400.0, 5.0, 0.0], [0.0, 51000.0, 0.0], [0.0, 0.0, 51000.0]]"));
  EXPECT_NE(e.find("decelerator.inertia"), std::string::npos) << e;
  EXPECT_NE(e.find("not symmetric: inertia[1][2] = 5 but inertia[2][1] = 0"), std::string::npos) << e;
  e = Error(With(diag, "inertia = [[2400.0, 0.0, 0.0], [0.0, -51000.0, 0.0], [0.0, 0.0, 51000.0]]"));
  EXPECT_NE(e.find("decelerator.inertia = [[2400, 0, 0], [0, -51000, 0], [0, 0, 51000]] is not positive definite"),
            std::string::npos) << e;
  e = Error(With(diag, "inertia = [[2400.0, 0.0, 0.0], [0.0, 51000.0, 0.0], [0.0, 0.0, 60000.0]]"));
  EXPECT_NE(e.find("largest exceeds the sum of the others"), std::string::npos) << e;
  e = Error(With(diag, "inertia = [[2400.0, 0.0], [0.0, 51000.0, 0.0], [0.0, 0.0, 51000.0]]"));
  EXPECT_NE(e.find("decelerator.inertia[1] has 2 entries, expected 3"), std::string::npos) << e;
  e = Error(With("mass = 400.0", "mass = 0.0"));
  EXPECT_NE(e.find("decelerator.mass = 0 must be positive"), std::string::npos) << e;
}

TEST(TomlBodies, QuaternionMustBeUnitAndAlone) {
  const std::string q = "quaternion = [0.70710678118654757, 0.0, 0.70710678118654757, 0.0]";
  std::string e = Error(With(q, "quaternion = [0.70710678118654757, 0.0, 0.8, 0.0]"));
  EXPECT_NE(e.find("decelerator.initial.quaternion = [0.7071067811865476, 0, 0.8, 0] has norm 1.067"),
            std::string::npos) << e;
  e = Error(With(q, q + "\neuler = [0.0, -90.0, 0.0]"));
  EXPECT_NE(e.find("decelerator.initial.quaternion and decelerator.initial.euler are both given"),
            std::string::npos) << e;
  // Within the stated tolerance: accepted and normalized.
  const Case c = ParseTomlCase(With(q, "quaternion = [0.7071068, 0.0, 0.7071068, 0.0]"), ".");
  const auto& qn = c.bodies.decelerator->initial.q_IB;
  constexpr double kUnitRounding = 4e-16;
  EXPECT_NEAR(qn[0] * qn[0] + qn[2] * qn[2], 1.0, kUnitRounding);
}

TEST(TomlBodies, EulerAnglesGiveThe1974Attitude) {
  // THEE = 90°: body x up, the forebody's quaternion of the benchmark, (√½, 0, −√½, 0)
  // up to sign: the 1974 sequence's [C]ᵀ.
  const Case c = ParseTomlCase(
      With("quaternion = [0.70710678118654757, 0.0, -0.70710678118654757, 0.0]", "euler = [0.0, 90.0, 0.0]"), ".");
  const auto& q = c.bodies.forebody->initial.q_IB;
  const double sign = q[0] > 0 ? 1.0 : -1.0;
  constexpr double kTrigRounding = 1e-15;  // cos(π/2) ≈ 6e-17 and the matrix-to-quaternion path
  EXPECT_NEAR(sign * q[0], std::sqrt(0.5), kTrigRounding);
  EXPECT_NEAR(sign * q[2], -std::sqrt(0.5), kTrigRounding);
  EXPECT_NEAR(q[1], 0.0, kTrigRounding);
  ASSERT_TRUE(c.bodies.forebody->initial.euler);
  EXPECT_NEAR((*c.bodies.forebody->initial.euler)[1], units::kPi / 2, kTrigRounding);
}

TEST(TomlBodies, MixingDirectAnd1974KeysNamesBoth) {
  std::string e = Error(With("mass = 65000.0", "mass = 65000.0\nWT = 1000.0"));
  EXPECT_NE(e.find("forebody.WT and forebody.mass are both given"), std::string::npos) << e;
  e = Error(With("mass = 400.0", "mass = 400.0\nLS = 30.0"));
  EXPECT_NE(e.find("decelerator.LS and decelerator.mass are both given"), std::string::npos) << e;
  // A direct decelerator needs the constant tether and no DLTO, no [inflation].
  e = Error(With("LTO = 2.0", "LTO = 2.0\nDLTO = 0.5"));
  EXPECT_NE(e.find("tether.DLTO is not used with a decelerator given directly"), std::string::npos) << e;
  e = Error(With("CS = 10000.0  # [N*s/m] c", ""));
  EXPECT_NE(e.find("tether.CS is missing"), std::string::npos) << e;
  e = Error(PairText() + "\n[inflation]\nOPSP = false\n");
  EXPECT_NE(e.find("inflation is given but the decelerator is given directly"), std::string::npos) << e;
  // The forebody's 1974 initial keys are refused when it has its own.
  e = Error(PairText() + "\n[initial]\nX = 0.0\n");
  EXPECT_NE(e.find("initial.X is not used with the forebody given directly"), std::string::npos) << e;
  e = Error(With("[forebody.initial]", "[forebody.start]"));
  EXPECT_NE(e.find("forebody.initial is missing"), std::string::npos) << e;
  e = Error(With("OPDT = false\nDT1 = 0.001  # [s] RK4 step",
                 "OPDT = true\nGLOAD = 3.0\nFSULT = 1.4\nAERATO = 1.0"));
  EXPECT_NE(e.find("control.OPDT = true needs the 1974 items"), std::string::npos) << e;
}

TEST(TomlBodies, RoundTripsThroughTheWriter) {
  Case c = ReadCase(kPairPath);
  c.bodies.decelerator_drag_area = 12.5;
  c.bodies.decelerator->initial.euler = std::array<double, 3>{0.1, 0.2, 0.3};
  const TomlOutput out = WriteTomlCase(c);
  const Case back = ParseTomlCase(out.toml, ".");
  // 15 written digits; the degree conversions of rates and angles add one rounding each.
  constexpr double kRelative = 1e-14;
  const auto near = [&](double a, double b) { EXPECT_NEAR(a, b, kRelative * std::max(1.0, std::abs(b))); };
  near(back.bodies.forebody->mass, c.bodies.forebody->mass);
  for (int i = 0; i < 3; ++i) {
    near(back.bodies.forebody->initial.w_IB_B[i], c.bodies.forebody->initial.w_IB_B[i]);
    near(back.bodies.decelerator->p_BoBt_B[i], c.bodies.decelerator->p_BoBt_B[i]);
    near((*back.bodies.decelerator->initial.euler)[i], (*c.bodies.decelerator->initial.euler)[i]);
    for (int j = 0; j < 3; ++j) near(back.bodies.decelerator->I_Bcm_B[i][j], c.bodies.decelerator->I_Bcm_B[i][j]);
  }
  near(*back.bodies.decelerator_drag_area, 12.5);
  EXPECT_EQ(back.gravity.law, GravityData::Law::kConstant);
  near(back.gravity.g, 9.81);
}

TEST(TomlBodies, DeckWriterNamesWhatItCannotExpress) {
  const Case c = ReadCase(kPairPath);
  try {
    WriteDeck({c});
    FAIL() << "a direct forebody was written to a deck";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("forebody.mass"), std::string::npos) << e.what();
  }
  Case sample = ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck");
  sample.gravity.law = GravityData::Law::kConstant;
  sample.gravity.g = 9.81;
  try {
    WriteDeck({sample});
    FAIL() << "constant gravity was written to a deck";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("environment.gravity = \"constant\""), std::string::npos) << e.what();
  }
}

TEST(TomlGravity, ConstantInCaseUnitsAndItsChecks) {
  const std::string g = "g = 9.81  # [m/s2]";
  std::string text = With(g, "g = 32.2");
  text = With("units = \"metric\"", "units = \"english\"", text);
  EXPECT_EQ(ParseTomlCase(text, ".").gravity.g, 32.2 * units::kMetrePerFoot);
  EXPECT_NE(Error(With(g, "g = -9.81")).find("environment.g = -9.81 must be positive"), std::string::npos);
  EXPECT_NE(Error(With(g, "")).find("environment.g is missing"), std::string::npos);
  EXPECT_NE(Error(With("gravity = \"constant\"", "gravity = \"flat\"")).find("environment.gravity = \"flat\" must be"),
            std::string::npos);
  EXPECT_NE(Error(With("gravity = \"constant\"", "gravity = \"inverse-square\"")).find("environment.g is not used"),
            std::string::npos);
  // Absent: the 1974 law.
  EXPECT_EQ(ParseTomlCase(With("[environment]\ngravity = \"constant\"\n" + g, ""), ".").gravity.law,
            GravityData::Law::kInverseSquare);
}

TEST(TomlGravity, TableFromCsvAndItsChecks) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_toml_gravity_test";
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
  };
  write("g.csv", "# altitude, g\n0, 9.8\n10000, 9.77\n");
  write("bad.csv", "0, 9.8\n0, 9.77\n");
  write("neg.csv", "0, 9.8\n10, -1\n");
  const std::string law = "gravity = \"constant\"\ng = 9.81  # [m/s2]";
  const Case c = ParseTomlCase(With(law, "gravity = \"table\"\ngravity_table = \"g.csv\""), dir.string());
  ASSERT_EQ(c.gravity.law, GravityData::Law::kTable);
  EXPECT_EQ(c.gravity.altitude, (std::vector<double>{0.0, 10000.0}));
  EXPECT_EQ(c.gravity.g_table, (std::vector<double>{9.8, 9.77}));
  std::string e = Error(With(law, "gravity = \"table\"\ngravity_table = \"bad.csv\""), dir.string());
  EXPECT_NE(e.find("environment.gravity_table: bad.csv line 2: altitude 0 is not above"), std::string::npos) << e;
  e = Error(With(law, "gravity = \"table\"\ngravity_table = \"neg.csv\""), dir.string());
  EXPECT_NE(e.find("g = -1 must be positive"), std::string::npos) << e;
  // Written back: the same file name with its rows.
  const TomlOutput out = WriteTomlCase(c);
  ASSERT_EQ(out.csv_files.size(), 1u);
  EXPECT_EQ(out.csv_files[0].relative_path, "g.csv");
  EXPECT_NE(out.csv_files[0].text.find("10000.0,9.77"), std::string::npos) << out.csv_files[0].text;
}

}  // namespace
}  // namespace drogue::core::io
