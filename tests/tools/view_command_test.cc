// Tests `drogue view` (tools/drogue/view_command.h, view_data.h, view_page.h): the attitudes
// from the 1974 Euler angles and from quaternions are the same rotation, the tether ends, the
// freeze windows of the FROZEN column, the page assembly (markers filled, "</" escaped), and
// the exit codes of bad input (2) and of a viewer that is not installed (4).
#include "tools/drogue/view_command.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/io/run_table.h"
#include "core/models/error.h"
#include "core/models/units.h"
#include "tests/tools/compare_test_util.h"
#include "tools/drogue/view_data.h"
#include "tools/drogue/view_page.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

// Quaternions and rotated vectors are computed in double from 10-digit inputs; 1e-12 is far
// above their rounding and far below any wrong axis or sign (an error of order 1).
constexpr double kRotationTolerance = 1e-12;

/// One folder per test: CTest runs the tests of this file in parallel, and FakeViewerDir
/// clears its folder.
fs::path TempDir() {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_view_command_test" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

struct Row {
  double t, x, y, z, xp, yp, zp, tens, sp, thee, psie, phie, psipe, thepe, frozen;
};

/// A run CSV of `rows` (legacy columns; with Q0..QP3 when `quaternions` are given per row).
std::string WriteRun(const std::string& name, const std::vector<Row>& rows,
                     const std::vector<std::array<double, 8>>& quaternions = {},
                     const std::string& length_unit = "ft") {
  const std::string path = (TempDir() / name).string();
  std::ofstream csv(path);
  csv.precision(17);
  csv << "T,X,Y,Z,XP,YP,ZP,TENS,SP,THEE,PSIE,PHIE,PSIPE,THEPE,FROZEN";
  if (!quaternions.empty()) csv << ",Q0,Q1,Q2,Q3,QP0,QP1,QP2,QP3";
  csv << "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    csv << r.t << ',' << r.x << ',' << r.y << ',' << r.z << ',' << r.xp << ',' << r.yp << ','
        << r.zp << ',' << r.tens << ',' << r.sp << ',' << r.thee << ',' << r.psie << ','
        << r.phie << ',' << r.psipe << ',' << r.thepe << ',' << r.frozen;
    if (!quaternions.empty()) {
      for (double q : quaternions[i]) csv << ',' << q;
    }
    csv << "\n";
  }
  std::ofstream units(path + ".units");
  units << "column,unit\nT,s\n";
  for (const char* n : {"X", "Y", "Z", "XP", "YP", "ZP"}) units << n << ',' << length_unit << "\n";
  units << "TENS,lbf\nSP,ft2\nTHEE,deg\nPSIE,deg\nPHIE,deg\nPSIPE,deg\nTHEPE,deg\nFROZEN,\n";
  for (const char* n : {"Q0", "Q1", "Q2", "Q3", "QP0", "QP1", "QP2", "QP3"}) units << n << ",\n";
  return path;
}

Eigen::Quaterniond QuaternionAt(const nlohmann::json& flat, std::size_t i) {
  return Eigen::Quaterniond(flat[4 * i], flat[4 * i + 1], flat[4 * i + 2], flat[4 * i + 3]);
}

Eigen::Vector3d VectorAt(const nlohmann::json& flat, std::size_t i) {
  return Eigen::Vector3d(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
}

TEST(ViewData, EulerAttitudeIsThe1974Sequence) {
  // ψ = 30° is nose right (toward −Y), θ = 90° nose up (+Z): docs/conventions.md §1.
  const std::vector<Row> rows = {
      {0.0, 0, 0, 100, 0, 0, 50, 10, 4, 0.0, 30.0, 0.0, 0.0, 0.0, 0},
      {0.1, 1, 2, 100, 1, 2, 50, 0, 4, 90.0, 0.0, 0.0, 0.0, 90.0, 0},
  };
  const core::io::RunTable run = core::io::ReadRunTable(WriteRun("euler.csv", rows));
  ViewGeometry g;
  g.p_BoBt_B = {5.0, 0.0, 0.0};
  g.confluence_distance = 3.0;
  const nlohmann::json j = ViewRunJson(run, g, "legacy");
  const double k = core::models::units::kRadianPerDegree;
  const Eigen::Vector3d nose0 = QuaternionAt(j["booster"]["q"], 0) * Eigen::Vector3d::UnitX();
  EXPECT_LT((nose0 - Eigen::Vector3d(std::cos(30 * k), -std::sin(30 * k), 0)).norm(),
            kRotationTolerance) << nose0.transpose();
  const Eigen::Vector3d nose1 = QuaternionAt(j["booster"]["q"], 1) * Eigen::Vector3d::UnitX();
  EXPECT_LT((nose1 - Eigen::Vector3d::UnitZ()).norm(), kRotationTolerance) << nose1.transpose();
  // Tether ends: O + R_IB (A, B, C) and the decelerator's c.g. + R_IP (AP, 0, 0), θp = 90°.
  EXPECT_LT((VectorAt(j["attach"], 1) - Eigen::Vector3d(1, 2, 105)).norm(), kRotationTolerance);
  EXPECT_LT((VectorAt(j["confluence"], 1) - Eigen::Vector3d(1, 2, 53)).norm(),
            kRotationTolerance);
  EXPECT_EQ(j["attitudeFrom"], "PSIE, THEE, PHIE (1974 sequence)");
}

TEST(ViewData, QuaternionColumnsWinOverEulerAngles) {
  // Q = 90° about +Z (body x → inertial +Y); the Euler columns say otherwise (ψ = 0) and
  // must be ignored when Q0..Q3 are there.
  const double h = std::sqrt(0.5);
  const std::vector<Row> rows = {{0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}};
  const core::io::RunTable run =
      core::io::ReadRunTable(WriteRun("quat.csv", rows, {{h, 0, 0, h, 1, 0, 0, 0}}));
  const nlohmann::json j = ViewRunJson(run, ViewGeometry{}, "quaternion");
  const Eigen::Vector3d nose = QuaternionAt(j["booster"]["q"], 0) * Eigen::Vector3d::UnitX();
  EXPECT_LT((nose - Eigen::Vector3d::UnitY()).norm(), kRotationTolerance) << nose.transpose();
  EXPECT_EQ(j["attitudeFrom"], "Q0..Q3");
}

TEST(ViewData, FreezeWindowsAreRunsOfFrozenRows) {
  std::vector<Row> rows;
  const double frozen[] = {0, 1, 1, 0, 1, 0, 1};
  for (int i = 0; i < 7; ++i) {
    rows.push_back({0.1 * i, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, frozen[i]});
  }
  const core::io::RunTable run = core::io::ReadRunTable(WriteRun("frozen.csv", rows));
  const auto windows = FreezeWindows(run);
  ASSERT_EQ(windows.size(), 3u);
  EXPECT_EQ(windows[0], std::make_pair(run.Column("T")[1], run.Column("T")[2]));
  EXPECT_EQ(windows[1], std::make_pair(run.Column("T")[4], run.Column("T")[4]));
  EXPECT_EQ(windows[2], std::make_pair(run.Column("T")[6], run.Column("T")[6]));
}

/// A viewer directory with a stand-in three.js, so the page is tested without npm.
fs::path FakeViewerDir(bool with_three) {
  const fs::path dir = TempDir() / (with_three ? "viewer" : "viewer_no_three");
  fs::remove_all(dir);
  fs::create_directories(dir / "node_modules/three/build");
  std::ofstream(dir / "template.html")
      << "<data>@@DROGUE_DATA@@</data><three>@@DROGUE_THREE_JS@@</three>"
         "<js>@@DROGUE_VIEWER_JS@@</js>";
  std::ofstream(dir / "viewer.js") << "function startViewer() {}";
  if (with_three) {
    std::ofstream(dir / "node_modules/three/build/three.module.min.js")
        << "export const s = '</script>';";
  }
  return dir;
}

struct ViewerDirGuard {
  explicit ViewerDirGuard(const fs::path& dir) { setenv("DROGUE_VIEWER_DIR", dir.c_str(), 1); }
  ~ViewerDirGuard() { unsetenv("DROGUE_VIEWER_DIR"); }
};

int View(std::vector<std::string> args) {
  ViewOptions options;
  options.output = args.back();
  args.pop_back();
  options.runs = args;
  return RunViewCommand(options);
}

TEST(ViewCommand, WritesOnePageWithBothRunsInlined) {
  const ViewerDirGuard guard(FakeViewerDir(true));
  const std::vector<Row> rows = {{0.0, 0, 0, 0, 1, 0, 0, 5, 1, 0, 0, 0, 0, 0, 1},
                                 {0.1, 0, 0, 0, 1, 0, 0, 5, 1, 0, 0, 0, 0, 0, 0}};
  const std::string a = WriteRun("a.csv", rows);
  const std::string b = WriteRun("b.csv", rows);
  const std::string out = (TempDir() / "view.html").string();
  ASSERT_EQ(View({a, b, out}), 0);
  std::ifstream in(out);
  std::stringstream page;
  page << in.rdbuf();
  const std::string html = page.str();
  EXPECT_EQ(html.find("@@DROGUE_"), std::string::npos) << "a marker left unfilled";
  EXPECT_NE(html.find("function startViewer"), std::string::npos);
  EXPECT_NE(html.find("'<\\/script>'"), std::string::npos) << "</ must not close the element";
  const std::size_t from = html.find("<data>") + 6;
  const nlohmann::json data = nlohmann::json::parse(html.substr(from, html.find("</data>") - from));
  ASSERT_EQ(data["runs"].size(), 2u);
  EXPECT_EQ(data["runs"][0]["label"], "a");
  EXPECT_EQ(data["runs"][1]["label"], "b");
  EXPECT_EQ(data["runs"][0]["freezeWindows"], nlohmann::json::parse("[[0.0, 0.0]]"));
}

TEST(ViewPage, EmbeddedDataCannotEndOrChangeItsScriptElement) {
  // Issue 24. Was: only "</" was escaped, so a unit or a file name holding "<!--<script>"
  // put the HTML parser in its double-escaped state and the page's script never ran.
  const ViewerDirGuard guard(FakeViewerDir(true));
  const std::string hostile = "</script><!--<script><img src=x onerror=alert(1)>&amp;\xE2\x80\xA8";
  const nlohmann::json data = {{"title", hostile}, {"runs", nlohmann::json::array()}};
  const std::string html = BuildViewHtml(data);
  const std::size_t from = html.find("<data>") + 6;
  const std::string embedded = html.substr(from, html.find("</data>") - from);
  EXPECT_EQ(embedded.find_first_of("<>&"), std::string::npos) << embedded;
  EXPECT_EQ(embedded.find("\xE2\x80\xA8"), std::string::npos) << "U+2028 left raw";
  EXPECT_EQ(nlohmann::json::parse(embedded)["title"], hostile) << "the escapes are the same text";
}

TEST(ViewCommand, UnitsInMessagesAreExcerpts) {
  // Issue 24. Was: a run's length unit was quoted whole (a units file may hold 1 MiB).
  const std::vector<Row> rows = {{0.0, 0, 0, 0, 1, 0, 0, 5, 1, 0, 0, 0, 0, 0, 0}};
  const std::string ft = WriteRun("ft.csv", rows);
  const std::string huge = WriteRun("huge.csv", rows, {}, std::string(100000, 'm'));
  const core::models::Case sample = core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck");
  for (const auto& call : std::vector<std::function<void()>>{
           [&] { ViewDataForRuns({ft, huge}, "", 1, false); },
           [&] { GeometryFromCase(sample, std::string(100000, 'm')); }}) {
    try {
      call();
      ADD_FAILURE() << "no error";
    } catch (const core::models::InputError& e) {
      // Two paths and two 40-character excerpts: 600 bytes is far beyond them.
      EXPECT_LT(std::string(e.what()).size(), 600u) << std::string(e.what()).substr(0, 200);
    }
  }
}

TEST(ViewCommand, ExitCodesOfBadInputAndMissingViewer) {
  const std::vector<Row> rows = {{0.0, 0, 0, 0, 1, 0, 0, 5, 1, 0, 0, 0, 0, 0, 0}};
  const std::string ft = WriteRun("ft.csv", rows);
  const std::string m = WriteRun("m.csv", rows, {}, "m");
  const std::string out = (TempDir() / "bad.html").string();
  {
    const ViewerDirGuard guard(FakeViewerDir(true));
    EXPECT_EQ(View({(TempDir() / "absent.csv").string(), out}), 2);
    EXPECT_EQ(View({ft, m, out}), 2) << "runs in different length units";
    EXPECT_THROW(ViewDataForRuns({ft, m}, "", 1, false), core::models::InputError);
  }
  {
    const ViewerDirGuard guard(FakeViewerDir(false));
    EXPECT_EQ(View({ft, out}), 4) << "three.js not installed";
    EXPECT_THROW(BuildViewHtml(nlohmann::json::object()), ViewerMissingError);
  }
}

TEST(ViewCommand, ASequenceCsvIsRefusedNamingWhatItIs) {
  // Was: "column event: 'before:drogue_deploy' is not a number", at the first event row.
  const fs::path csv = TempDir() / "sequence.csv";
  std::ofstream(csv) << "t,event,vehicle.x\n0,,1\n0.5,before:release,2\n";
  std::ofstream(csv.string() + ".units") << "column,unit\nt,s\nevent,\nvehicle.x,m\n";
  try {
    ViewDataForRuns({csv.string()}, "", 1, false);
    ADD_FAILURE() << "no error";
  } catch (const core::models::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find(csv.string() + ": a recovery-sequence run's CSV"), 0u) << e.what();
  }
}

TEST(CompareView, WritesViewHtmlOfBothRunsUnlessNoView) {
  const ViewerDirGuard guard(FakeViewerDir(true));
  // The plots are not what this tests: an interpreter that is not there skips them fast
  // (exit 4, after view.html), rather than matplotlib's import.
  const std::string no_python = (TempDir() / "no_python").string();
  const std::string deck = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";
  const fs::path dir = test::TempDir("drogue_view_command_test", "compare");
  EXPECT_EQ(test::Compare({deck, "-o", dir.string(), "-q", "--t-end", "0.1", "--python",
                           no_python}),
            4);
  const std::string html = test::ReadText(dir / "view.html");
  const std::size_t tag = html.find("<data>");
  ASSERT_NE(tag, std::string::npos) << "no view.html of the stand-in template";
  const std::size_t from = tag + 6;
  const nlohmann::json data = nlohmann::json::parse(html.substr(from, html.find("</data>") - from));
  ASSERT_EQ(data["runs"].size(), 2u);
  EXPECT_EQ(data["runs"][0]["label"], "legacy");
  EXPECT_EQ(data["runs"][1]["label"], "quaternion");
  EXPECT_EQ(data["runs"][0]["geometry"]["fromCase"], true);

  const fs::path none = test::TempDir("drogue_view_command_test", "compare_no_view");
  test::Compare({deck, "-o", none.string(), "-q", "--t-end", "0.1", "--no-view", "--python",
                 no_python});
  EXPECT_FALSE(fs::exists(none / "view.html"));
}

}  // namespace
}  // namespace drogue::tools
