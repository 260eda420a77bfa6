// Tests `drogue run` on a sequence case (tools/drogue/sequence_run.h): a small case whose
// event times are known in closed form — a time trigger, a free-fall altitude trigger (no
// aerodynamics, constant g: z = z0 − g t²/2) and an event after it plus a delay — runs with
// exit 0; the CSV has the fixed column set, a row pair at each event with empty fields
// where a body or link is absent, positions on the parabola; the summary lists every event
// at its analytic time; the 1974-pair commands refuse the case naming why.
#include "tools/drogue/run_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tools/drogue/compare_command.h"
#include "tools/drogue/convert_command.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

constexpr double kG = 9.81;          // [m/s²] the case's constant gravity
constexpr double kZ0 = 1000.0;       // [m] initial altitude
constexpr double kAltitude = 900.0;  // [m] the altitude trigger
constexpr double kAddTime = 1.0;     // [s] the time trigger
constexpr double kDelay = 0.5;       // [s] the after-event delay

const std::string kCase = R"(title = "FREE FALL EVENTS"
units = "metric"
[environment]
gravity = "constant"
g = 9.81
[sequence]
t_end = 6.0
output_interval = 0.5
floor_altitude = 0.0

[[bodies]]
name = "vehicle"
kind = "rigid"
mass = 100.0
inertia = [[10.0, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 20.0]]
[bodies.initial]
position = [0.0, 0.0, 1000.0]
velocity = [0.0, 0.0, 0.0]
quaternion = [1.0, 0.0, 0.0, 0.0]
rates = [0.0, 0.0, 0.0]

[[events]]
name = "add"
trigger = { time = 1.0 }
[[events.actions]]
type = "add_body"
body = { name = "ballast", kind = "point", mass = 5.0 }
at = { body = "vehicle", point = [1.0, 0.0, 0.0] }
[[events.actions]]
type = "add_link"
link = { name = "tether", a = { body = "vehicle", point = [1.0, 0.0, 0.0] }, b = { body = "ballast" }, rest_length = 5.0, stiffness = 1000.0 }

[[events]]
name = "low"
trigger = { altitude = 900.0, body = "vehicle" }
[[events.actions]]
type = "release_link"
link = "tether"

[[events]]
name = "drop"
trigger = { after = "low", delay = 0.5 }
[[events.actions]]
type = "remove_body"
body = "ballast"
)";

/// [s] event times located to the runner's 1e-12 s bracket, printed to 10 digits in the CSV
/// (4.515236410 s: ≤ 5e-10) and 6 decimals in the summary (≤ 5e-7).
constexpr double kCsvTimeTolerance = 1e-9;
constexpr double kSummaryTimeTolerance = 1e-6;
/// [m] DP5(4) integrates the free-fall parabola exactly (a polynomial of degree 2) but for
/// rounding; 10 printed digits of 980.38 m leave 5e-8.
constexpr double kPositionTolerance = 1e-6;

std::string Temp(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_sequence_run_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string WriteCase() {
  const std::string path = Temp("free_fall_events.toml");
  std::ofstream(path) << kCase;
  return path;
}

template <typename Options>
int RunCli(CLI::App* (*reg)(CLI::App&, Options&), int (*run)(const Options&), const std::string& name,
           std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  CLI::App app;
  Options options;
  reg(app, options);
  args.insert(args.begin(), name);
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int rc = run(options);
  const std::string o = ::testing::internal::GetCapturedStdout();
  const std::string e = ::testing::internal::GetCapturedStderr();
  if (out != nullptr) *out = o;
  if (err != nullptr) *err = e;
  return rc;
}

int RunSeq(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  return RunCli(RegisterRunCommand, RunRunCommand, "run", std::move(args), out, err);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<int>(at - header.begin());
  }
};

Csv ReadCsv(const std::string& path) {
  std::ifstream in(path);
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.header = Split(line);
  while (std::getline(in, line)) csv.rows.push_back(Split(line));
  return csv;
}

double FallTime(double z) { return std::sqrt(2.0 * (kZ0 - z) / kG); }

TEST(SequenceRun, FreeFallEventsAtTheirAnalyticTimes) {
  const std::string csv_path = Temp("free_fall_events.csv");
  const std::string report_path = Temp("free_fall_events.txt");
  std::string out, err;
  ASSERT_EQ(RunSeq({WriteCase(), "-o", csv_path, "--report", report_path}, &out, &err), 0) << err;

  const Csv csv = ReadCsv(csv_path);
  std::vector<std::string> expected{"t", "event"};
  for (const char* c : {"x", "y", "z", "vx", "vy", "vz", "q0", "q1", "q2", "q3", "wx", "wy", "wz"}) {
    expected.push_back(std::string("vehicle.") + c);
  }
  for (const char* c : {"x", "y", "z", "vx", "vy", "vz"}) expected.push_back(std::string("ballast.") + c);
  expected.push_back("tether.T");
  EXPECT_EQ(csv.header, expected);
  for (const auto& row : csv.rows) ASSERT_EQ(row.size(), expected.size());

  const double t_low = FallTime(kAltitude);
  const std::map<std::string, double> event_times{
      {"add", kAddTime}, {"low", t_low}, {"drop", t_low + kDelay}};
  const int t = csv.Column("t"), event = csv.Column("event"), z = csv.Column("vehicle.z");
  const int ballast_z = csv.Column("ballast.z"), tension = csv.Column("tether.T");
  std::map<std::string, int> seen;
  for (const auto& row : csv.rows) {
    const double time = std::stod(row[t]);
    EXPECT_NEAR(std::stod(row[z]), kZ0 - 0.5 * kG * time * time, kPositionTolerance) << time;
    const std::string& e = row[event];
    if (!e.empty()) {
      const std::string name = e.rfind("before:", 0) == 0 ? e.substr(7) : e;
      ASSERT_TRUE(event_times.count(name)) << e;
      EXPECT_NEAR(time, event_times.at(name), kCsvTimeTolerance) << e;
      ++seen[e];
    }
    // The ballast exists from "add" (its after-row) to "drop" (its before-row); the tether
    // from "add" to "low".
    // (At an event's own rows the event column decides: their printed time is the event's.)
    const auto after = [&](double t_event, const std::string& name) {
      return time > t_event + kCsvTimeTolerance || e == name;
    };
    const auto before = [&](double t_event, const std::string& name) {
      return time < t_event - kCsvTimeTolerance || e == "before:" + name;
    };
    const bool ballast = after(kAddTime, "add") && before(t_low + kDelay, "drop");
    const bool tether = after(kAddTime, "add") && before(t_low, "low");
    EXPECT_EQ(!row[ballast_z].empty(), ballast) << "t = " << time << " event " << e;
    EXPECT_EQ(!row[tension].empty(), tether) << "t = " << time << " event " << e;
    // Both fall alike from rest: the tether stays slack.
    if (tether) {
      EXPECT_EQ(std::stod(row[tension]), 0.0);
    }
    if (ballast) {
      EXPECT_NEAR(std::stod(row[ballast_z]), std::stod(row[z]), kPositionTolerance);
    }
  }
  for (const auto& [name, time] : event_times) {
    EXPECT_EQ(seen[name], 1) << name;
    EXPECT_EQ(seen["before:" + name], 1) << name;
  }
  // Grid rows every 0.5 s to t_end, but t = 1 s, which is the "add" event's pair; then the
  // two rows of each event.
  std::vector<double> grid;
  for (const auto& row : csv.rows) {
    if (row[event].empty()) grid.push_back(std::stod(row[t]));
  }
  std::vector<double> expected_grid;
  for (int k = 0; k <= 12; ++k) {
    if (k != 2) expected_grid.push_back(0.5 * k);
  }
  EXPECT_EQ(grid, expected_grid);
  EXPECT_EQ(csv.rows.size(), expected_grid.size() + 2u * event_times.size());

  // The summary lists every event at its time with its trigger.
  for (const auto& [name, time] : event_times) {
    const std::regex line("\\n  " + name + " +t = +([0-9.]+) s  ([^\\n]*)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, line)) << name << "\n" << out;
    EXPECT_NEAR(std::stod(m[1]), time, kSummaryTimeTolerance) << name;
  }
  EXPECT_NE(out.find("events: 3 of 3 fired"), std::string::npos) << out;
  EXPECT_NE(out.find("end: t_end at t = 6 s"), std::string::npos) << out;
  EXPECT_NE(out.find("  tether "), std::string::npos) << out;
  std::ifstream report(report_path);
  std::stringstream report_text;
  report_text << report.rdbuf();
  EXPECT_EQ(report_text.str(), out);

  std::ifstream units(csv_path + ".units");
  std::stringstream units_text;
  units_text << units.rdbuf();
  EXPECT_NE(units_text.str().find("vehicle.z,m\n"), std::string::npos);
  EXPECT_NE(units_text.str().find("vehicle.wx,deg/s\n"), std::string::npos);
  EXPECT_NE(units_text.str().find("tether.T,N\n"), std::string::npos);
}

TEST(SequenceRun, ThePairCommandsRefuseASequenceCaseNamingWhy) {
  const std::string path = WriteCase();
  std::string err;
  EXPECT_EQ(RunSeq({path, "--model", "legacy"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--model legacy cannot run a sequence case: the legacy formulation is the 1974 "
                     "forebody-decelerator pair"), std::string::npos) << err;
  EXPECT_EQ(RunSeq({path, "--dt1", "0.01"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--dt1 does not apply"), std::string::npos) << err;
  // The pair's integrator choice is refused, not silently replaced by DP5(4).
  EXPECT_EQ(RunSeq({path, "--integrator", "rk4"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--integrator does not apply"), std::string::npos) << err;
  EXPECT_EQ(RunSeq({path, "--euler", "principal"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--euler does not apply"), std::string::npos) << err;

  EXPECT_EQ(RunCli(RegisterCompareCommand, RunCompareCommand, "compare", {path, "-o", Temp("cmp")}, nullptr, &err), 2);
  EXPECT_NE(err.find("is a sequence case"), std::string::npos) << err;
  EXPECT_NE(err.find("the legacy one is the 1974 forebody-decelerator pair only"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Temp("cmp")));

  EXPECT_EQ(RunCli(RegisterConvertCommand, RunConvertCommand, "convert", {path, "-o", Temp("x.deck")}, nullptr, &err), 2);
  EXPECT_NE(err.find("a sequence case has no card-deck form"), std::string::npos) << err;
}

TEST(SequenceRun, ABadSequenceCaseExitsTwoBeforeAnyOutput) {
  const std::string path = Temp("bad.toml");
  std::string text = kCase;
  text.replace(text.find("mass = 5.0"), 10, "mass = 0.0");
  std::ofstream(path) << text;
  const std::string csv = Temp("bad.csv");
  fs::remove(csv);
  std::string err;
  EXPECT_EQ(RunSeq({path, "-o", csv}, nullptr, &err), 2);
  EXPECT_NE(err.find("events[1].actions[1].body.mass = 0 must be positive"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
}  // namespace drogue::tools
