// Tests core/io/trajectory_csv.h: the "%.10g" format of every field against hand-written
// lines (derived from printf's %g rule: 10 significant digits, trailing zeros and a bare
// point dropped, exponent form when the decimal exponent is < −4 or ≥ 10, at least two
// exponent digits), NaN as an empty field, the header, the conversion to case units, block
// writing (Flush) and write errors naming the path.
#include "core/io/trajectory_csv.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/models/error.h"

using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::models::RunError;
namespace col = drogue::core::output::col;
using drogue::core::output::kNumColumns;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Temp(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_trajectory_csv_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Line(const OutputRow& row) {
  char buf[kMaxCsvLineChars];
  return std::string(buf, FormatCsvLine(row, buf));
}

OutputRow EmptyRow() {
  OutputRow r;
  r.fill(kNaN);
  return r;
}

/// The expected line: `fields` for the first columns, the rest empty.
std::string Expected(const std::vector<std::string>& fields) {
  std::string s;
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    if (i) s += ',';
    if (i < fields.size()) s += fields[i];
  }
  return s + '\n';
}

TEST(TrajectoryCsv, FieldsArePrintfTenSignificantDigits) {
  OutputRow r = EmptyRow();
  r[0] = 0.01;                  // shortest form: 0.01
  r[1] = 1.0 / 3.0;             // 10 digits: 0.3333333333
  r[2] = 2.0 / 3.0 * 1000.0;    // 666.666666666… rounds up at the 10th digit
  r[3] = -2.5e-5;               // exponent −5 < −4: exponent form, two exponent digits
  r[4] = 1e-4;                  // exponent −4: still fixed
  r[5] = 9999999999.0;          // exponent 9 < 10: fixed, all 10 digits
  r[6] = 12345678901.0;         // exponent 10: exponent form, rounded, trailing 0 dropped
  r[7] = 1e10;                  // exponent form without a fraction
  r[8] = 100.0;                 // no point
  r[9] = -0.0;                  // the sign of zero is printed
  r[10] = 123456.7890123;       // 10 digits, trailing zero of "123456.7890" dropped
  r[11] = 1e-300;
  r[12] = std::numeric_limits<double>::infinity();
  r[13] = 0.5;
  // r[14] NaN: empty
  r[15] = 3.0;
  EXPECT_EQ(Line(r), Expected({"0.01", "0.3333333333", "666.6666667", "-2.5e-05", "0.0001",
                               "9999999999", "1.23456789e+10", "1e+10", "100", "-0", "123456.789",
                               "1e-300", "inf", "0.5", "", "3"}));
}

TEST(TrajectoryCsv, AllEmptyRowIsOnlyCommas) {
  EXPECT_EQ(Line(EmptyRow()), std::string(kNumColumns - 1, ',') + '\n');
}

TEST(TrajectoryCsv, LongestFieldsFitTheLineBound) {
  OutputRow r;
  r.fill(-1.234567891e-308);  // "-1.234567891e-308": the longest %.10g field (17 chars)
  const std::string line = Line(r);
  EXPECT_EQ(line.substr(0, 18), "-1.234567891e-308,");
  EXPECT_LE(line.size(), kMaxCsvLineChars);
}

TEST(TrajectoryCsv, WriterWritesHeaderAndRowsInCaseUnits) {
  const std::string path = Temp("rows.csv");
  OutputRow si = EmptyRow();
  si[col::T] = 0.25;
  si[col::X] = 0.3048 * 1000.0;       // 1000 ft
  si[col::PSIE] = 3.14159265358979323846 / 2.0;  // 90 deg (to 10 digits)
  {
    TrajectoryCsvWriter w(path, units::UnitSystem::kEnglish);
    w.Write(si);
    w.Flush();
    const std::string text = ReadText(path);
    // The header: the 1974 names in report order …
    ASSERT_EQ(text.rfind("T,X,XD,XDD,FX,CA,V,TENS,XP,", 0), 0u) << text.substr(0, 80);
    const std::size_t eol = text.find('\n');
    const std::string tail = ",XPBDI,FROZEN,Q0,Q1,Q2,Q3,QP0,QP1,QP2,QP3";
    EXPECT_EQ(text.substr(eol - tail.size(), tail.size()), tail);
    std::string expected(kNumColumns - 1, ',');
    // … then T, X and PSIE (column 43) in s, ft and deg.
    expected.insert(col::PSIE, "90");
    expected.insert(col::X, "1000");
    expected.insert(col::T, "0.25");
    EXPECT_EQ(text.substr(eol + 1), expected + '\n');
  }
  EXPECT_EQ(ReadText(path + ".units").rfind("column,unit\nT,s\nX,ft\n", 0), 0u);
}

TEST(TrajectoryCsv, RowsReachTheFileOnFlushCloseAndDestruction) {
  const std::string path = Temp("flush.csv");
  OutputRow r = EmptyRow();
  r[col::T] = 1.5;
  const std::string line = Line(r);
  {
    TrajectoryCsvWriter w(path, units::UnitSystem::kMetric);
    w.Write(r);
    // Buffered: one small row is not in the file yet (blocks of kCsvBlockBytes).
    EXPECT_EQ(ReadText(path), "");
    w.Flush();
    const std::string flushed = ReadText(path);
    EXPECT_EQ(flushed.substr(flushed.size() - line.size()), line);
    w.Write(r);
  }  // the destructor writes the second row
  const std::string text = ReadText(path);
  EXPECT_EQ(text.substr(text.size() - 2 * line.size()), line + line);
}

TEST(TrajectoryCsv, FullBlocksAreWrittenAsTheyFill) {
  const std::string path = Temp("blocks.csv");
  OutputRow r = EmptyRow();
  r[col::T] = 1.0 / 3.0;
  const std::string line = Line(r);
  const std::size_t n = 2 * kCsvBlockBytes / line.size() + 1;
  TrajectoryCsvWriter w(path, units::UnitSystem::kMetric);
  for (std::size_t i = 0; i < n; ++i) w.Write(r);
  // At least one whole block is out before any flush, and only whole lines are.
  const std::string partial = ReadText(path);
  EXPECT_GE(partial.size(), kCsvBlockBytes - kMaxCsvLineChars);
  EXPECT_EQ(partial.back(), '\n');
  w.Close();
  const std::string text = ReadText(path);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), n + 1);
}

TEST(TrajectoryCsv, WriteErrorsNameThePath) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  OutputRow r = EmptyRow();
  r[col::T] = 1.0;
  {
    TrajectoryCsvWriter w("/dev/full", units::UnitSystem::kMetric);
    w.Write(r);
    try {
      w.Close();
      ADD_FAILURE() << "Close on /dev/full did not throw";
    } catch (const RunError& e) {
      EXPECT_NE(std::string(e.what()).find("'/dev/full'"), std::string::npos) << e.what();
    }
  }
  {
    // A block that cannot be written throws from Write, and the writer stays failed.
    TrajectoryCsvWriter w("/dev/full", units::UnitSystem::kMetric);
    bool thrown = false;
    for (std::size_t i = 0; i < kCsvBlockBytes && !thrown; ++i) {
      try {
        w.Write(r);
      } catch (const RunError& e) {
        thrown = true;
        EXPECT_NE(std::string(e.what()).find("'/dev/full'"), std::string::npos) << e.what();
      }
    }
    EXPECT_TRUE(thrown);
    EXPECT_THROW(w.Write(r), RunError);
    EXPECT_THROW(w.Flush(), RunError);
  }
}

TEST(TrajectoryCsv, UnopenableFileIsAnInputErrorNamingThePath) {
  const std::string path = Temp("no_such_dir/x.csv");
  try {
    TrajectoryCsvWriter w(path, units::UnitSystem::kMetric);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drogue::core::io
