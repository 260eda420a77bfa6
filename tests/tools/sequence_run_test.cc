// Tests `drogue run` on a sequence case (tools/drogue/sequence_run.h): a small case whose
// event times are known in closed form — a time trigger, a free-fall altitude trigger (no
// aerodynamics, constant g: z = z0 − g t²/2) and an event after it plus a delay — runs with
// exit 0; the CSV has the fixed column set, a row pair at each event with empty fields
// where a body or link is absent, positions on the parabola; the summary lists every event
// at its analytic time; the 1974-pair commands refuse the case naming why.
#include "tools/drogue/run_command.h"

#include <algorithm>
#include <chrono>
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
  // --added-mass-terms reaches a sequence canopy's apparent mass where it applies (issue 22
  // item 3): coupling and inertia-rates need what an isotropic canopy has not.
  EXPECT_EQ(RunSeq({path, "--added-mass-terms", "coupling"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--added-mass-terms coupling does not apply to a sequence case: a sequence "
                     "canopy's apparent mass is isotropic"), std::string::npos) << err;
  EXPECT_EQ(RunSeq({path, "--added-mass-terms", "complete"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--added-mass-terms complete does not apply"), std::string::npos) << err;
  EXPECT_EQ(RunSeq({path, "--added-mass-terms", "density-rate"}, nullptr, &err), 0) << err;  // 1962 air

  EXPECT_EQ(RunCli(RegisterCompareCommand, RunCompareCommand, "compare", {path, "-o", Temp("cmp")}, nullptr, &err), 2);
  EXPECT_NE(err.find("is a sequence case"), std::string::npos) << err;
  EXPECT_NE(err.find("the legacy one is the 1974 forebody-decelerator pair only"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Temp("cmp")));

  EXPECT_EQ(RunCli(RegisterConvertCommand, RunConvertCommand, "convert", {path, "-o", Temp("x.deck")}, nullptr, &err), 2);
  EXPECT_NE(err.find("a sequence case has no card-deck form"), std::string::npos) << err;
}

// A sequence case with the 1974 pair's laws (data/sequences/sample_drogue_1974.toml) is
// compared on its pair part; with more than the pair, the note names what is left out.
TEST(SequenceRun, CompareRunsBothFormulationsOnTheSequencesPair) {
  const std::string data = DROGUE_DATA_DIR;
  const std::string path = data + "/sequences/sample_drogue_1974.toml";
  std::string out, err;
  const int rc = RunCli(RegisterCompareCommand, RunCompareCommand, "compare",
                        {path, "-o", Temp("cmp1974"), "--no-plots"}, &out, &err);
  EXPECT_TRUE(rc == 0 || rc == 1) << rc << err;  // compared (within tolerance or not)
  EXPECT_TRUE(fs::exists(Temp("cmp1974") + "/report.json")) << out << err;
  EXPECT_EQ(out.find("note:"), std::string::npos) << out;  // the pair is the whole case

  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string more = Temp("pair_and_ball.toml");
  fs::copy_file(path, more, fs::copy_options::overwrite_existing);
  fs::create_directories(Temp("sample_54ft_drogue_tables"));
  for (const auto& f : fs::directory_iterator(data + "/sequences/sample_54ft_drogue_tables")) {
    fs::copy_file(f.path(), Temp("sample_54ft_drogue_tables/" + f.path().filename().string()),
                  fs::copy_options::overwrite_existing);
  }
  std::string t = text.str();
  t.insert(t.find("[[links]]"),
           "[[bodies]]\nname = \"ball\"\nkind = \"point\"\nmass = 1.0\n"
           "[bodies.initial]\nposition = [0.0, 5000.0, 19000.0]\nvelocity = [0.0, 0.0, 0.0]\n\n");
  std::ofstream(more) << t;
  out.clear();
  RunCli(RegisterCompareCommand, RunCompareCommand, "compare", {more, "-o", Temp("cmp_ball"), "--no-plots"}, &out, &err);
  EXPECT_NE(out.find("comparing its 1974 pair only (the law_1974 bodies and tether); not in the "
                     "comparison, as the legacy formulation has no such parts: body ball"),
            std::string::npos) << out << err;
}

// The sequence CSV of a case with the 1974 pair ends with the pair CSV's columns, filled by
// the same code: at T = 0 (the same initial state, the same latch and derivative) the
// `1974.*` fields equal the pair run's row byte for byte; later rows differ by the two runs'
// DP5(4) step choices, not checked here (tests/acceptance/sequence_1974_drogue_test.cc
// compares the runs themselves).
TEST(SequenceRun, TheSequenceCsvCarriesThePairsColumns) {
  const std::string data = DROGUE_DATA_DIR;
  const auto read = [](const std::string& path) {
    std::ifstream in(path);
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    const auto split = [](const std::string& line) {
      std::vector<std::string> out;
      std::stringstream ss(line);
      for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
      if (!line.empty() && line.back() == ',') out.push_back("");
      return out;
    };
    return std::make_pair(split(header), split(first));
  };
  std::string err;
  ASSERT_EQ(RunSeq({data + "/sequences/sample_drogue_1974.toml", "-o", Temp("seq1974.csv")}, nullptr, &err), 0) << err;
  ASSERT_EQ(RunSeq({data + "/sample/sample_54ft_drogue.toml", "--model", "quaternion", "--integrator", "dopri5",
                    "-o", Temp("pair1974.csv")}, nullptr, &err), 0) << err;
  const auto [seq_header, seq_row] = read(Temp("seq1974.csv"));
  const auto [pair_header, pair_row] = read(Temp("pair1974.csv"));
  ASSERT_EQ(seq_header.size(), seq_row.size());
  ASSERT_EQ(pair_header.size(), pair_row.size());
  const auto first = std::find(seq_header.begin(), seq_header.end(), "1974.T");
  ASSERT_NE(first, seq_header.end());
  const std::size_t at = static_cast<std::size_t>(first - seq_header.begin());
  ASSERT_EQ(seq_header.size() - at, pair_header.size());
  for (std::size_t i = 0; i < pair_header.size(); ++i) {
    EXPECT_EQ(seq_header[at + i], "1974." + pair_header[i]);
    EXPECT_EQ(seq_row[at + i], pair_row[i]) << pair_header[i];
  }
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

// Issue 24: a falling vehicle whose events are `events` (TOML), rows every 0.5 s to 3 s.
std::string OneBodyCase(const std::string& name, const std::string& sequence_extra, const std::string& events) {
  const std::string path = Temp(name);
  std::ofstream(path) << "title = \"ONE BODY\"\nunits = \"metric\"\n[environment]\ngravity = \"constant\"\n"
                         "g = 9.81\n[sequence]\nt_end = 3.0\noutput_interval = 0.5\n" << sequence_extra
                      << "[[bodies]]\nname = \"vehicle\"\nkind = \"point\"\nmass = 100.0\n"
                         "[bodies.initial]\nposition = [0.0, 0.0, 1000.0]\nvelocity = [0.0, 0.0, 0.0]\n"
                      << events;
  return path;
}

const std::string kDropVehicle =
    "[[events]]\nname = \"drop\"\ntrigger = { time = 1.0 }\n[[events.actions]]\ntype = \"remove_body\"\n"
    "body = \"vehicle\"\n";
const std::string kAddSpare =
    "[[events]]\nname = \"add\"\ntrigger = { time = 1.5 }\n[[events.actions]]\ntype = \"add_body\"\n"
    "body = { name = \"spare\", kind = \"point\", mass = 1.0 }\nat = { body = \"vehicle\" }\n";

TEST(SequenceRun, AnEventThatRemovesTheLastBodyExitsTwoBeforeAnyOutput) {
  const std::string path = OneBodyCase("last_body.toml", "", kDropVehicle);
  const std::string csv = Temp("last_body.csv");
  fs::remove(csv);
  std::string err;
  EXPECT_EQ(RunSeq({path, "-o", csv}, nullptr, &err), 2);  // was SIGSEGV, the CSV empty
  EXPECT_NE(err.find("event 'drop', action 1 (remove_body): removes 'vehicle', the last body"),
            std::string::npos) << err;
  EXPECT_FALSE(fs::exists(csv));
}

TEST(SequenceRun, RemovingTheLastBodyInFiringOrderExitsThreeWithWholeRowsKept) {
  // Listed, "add" puts a spare on the vehicle before "drop" removes it (valid); fired, "drop"
  // (1 s) comes before "add" (1.5 s) and leaves no body.
  const std::string path = OneBodyCase("firing_order.toml", "", kAddSpare + kDropVehicle);
  const std::string csv = Temp("firing_order.csv");
  fs::remove(csv);
  std::string out, err;
  EXPECT_EQ(RunSeq({path, "-o", csv}, &out, &err), 3) << err;
  EXPECT_NE(out.find("end: error at t = 1 s"), std::string::npos) << out;
  EXPECT_NE(out.find("error: at T = 1 s: event 'drop', action 1 (remove_body): removes 'vehicle', "
                     "the last body"), std::string::npos) << out;
  const Csv c = ReadCsv(csv);
  // Rows at 0 and 0.5 s and the one just before the event (1 s), each whole.
  ASSERT_EQ(c.rows.size(), 3u);
  for (const auto& row : c.rows) EXPECT_EQ(row.size(), c.header.size());
  EXPECT_EQ(std::stod(c.rows.back()[static_cast<std::size_t>(c.Column("t"))]), 1.0);
}

TEST(SequenceRun, AFloorAltitudeAboveTheStartExitsTwo) {
  const std::string path = OneBodyCase("floor_above.toml", "floor_altitude = 1500.0\n", "");
  std::string err;
  EXPECT_EQ(RunSeq({path}, nullptr, &err), 2);
  EXPECT_NE(err.find("floor_altitude = 1500 m is not below the start altitude 1000 m of the first "
                     "body 'vehicle'"), std::string::npos) << err;
}

TEST(SequenceRun, ARiserOfAThousandBeadsIsRefusedAtOnceNamingItAndTheOption) {
  // docs/riser.md's benchmark riser at the largest bead count the reader accepts: steps
  // ≤ 1.6e-5 s (its chain's highest mode) of 6012 states, 3.7e10 state-steps in 100 s; at the
  // measured cost a step it ran for days before its step limit.
  const std::string path = Temp("thousand_beads.toml");
  std::ofstream(path) << R"(title = "1000 BEADS"
units = "metric"
[environment]
gravity = "constant"
g = 9.81
[sequence]
t_end = 100.0
output_interval = 0.1
[[bodies]]
name = "booster"
kind = "point"
mass = 65000.0
[bodies.initial]
position = [0.0, 0.0, 3000.0]
velocity = [165.0, 0.0, 0.0]
[[bodies]]
name = "chute"
kind = "point"
mass = 400.0
drag_area = 50.0
[bodies.initial]
position = [-30.0, 0.0, 3000.0]
velocity = [165.0, 0.0, 0.0]
[[risers]]
name = "main_riser"
a = { body = "booster" }
b = { body = "chute" }
rest_length = 30.0
stiffness = 100000.0
mass_per_length = 0.3
beads = 1000
)";
  const std::string csv = Temp("thousand_beads.csv");
  fs::remove(csv);
  std::string err;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunSeq({path, "-o", csv}, nullptr, &err), 2);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 0.5);  // [s] "well under a second": the model built a few times, no step
  EXPECT_NE(err.find("riser 'main_riser' with 1000 beads"), std::string::npos) << err;
  EXPECT_NE(err.find("raise it with --max-work"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
}  // namespace drogue::tools
