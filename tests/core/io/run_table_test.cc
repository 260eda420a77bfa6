// Tests core/io/run_table.h: a run CSV read by its header with the units file beside it, and
// every malformed input an InputError naming the file (and line and column).
#include "core/io/run_table.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;

std::string Write(const std::string& name, const std::string& csv, const std::string* units) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_run_table_test";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << csv;
  fs::remove(path + ".units");
  if (units != nullptr) std::ofstream(path + ".units") << *units;
  return path;
}

const std::string kUnits = "column,unit\nT,s\nX,ft\nFROZEN,\n";

/// The InputError message of reading `path` ("" when it reads).
std::string ErrorOf(const std::string& path) {
  try {
    ReadRunTable(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunTable, ReadsColumnsByHeaderWithUnits) {
  const std::string path = Write("ok.csv", "X,T,FROZEN\r\n1.5,0,0\r\n-2e3,0.1,\r\n", &kUnits);
  const RunTable t = ReadRunTable(path);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.Column("T"), (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(t.Column("X"), (std::vector<double>{1.5, -2000.0}));
  EXPECT_EQ(t.Unit("X"), "ft");
  EXPECT_EQ(t.Unit("FROZEN"), "");
  EXPECT_EQ(t.Column("FROZEN")[0], 0.0);
  EXPECT_TRUE(std::isnan(t.Column("FROZEN")[1]));  // an empty field: documented as empty
  EXPECT_TRUE(t.Has("T"));
  EXPECT_FALSE(t.Has("Q0"));
}

TEST(RunTable, AbsentColumnNamesFileAndColumn) {
  const std::string path = Write("absent.csv", "T,X\n0,1\n", &kUnits);
  const RunTable t = ReadRunTable(path);
  try {
    t.Column("Q0");
    FAIL() << "no error for an absent column";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Q0"), std::string::npos) << e.what();
  }
}

TEST(RunTable, BadInputIsAnInputErrorNamingWhere) {
  struct Case {
    const char* name;
    std::string csv;
    bool units;
    std::string expected;  // a part of the message
  };
  const std::string no_t_units = "column,unit\nX,ft\n";
  const Case cases[] = {
      {"empty.csv", "", true, "empty file"},
      {"header_only.csv", "T,X\n", true, "no data row"},
      {"twice.csv", "T,T\n0,0\n", true, "column T appears twice"},
      {"short_row.csv", "T,X\n0,1\n0.1\n", true, ":3: 1 fields, the header has 2"},
      {"not_number.csv", "T,X\n0,1\n0.1,abc\n", true, ":3: column X: 'abc' is not a number"},
      {"trailing.csv", "T,X\n0,1x\n", true, ":2: column X: '1x'"},
      {"no_units.csv", "T,X\n0,1\n", false, "cannot open the units file"},
  };
  for (const Case& c : cases) {
    const std::string path = Write(c.name, c.csv, c.units ? &kUnits : nullptr);
    const std::string message = ErrorOf(path);
    EXPECT_NE(message.find(path), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
  }
  const std::string lacking = Write("lacking.csv", "T,X\n0,1\n", &no_t_units);
  EXPECT_NE(ErrorOf(lacking).find("no unit for column T"), std::string::npos) << ErrorOf(lacking);
  EXPECT_NE(ErrorOf("/nonexistent/run.csv").find("/nonexistent/run.csv: cannot open"),
            std::string::npos);
}

TEST(RunTable, FileTextInMessagesIsABoundedExcerpt) {
  // Issue 24. Was: a field, a column name or a unit reached the message raw and whole
  // (terminal escapes, NUL, a 10 MB line), and a unit that is not UTF-8 was accepted, to
  // fail later as a json type_error (exit 1).
  const std::string field = "\x1b[2J" + std::string(100000, '9') + std::string(1, '\0') + "x";
  std::string message = ErrorOf(Write("long_field.csv", "T,X\n0," + field + "\n", &kUnits));
  EXPECT_NE(message.find(":2: column X: '\\x1B[2J9999"), std::string::npos) << message.substr(0, 200);
  // The path, the place and a 40-character excerpt: 300 bytes is far beyond them.
  EXPECT_LT(message.size(), 300u) << message.substr(0, 200);
  const std::string bad_unit = "column,unit\nT,s\nX,f\xfft\n";
  const std::string path = Write("bad_unit.csv", "T,X\n0,1\n", &bad_unit);
  message = ErrorOf(path);
  EXPECT_NE(message.find(path + ".units:3: the unit of column X is 'f\\xFFt'"), std::string::npos)
      << message;
  const std::string control_unit = "column,unit\nT,s\x1b[0m\nX,ft\n";
  EXPECT_NE(ErrorOf(Write("control_unit.csv", "T,X\n0,1\n", &control_unit)).find(".units:2: "),
            std::string::npos);
}

}  // namespace
}  // namespace drogue::core::io
