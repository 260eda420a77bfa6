// Tests `drogue sweep` end to end on hostile use (issue 24), each by running the built program
// (DROGUE_EXE): more threads than can be created, a full disk, SIGINT and SIGTERM mid-sweep
// and --resume to the uninterrupted sweep's bytes, a bad key checked before the first sample,
// a sweep too large for the memory.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

extern char** environ;

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

const std::string kSampleToml = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml";

using test::Drogue;
using test::Mentions;
using Result = test::CliResult;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_sweep_hardening_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A spec of `samples` samples of the sample case cut at 0.6 s (≈ 0.3 ms a sample), with
/// `extra` appended, in `dir`/spec.toml.
std::string WriteSpec(const fs::path& dir, std::int64_t samples, const std::string& extra = "") {
  const fs::path path = dir / "spec.toml";
  std::ofstream(path) << "[sweep]\nbase = \"" << kSampleToml << "\"\nsamples = " << samples
                      << "\nseed = 5\n" << extra << "[sweep.set]\n\"control.TTT\" = 0.6\n"
                      << "[[sweep.parameters]]\nkey = \"inflation.PCT01\"\n"
                      << "distribution = \"uniform\"\nmin = 0.05\nmax = 0.15\n";
  return path.string();
}

/// Starts `drogue sweep SPEC -o OUT --threads 2 --progress always -q --no-plots`, waits for
/// its first progress line (a sample has run), sends `signal` and returns its exit code.
int InterruptedSweep(const std::string& spec, const fs::path& out, int signal) {
  const std::string err = (out.parent_path() / (out.filename().string() + ".stderr")).string();
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args = {DROGUE_EXE, "sweep", spec, "-o", out.string(), "--threads", "2",
                                   "--progress", "always", "-q", "--no-plots"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, DROGUE_EXE, &files, nullptr, argv.data(), environ) != 0) return -1;
  posix_spawn_file_actions_destroy(&files);
  for (int k = 0; k < 1000 && fs::file_size(err) == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

const std::vector<std::string> kOutputs = {"samples.csv", "summary.json", "summary.txt", "envelopes.csv"};

// ---- threads ---------------------------------------------------------------------------

TEST(SweepThreads, TooManyThreadsAreRefusedNamingTheOption) {
  // Under a 4 GB address space 600 threads' stacks do not fit: std::thread threw and the
  // process ended in std::terminate (exit 134). Now --threads is capped at 256.
  const fs::path dir = TempDir("threads");
#ifdef DROGUE_TEST_UNDER_ASAN
  const std::string limit;  // the cap refuses 600 before any thread exists, limit or not
#else
  const std::string limit = "ulimit -v 4000000;";
#endif
  const Result r = Drogue("sweep " + WriteSpec(dir, 30) + " -o " + (dir / "out").string() +
                              " --threads 600 -q --no-plots",
                          limit);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "--threads 600: must be at most 256")) << r.output;
}

// ---- full disk -------------------------------------------------------------------------

TEST(SweepOutputs, FullDiskExits5NamingTheFile) {
  // A 1-block file-size limit with SIGXFSZ ignored: writes past 512 bytes fail with EFBIG,
  // as on a full disk. samples.csv was left short and the sweep exited 0, or 2.
  const fs::path dir = TempDir("full_disk");
  const fs::path out = dir / "out";
  const Result r = Drogue("sweep " + WriteSpec(dir, 30) + " -o " + out.string() + " -q --no-plots",
                          "trap '' XFSZ; ulimit -f 1;");
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_TRUE(Mentions(r, (out / "samples.csv").string() + ": write failed")) << r.output;
}

// ---- interrupted sweeps ----------------------------------------------------------------

TEST(SweepInterrupt, SigintWritesTheSamplesRunAndResumeMatchesAnUninterruptedSweep) {
  const fs::path dir = TempDir("sigint");
  const std::string spec = WriteSpec(dir, 2000);
  const Result whole = Drogue("sweep " + spec + " -o " + (dir / "whole").string() + " -q --no-plots --threads 2");
  ASSERT_EQ(whole.code, 0) << whole.output;

  const fs::path out = dir / "cut";
  ASSERT_EQ(InterruptedSweep(spec, out, SIGINT), 130) << ReadText(dir / "cut.stderr");
  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "summary.json"));
  const auto completed = j.at("interrupted").at("completed").get<std::int64_t>();
  EXPECT_EQ(j.at("interrupted").at("signal"), "SIGINT");
  EXPECT_EQ(j.at("interrupted").at("samples").get<std::int64_t>(), 2000);
  EXPECT_LT(completed, 2000) << "the signal landed after the sweep";
  EXPECT_EQ(j.at("samples").get<std::int64_t>(), completed);
  const std::string csv = ReadText(out / "samples.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), completed + 1) << "header + the samples run";
  EXPECT_EQ(ReadText(out / "summary.txt").rfind("INTERRUPTED by SIGINT after " + std::to_string(completed), 0), 0u);
  EXPECT_TRUE(fs::exists(out / "sweep_checkpoint.txt"));

  const Result resumed = Drogue("sweep " + spec + " -o " + out.string() + " -q --no-plots --resume --threads 2");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  for (const std::string& name : kOutputs) {
    EXPECT_EQ(ReadText(out / name), ReadText(dir / "whole" / name)) << name << " differs";
  }
  EXPECT_FALSE(fs::exists(out / "sweep_checkpoint.txt")) << "the folder is an uninterrupted sweep's";
}

TEST(SweepInterrupt, SigtermExits143AndResumeRefusesOtherOptionsOrSpec) {
  const fs::path dir = TempDir("sigterm");
  const std::string spec = WriteSpec(dir, 2000);
  const fs::path out = dir / "cut";
  ASSERT_EQ(InterruptedSweep(spec, out, SIGTERM), 143) << ReadText(dir / "cut.stderr");
  EXPECT_EQ(nlohmann::json::parse(ReadText(out / "summary.json")).at("interrupted").at("signal"), "SIGTERM");

  const std::string resume = "sweep " + spec + " -o " + out.string() + " -q --no-plots --resume";
  Result r = Drogue(resume + " --model legacy");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "--model differs: the folder's samples ran with quaternion, this sweep has legacy")) << r.output;
  r = Drogue(resume + " --no-envelopes");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "--no-envelopes differs")) << r.output;
  WriteSpec(dir, 2000, "latin_hypercube = true\n");  // the same path, another spec
  r = Drogue(resume);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "the spec's contents (FNV-1a) differs")) << r.output;

  r = Drogue("sweep " + spec + " -o " + (dir / "never_run").string() + " -q --no-plots --resume");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "no interrupted sweep to resume")) << r.output;
}

// ---- keys checked before the first sample ----------------------------------------------

TEST(SweepKeys, BadSensitivitiesKeyIsRefusedBeforeTheFirstSample) {
  // It was refused only after every sample ran (the progress bar reached 3000/3000 first).
  const fs::path dir = TempDir("sensitivities");
  const Result r = Drogue("sweep " + WriteSpec(dir, 3000, "sensitivities = [\"tether.KS\"]\n") +
                          " -o " + (dir / "out").string() + " --sensitivities --progress always -q --no-plots");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "sweep.sensitivities: tether.KS: not differentiable")) << r.output;
  EXPECT_FALSE(Mentions(r, "/3000")) << "no sample ran: " << r.output;
}

TEST(SweepKeys, KeepIndexOutsideTheSweepIsRefusedBeforeTheFirstSample) {
  const fs::path dir = TempDir("keep_index");
  const Result r = Drogue("sweep " + WriteSpec(dir, 3000) + " -o " + (dir / "out").string() +
                          " --keep-index 3000 --progress always -q --no-plots");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "--keep-index 3000: the sweep has samples 0..2999")) << r.output;
  EXPECT_FALSE(Mentions(r, "/3000")) << "no sample ran: " << r.output;
}

// ---- memory ----------------------------------------------------------------------------

TEST(SweepMemory, TenMillionSamplesAreRefusedUpFrontNamingTheMemory) {
  // Under a 2 GB address space: the results of 10^7 samples (≥ 600 bytes each) do not fit.
  // They were allocated at once and the sweep ended "out of memory" (exit 1).
#ifdef DROGUE_TEST_UNDER_ASAN
  GTEST_SKIP() << "needs an address-space limit, which ASan cannot run under";
#endif
  const fs::path dir = TempDir("memory");
  const Result r = Drogue("sweep " + WriteSpec(dir, 10000000) + " -o " + (dir / "out").string() +
                              " --no-envelopes -q --no-plots",
                          "ulimit -v 2000000;");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Mentions(r, "sweep.samples = 10000000: the sweep would hold about")) << r.output;
  EXPECT_TRUE(Mentions(r, "GB of results")) << r.output;
}

}  // namespace
}  // namespace drogue::tools
