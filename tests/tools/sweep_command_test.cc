// Tests tools/drogue/sweep_command.h: `drogue sweep` writes samples.csv, summary.json and
// summary.txt for a small spec; the progress bar stays out of a pipe unless asked for; each
// class of bad input exits 2 naming the key, failed samples exit 3 and are listed.
#include "tools/drogue/sweep_command.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml";

fs::path Temp(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_sweep_test";
  fs::create_directories(dir);
  return dir / name;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A spec of 30 samples of the sample case cut at 0.6 s (past the snatch), with `extra`
/// appended; written to a file named `name`.
std::string WriteSpec(const std::string& name, const std::string& extra = "",
                      const std::string& base = kSample) {
  const fs::path path = Temp(name);
  std::ofstream(path) << "[sweep]\nbase = \"" << base << "\"\nsamples = 30\nseed = 5\n"
                      << "[sweep.set]\n\"control.TTT\" = 0.6\n"
                      << "[[sweep.parameters]]\nkey = \"inflation.PCT01\"\n"
                      << "distribution = \"uniform\"\nmin = 0.05\nmax = 0.15\n"
                      << extra;
  return path.string();
}

int Sweep(std::vector<std::string> args) {
  CLI::App app;
  SweepOptions options;
  RegisterSweepCommand(app, options);
  args.push_back("--no-plots");  // the plots are tested by the script's own run
  args.insert(args.begin(), "sweep");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  return RunSweepCommand(options);
}

TEST(SweepCommand, WritesTheOutputs) {
  const std::string spec = WriteSpec("good.toml");
  const fs::path out = Temp("good_out");
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  ASSERT_EQ(Sweep({spec, "-o", out.string(), "--threads", "2", "--model", "both"}), 0);
  const std::string stdout_text = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "") << "no progress bar into a pipe";
  EXPECT_NE(stdout_text.find("quaternion.peak_TENS"), std::string::npos);

  const std::string csv = ReadText(out / "samples.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 31);  // header + 30 samples
  EXPECT_EQ(csv.find("index,status,inflation.PCT01,quaternion.peak_TENS"), 0u);
  EXPECT_NE(csv.find("legacy.freeze_windows,legacy.TNINY,compare.div_attitude,"), std::string::npos);
  EXPECT_NE(csv.find(",compare.diverging_formulation,error\n"), std::string::npos);

  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "summary.json"));
  EXPECT_EQ(j.at("samples").get<int>(), 30);
  EXPECT_EQ(j.at("failed").get<int>(), 0);
  const nlohmann::json& tens = j.at("metrics").at("quaternion.peak_TENS");
  EXPECT_EQ(tens.at("count").get<int>(), 30);
  EXPECT_EQ(j.at("metrics").at("legacy.peak_TENS").at("unit").get<std::string>(), "lbf");
  const double p50 = tens.at("P50").get<double>();
  const double p95 = tens.at("P95").get<double>();
  EXPECT_LE(p50, p95);
  // 30 samples cannot support P99.865 (740 needed): null, and the reason in words.
  EXPECT_TRUE(tens.at("P99.865").is_null());
  const nlohmann::json& p99865 = tens.at("percentiles").at("P99.865");
  EXPECT_EQ(p99865.at("standing").get<std::string>(), "unsupported");
  EXPECT_EQ(p99865.at("samples_needed").get<int>(), 740);
  EXPECT_NE(stdout_text.find("30 samples cannot support P99.865"), std::string::npos);
  EXPECT_EQ(j.at("divergence_causes").at("compared").get<int>(), 30);
  EXPECT_NE(stdout_text.find("compared samples diverge"), std::string::npos);
  EXPECT_EQ(ReadText(out / "summary.txt"), stdout_text);
}

TEST(SweepCommand, SensitivitiesEnvelopesAndKeptTrajectories) {
  const std::string spec = WriteSpec("sens.toml",
                                     "[[sweep.parameters]]\nkey = \"tether.CCRIT\"\n"
                                     "distribution = \"uniform\"\nmin = 0.04\nmax = 0.08\n");
  const fs::path out = Temp("sens_out");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Sweep({spec, "-o", out.string(), "--sensitivities", "--keep", "1", "--keep-index",
                   "4,7"}),
            0);
  const std::string text = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(text.find("Exact sensitivities at the base case"), std::string::npos) << text;
  EXPECT_NE(text.find("Spearman rank correlation"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "summary.json"));
  const nlohmann::json& d = j.at("sensitivities").at("peak_TENS").at("d_d").at("tether.CCRIT");
  EXPECT_NE(d.at("exact").get<double>(), 0.0);
  EXPECT_TRUE(j.at("rank_correlations").at("quaternion.peak_TENS").contains("tether.CCRIT"));
  EXPECT_EQ(ReadText(out / "envelopes.csv").find("T,n,TENS_min,"), 0u);
  EXPECT_TRUE(fs::exists(out / "trajectories" / "sample_4_quaternion.csv"));
  EXPECT_TRUE(fs::exists(out / "trajectories" / "sample_7_quaternion.csv"));
}

TEST(SweepCommand, ProgressBarOnRequest) {
  const std::string spec = WriteSpec("progress.toml");
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Sweep({spec, "-o", Temp("progress_out").string(), "-q", "--progress", "always"}), 0);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("30/30 100 %"), std::string::npos) << err;
  EXPECT_NE(err.find("ETA"), std::string::npos) << err;
}

TEST(SweepCommand, FailedSamplesExit3AndAreListed) {
  // CCRIT ~ N(0, 0.02): about half the draws are negative, which the case rejects.
  const std::string spec = WriteSpec("rejects.toml",
                                     "[[sweep.parameters]]\nkey = \"tether.CCRIT\"\n"
                                     "distribution = \"normal\"\nmean = 0.0\nsigma = 0.02\n");
  const fs::path out = Temp("rejects_out");
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(Sweep({spec, "-o", out.string()}), 3);
  ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("samples failed"), std::string::npos) << err;
  const std::string text = ReadText(out / "summary.txt");
  EXPECT_NE(text.find(": rejected: tether.CCRIT = -"), std::string::npos) << text;
  EXPECT_NE(text.find("must not be negative"), std::string::npos) << text;
  const std::string csv = ReadText(out / "samples.csv");
  EXPECT_NE(csv.find(",failed,"), std::string::npos);
  EXPECT_NE(csv.find(",ok,"), std::string::npos);
}

TEST(SweepCommand, BadInputExits2NamingTheKey) {
  struct Bad {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Bad> cases = {
      // a bad value in the spec
      {{WriteSpec("bad_sigma.toml", "[[sweep.parameters]]\nkey = \"tether.CCRIT\"\n"
                                    "distribution = \"normal\"\nmean = 0.06\nsigma = -1\n")},
       "sweep.parameters[2].sigma = -1: must be positive"},
      // an unknown key
      {{WriteSpec("bad_key.toml", "[[sweep.parameters]]\nkey = \"tether.CCRITX\"\n"
                                  "distribution = \"uniform\"\nmin = 0\nmax = 1\n")},
       "sweep.parameters[2].key = \"tether.CCRITX\" is not a scalar of a case"},
      // a base case that cannot be read
      {{WriteSpec("bad_base.toml", "", "no_such_case.toml")}, "sweep.base: "},
      // a key the base case does not have (single body: no [inflation])
      {{WriteSpec("bad_section.toml", "",
                  std::string(DROGUE_DATA_DIR) + "/cases/free_tumble_slow_planar.toml")},
       "sweep.parameters[1].key: inflation.PCT01: the base case has no [inflation]"},
      // a TOML syntax error (a table defined twice)
      {{WriteSpec("bad_set.toml", "[sweep.set]\n")}, "TOML syntax error"},
      // options
      {{WriteSpec("opt.toml"), "--model", "euler"}, "--model euler: expected quaternion, legacy or both"},
      {{WriteSpec("opt.toml"), "--threads", "0"}, "--threads 0: must be at least 1"},
      {{Temp("missing_spec.toml").string()}, "cannot open a sweep spec"},
  };
  for (const Bad& b : cases) {
    std::vector<std::string> args = b.args;
    args.insert(args.end(), {"-o", Temp("bad_out").string()});
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(Sweep(args), 2) << b.message;
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find(b.message), std::string::npos) << "expected \"" << b.message << "\" in " << err;
  }
}

TEST(SweepCommand, RejectedOverrideExits2) {
  const fs::path path = Temp("bad_override.toml");
  std::ofstream(path) << "[sweep]\nbase = \"" << kSample << "\"\nsamples = 3\nseed = 1\n"
                      << "[sweep.set]\n\"forebody.WT\" = -5\n"
                      << "[[sweep.parameters]]\nkey = \"inflation.PCT01\"\n"
                      << "distribution = \"uniform\"\nmin = 0.05\nmax = 0.15\n";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Sweep({path.string(), "-o", Temp("bad_out").string()}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("sweep.set: forebody.WT = -5: must be positive"), std::string::npos) << err;
}

TEST(SweepCommand, SequenceCaseBase) {
  // data/sweeps' sequence spec (24 samples of a 12-s sequence, about a second on 2 threads).
  const std::string spec = std::string(DROGUE_DATA_DIR) + "/sweeps/sequence_release_dispersion.toml";
  const fs::path out = Temp("sequence_out");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Sweep({spec, "-o", out.string(), "--threads", "2", "-q"}), 0);
  ::testing::internal::GetCapturedStdout();
  const std::string csv = ReadText(out / "samples.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 25);  // header + 24 samples
  EXPECT_EQ(csv.find("index,status,events.drogue_release.value,"), 0u);
  EXPECT_NE(csv.find(",sequence.peak_tension.main_riser,"), std::string::npos) << "a riser is one metric";
  EXPECT_FALSE(fs::exists(out / "envelopes.csv"));
  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "summary.json"));
  EXPECT_EQ(j.at("model").get<std::string>(), "sequence");
  EXPECT_EQ(j.at("failed").get<int>(), 0);
  EXPECT_EQ(j.at("metrics").at("sequence.t_event.drogue_release").at("count").get<int>(), 24);
  EXPECT_EQ(j.at("metrics").at("sequence.peak_tension.drogue_riser").at("unit").get<std::string>(), "N");
  // The release time drives its own event time exactly: ρ = 1.
  EXPECT_EQ(j.at("rank_correlations").at("sequence.t_event.drogue_release").at("events.drogue_release.value").get<double>(), 1.0);

  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--model", "legacy"}, {"--keep", "2"}, {"--sensitivities"}}) {
    std::vector<std::string> args = {spec, "-o", Temp("sequence_refused").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(Sweep(args), 2) << extra[0];
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("is a sequence case"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace drogue::tools
