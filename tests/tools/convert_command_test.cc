// Tests tools/drogue/convert_command.h: `drogue convert` both ways, and its failure exit code
// with a message naming the field.
#include "tools/drogue/convert_command.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "tests/core/io/case_compare.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

const std::string kSampleDeck = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";

std::string Temp(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_convert_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int Convert(std::vector<std::string> args) {
  CLI::App app;
  ConvertOptions options;
  RegisterConvertCommand(app, options);
  args.insert(args.begin(), "convert");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  return RunConvertCommand(options);
}

TEST(ConvertCommand, DeckToTomlAndBack) {
  const std::string toml = Temp("sample.toml");
  const std::string deck = Temp("sample.deck");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Convert({kSampleDeck, "-o", toml, "--tables-csv"}), 0);
  ASSERT_EQ(Convert({toml, "-o", deck}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("wrote " + toml), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(Temp("sample_tables/CCA.csv")));
  EXPECT_EQ(ReadText(deck), ReadText(kSampleDeck));
  core::io::testing::ExpectSameCase(core::io::ReadCase(toml), core::io::ReadCase(kSampleDeck));
}

TEST(ConvertCommand, BrokenInputFailsNamingTheField) {
  std::string text = ReadText(kSampleDeck);
  text.replace(text.find("   163300."), 10, "      -5. ");
  const std::string broken = Temp("broken.deck");
  std::ofstream(broken) << text;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Convert({broken, "-o", Temp("never.toml")}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("item z, field 1: WT = -5 must be positive"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Temp("never.toml")));
}

TEST(ConvertCommand, IncompleteTomlFailsNamingTheSection) {
  const std::string toml = Temp("incomplete.toml");
  std::ofstream(toml) << "title = \"x\"\nunits = \"metric\"\n";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Convert({toml, "-o", Temp("incomplete.deck")}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("forebody is missing"), std::string::npos) << err;
}

}  // namespace
}  // namespace drogue::tools
