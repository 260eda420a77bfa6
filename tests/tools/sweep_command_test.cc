// Tests tools/drogue/sweep_command.h: `drogue sweep` writes samples.csv, summary.json and
// summary.txt for a small spec; the progress bar stays out of a pipe unless asked for; each
// class of bad input exits 2 naming the key, failed samples exit 3 and are listed.
#include "tools/drogue/sweep_command.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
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

TEST(SweepCommand, DrawsTheDefaultPlots) {
  // The plot script is started before the samples (PlotJob) and draws once they are written:
  // the four default figures, with Debian's matplotlib (scripts/install-deps.sh).
  const std::string spec = WriteSpec("plots.toml");
  const fs::path out = Temp("plots_out");
  fs::remove_all(out);
  CLI::App app;
  SweepOptions options;
  RegisterSweepCommand(app, options);
  std::vector<std::string> args = {"sweep", spec, "-o", out.string(), "-q", "--python", "/usr/bin/python3"};
  std::reverse(args.begin(), args.end());
  app.parse(args);
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(RunSweepCommand(options), 0);
  const std::string said = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(said.find("plots: "), std::string::npos) << said;
  for (const char* png : {"sweep_histograms.png", "sweep_envelopes.png", "sweep_scatter.png",
                          "sweep_convergence.png"}) {
    EXPECT_GT(fs::file_size(out / png), 1000u) << png;
  }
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

TEST(SweepCommand, SensitivitiesAtAllSamplesSameForAnyThreadCount) {
  // --sensitivities all-samples: every sample's exact derivatives and the linearized
  // importance beside rho, the same bytes on 1 and 2 threads.
  const std::string spec = WriteSpec("all.toml",
                                     "[[sweep.parameters]]\nkey = \"tether.CCRIT\"\n"
                                     "distribution = \"uniform\"\nmin = 0.04\nmax = 0.08\n");
  std::string json[2], text[2];
  for (int threads : {1, 2}) {
    const fs::path out = Temp("all_out_" + std::to_string(threads));
    ::testing::internal::CaptureStdout();
    ASSERT_EQ(Sweep({spec, "-o", out.string(), "--sensitivities", "all-samples", "--threads",
                     std::to_string(threads), "--no-envelopes"}),
              0);
    ::testing::internal::GetCapturedStdout();
    json[threads - 1] = ReadText(out / "summary.json");
    text[threads - 1] = ReadText(out / "summary.txt");
  }
  EXPECT_EQ(json[0], json[1]);
  EXPECT_EQ(text[0], text[1]);
  EXPECT_NE(text[0].find("Linearized importance at every sample"), std::string::npos);
  EXPECT_NE(text[0].find("Exact sensitivities at the base case"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(json[0]);
  const nlohmann::json& e = j.at("sample_sensitivities").at("metrics").at("peak_TENS");
  EXPECT_EQ(e.at("samples").get<int>(), 30);
  const double a = e.at("d_d").at("inflation.PCT01").at("importance").get<double>();
  const double b = e.at("d_d").at("tether.CCRIT").at("importance").get<double>();
  EXPECT_NEAR(a + b, 1.0, 1e-12);
  EXPECT_GT(b, 0.0);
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
      {{WriteSpec("opt.toml"), "--sensitivities", "every"},
       "--sensitivities every: expected all-samples, base or no value"},
      {{WriteSpec("opt.toml"), "--sensitivities", "all-samples", "--model", "legacy"},
       "--sensitivities all-samples: the exact derivatives are the quaternion run's"},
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
  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "summary.json"));
  EXPECT_EQ(j.at("model").get<std::string>(), "sequence");
  EXPECT_EQ(j.at("failed").get<int>(), 0);
  EXPECT_EQ(j.at("metrics").at("sequence.t_event.drogue_release").at("count").get<int>(), 24);
  EXPECT_EQ(j.at("metrics").at("sequence.peak_tension.drogue_riser").at("unit").get<std::string>(), "N");
  // The release time drives its own event time exactly: ρ = 1.
  EXPECT_EQ(j.at("rank_correlations").at("sequence.t_event.drogue_release").at("events.drogue_release.value").get<double>(), 1.0);
  EXPECT_FALSE(j.contains("sensitivities"));
  EXPECT_FALSE(fs::exists(out / "trajectories")) << "nothing kept unless asked";

  // Issue 21: envelopes of every link's tension and the first body's altitude on the base's
  // grid (12 s every 0.02 s: 601 points), each point over the 24 samples that have a row.
  const std::string env = ReadText(out / "envelopes.csv");
  EXPECT_EQ(env.find("T,n,vehicle.z_min,vehicle.z_P50,vehicle.z_P99,vehicle.z_max,drogue_riser.T_min,"), 0u)
      << env.substr(0, 200);
  EXPECT_NE(env.find(",main_riser.T_max\n"), std::string::npos) << "a riser is one column";
  EXPECT_EQ(std::count(env.begin(), env.end(), '\n'), 1 + 601);
  EXPECT_EQ(env.find("\n0,24,"), env.find('\n')) << "every sample has the first row";

  // The model stays the multibody one.
  {
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(Sweep({spec, "-o", Temp("sequence_refused").string(), "--model", "legacy"}), 2);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("--model legacy: a sequence case runs the multibody (quaternion) formulation only"),
              std::string::npos) << err;
    EXPECT_NE(err.find("is a sequence case"), std::string::npos) << err;
  }
}

/// The samples.csv column `name` as numbers (one per sample).
std::vector<double> CsvColumn(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream head(line);
  int at = -1;
  for (int k = 0; std::getline(head, cell, ','); ++k) {
    if (cell == name) at = k;
  }
  EXPECT_GE(at, 0) << name;
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int k = 0; std::getline(row, cell, ','); ++k) {
      if (k == at) values.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    }
  }
  return values;
}

TEST(SweepCommand, SequenceKeepAndSensitivities) {
  // Issue 21: --keep and --sensitivities of a sequence spec: 8 samples of data/sweeps'
  // sequence spec's base, the spec's own sensitivities keys (4 perturbed runs each), 3 kept
  // reruns (about 2 s).
  const std::string spec = Temp("sequence_keep.toml").string();
  std::ofstream(spec) << "[sweep]\nbase = \"" << DROGUE_DATA_DIR
                      << "/sequences/drogue_release_sequence.toml\"\nsamples = 8\nseed = 3\n"
                      << "sensitivities = [\"events.drogue_release.value\", \"events.disreef.delay\"]\n"
                      << "[[sweep.parameters]]\nkey = \"events.drogue_release.value\"\n"
                      << "distribution = \"uniform\"\nmin = 6.0\nmax = 8.0\n"
                      << "[[sweep.parameters]]\nkey = \"links.drogue_riser.stiffness\"\n"
                      << "distribution = \"lognormal\"\nmedian = 40000.0\nsigma = 0.1\n";
  const fs::path out = Temp("sequence_keep_out");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Sweep({spec, "-o", out.string(), "--threads", "2", "-q", "--keep", "2", "--keep-index",
                   "5", "--sensitivities", "--no-envelopes"}),
            0);
  ::testing::internal::GetCapturedStdout();
  EXPECT_FALSE(fs::exists(out / "envelopes.csv"));

  // The two kept by load: the samples whose largest link peak is the largest, found here from
  // samples.csv; then sample 5.
  const std::string csv = ReadText(out / "samples.csv");
  const std::vector<double> a = CsvColumn(csv, "sequence.peak_tension.drogue_riser");
  const std::vector<double> b = CsvColumn(csv, "sequence.peak_tension.main_riser");
  ASSERT_EQ(a.size(), 8u);
  std::vector<std::pair<double, int>> largest;
  for (int i = 0; i < 8; ++i) {
    double v = a[static_cast<std::size_t>(i)];
    for (const std::vector<double>* c : {&b}) v = std::max(v, (*c)[static_cast<std::size_t>(i)]);
    largest.emplace_back(-v, i);
  }
  std::sort(largest.begin(), largest.end());
  for (int i : {largest[0].second, largest[1].second, 5}) {
    const fs::path kept = out / "trajectories" / ("sample_" + std::to_string(i) + "_sequence.csv");
    ASSERT_TRUE(fs::exists(kept)) << kept;
    EXPECT_TRUE(fs::exists(kept.string() + ".units"));
    // The kept run is the sample's. Its drogue riser's largest row tension is at most the
    // sample's peak (found on the integration, between rows too: issue 22 item 5) and, the
    // rows being 0.02 s apart around a snatch of ~0.1 s, within 2 % of it (0.6 % measured);
    // and its drogue release row is at the sample's drawn release time, which differs from
    // sample to sample (both "%.10g": within 1e-9 of it).
    const std::string kept_csv = ReadText(kept);
    const std::vector<double> t = CsvColumn(kept_csv, "drogue_riser.T");
    double peak = 0;
    for (double v : t) {
      if (std::isfinite(v)) peak = std::max(peak, v);
    }
    const double sample_peak = a[static_cast<std::size_t>(i)];
    EXPECT_LE(peak, sample_peak * (1 + 1e-9)) << i;
    EXPECT_GT(peak, 0.98 * sample_peak) << i;
    const double release = CsvColumn(csv, "events.drogue_release.value")[static_cast<std::size_t>(i)];
    char release_text[32];
    std::snprintf(release_text, sizeof release_text, "%.10g", release);
    EXPECT_NE(kept_csv.find("\n" + std::string(release_text) + ",before:drogue_release,"),
              std::string::npos)
        << i << " release " << release_text;
  }

  // Sensitivities by central differences, said so. A time-triggered release happens at its
  // trigger's value: d t_event / d value = 1; the main deploys 0.5 s after the release
  // (an `after` trigger): also 1; the release does not depend on the disreef's delay: 0.
  // Tolerance 1e-6: both runs' event times are located to the step-end arithmetic (1e-12 s)
  // over a step of 2·h = 2e-3 × 7 s.
  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "summary.json"));
  const nlohmann::json& s = j.at("sensitivities");
  EXPECT_NE(s.at("method").get<std::string>().find("central differences"), std::string::npos);
  const std::vector<std::string> keys = s.at("keys").get<std::vector<std::string>>();
  ASSERT_EQ(keys, (std::vector<std::string>{"events.drogue_release.value", "events.disreef.delay"}));
  const auto index = [&](const std::string& key) {
    return static_cast<std::size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
  };
  const std::size_t release = index("events.drogue_release.value");
  const std::size_t delay = index("events.disreef.delay");
  ASSERT_LT(release, keys.size());
  ASSERT_LT(delay, keys.size());
  const nlohmann::json& m = s.at("metrics");
  EXPECT_NEAR(m.at("sequence.t_event.drogue_release").at("d_at_h")[release].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(m.at("sequence.t_event.drogue_release").at("d_at_2h")[release].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(m.at("sequence.t_event.main_deploy").at("d_at_h")[release].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(m.at("sequence.t_event.drogue_release").at("d_at_h")[delay].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(m.at("sequence.t_event.disreef").at("d_at_h")[delay].get<double>(), 1.0, 1e-6);
  EXPECT_FALSE(m.contains("sequence.t_peak_tension.drogue_riser")) << "a row time is not differentiated";
  const std::string txt = ReadText(out / "summary.txt");
  EXPECT_NE(txt.find("by CENTRAL DIFFERENCES of perturbed runs (not exact derivatives"), std::string::npos);
}

}  // namespace
}  // namespace drogue::tools
