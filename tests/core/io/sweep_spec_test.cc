// Tests core/io/sweep_spec.h: a spec's keys are read into the SweepSpec, and every bad spec
// gets an InputError naming the key and the value.
#include "core/io/sweep_spec.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::io {
namespace {

constexpr double kExact = 0;  // values pass through the reader untouched

const char* kGood = R"(
[sweep]
base = "../sample/sample_54ft_drogue.toml"
samples = 40
seed = 7
latin_hypercube = true
[sweep.set]
"control.TTT" = 1.5
[[sweep.parameters]]
key = "inflation.PCT01"
distribution = "truncated-normal"
mean = 0.1
sigma = 0.02
min = 0.05
max = 0.15
[[sweep.parameters]]
key = "scale.decelerator.CCAP"
distribution = "uniform"
min = 0.9
max = 1.1
[[sweep.parameters]]
key = "forebody.WT"
distribution = "lognormal"
median = 163300
sigma = 0.01
[[sweep.parameters]]
key = "initial.OMYBE"
distribution = "choice"
values = [-5, 0, 5]
weights = [1, 2, 1]
)";

TEST(SweepSpec, ReadsEveryKey) {
  const SweepSpec s = ParseSweepSpec(kGood, "/specs", "good.toml");
  EXPECT_EQ(s.base_case_path, "/sample/sample_54ft_drogue.toml");
  EXPECT_EQ(s.method, SweepMethod::kMonteCarlo);
  EXPECT_EQ(s.samples, 40);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_TRUE(s.latin_hypercube);
  ASSERT_EQ(s.settings.size(), 1u);
  EXPECT_EQ(s.settings[0].key, "control.TTT");
  EXPECT_NEAR(s.settings[0].value, 1.5, kExact);
  ASSERT_EQ(s.parameters.size(), 4u);
  EXPECT_EQ(s.parameters[0].distribution.kind, Distribution::Kind::kTruncatedNormal);
  EXPECT_NEAR(s.parameters[0].distribution.max, 0.15, kExact);
  EXPECT_EQ(s.parameters[1].key, "scale.decelerator.CCAP");
  EXPECT_NEAR(s.parameters[2].distribution.mu, std::log(163300.0), kExact);
  EXPECT_EQ(s.parameters[3].distribution.weights.size(), 3u);
}

TEST(SweepSpec, GridCountsSamples) {
  const char* full = R"(
[sweep]
base = "case.toml"
method = "full-factorial"
[[sweep.parameters]]
key = "control.TO"
values = [0, 0.1, 0.2]
[[sweep.parameters]]
key = "tether.CCRIT"
values = [0.02, 0.06]
)";
  EXPECT_EQ(ParseSweepSpec(full, ".").samples, 6);
  std::string oat = full;
  oat.replace(oat.find("full-factorial"), 14, "one-at-a-time");
  EXPECT_EQ(ParseSweepSpec(oat, ".").samples, 1 + 3 + 2);
}

/// The message of the InputError `text` raises ("" if none).
std::string ErrorOf(const std::string& text) {
  try {
    ParseSweepSpec(text, ".", "spec.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// kGood with `from` replaced by `to`.
std::string Edit(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SweepSpec, ErrorsNameKeyAndValue) {
  struct Bad {
    std::string text;
    std::string message;
  };
  const std::vector<Bad> cases = {
      {Edit("sigma = 0.02", "sigma = -1"), "spec.toml: sweep.parameters[1].sigma = -1: must be positive"},
      {Edit("max = 1.1", "max = 0.8"), "sweep.parameters[2].max = 0.8: must exceed min = 0.9"},
      {Edit("median = 163300", "median = 0"), "sweep.parameters[3].median = 0: must be positive"},
      {Edit("weights = [1, 2, 1]", "weights = [1, 2]"), "sweep.parameters[4].weights has 2 entries for 3 values"},
      {Edit("weights = [1, 2, 1]", "weights = [1, -2, 1]"), "sweep.parameters[4].weights[2] = -2: must not be negative"},
      {Edit("\"truncated-normal\"", "\"gamma\""), "sweep.parameters[1].distribution = \"gamma\": expected"},
      {Edit("key = \"forebody.WT\"", "key = \"forebody.WTX\""), "sweep.parameters[3].key = \"forebody.WTX\" is not a scalar of a case"},
      {Edit("key = \"forebody.WT\"", "key = \"control.WT\""), "did you mean \"forebody.WT\"?"},
      {Edit("scale.decelerator.CCAP", "scale.decelerator.CCX"), "is not a known scale key"},
      {Edit("key = \"forebody.WT\"", "key = \"inflation.PCT01\""), "sweep.parameters[3].key = \"inflation.PCT01\" is dispersed twice"},
      {Edit("samples = 40", "samples = 0"), "sweep.samples = 0: must be in 1"},
      {Edit("samples = 40", ""), "sweep.samples is missing"},
      {Edit("seed = 7", "seed = -3"), "sweep.seed = -3: must not be negative"},
      {Edit("seed = 7", "seed = 7\nsead = 8"), "sweep.sead is not a known key"},
      {Edit("sigma = 0.01", "sigma = 0.01\nmean = 3"), "sweep.parameters[3].mean is not a known key"},
      {Edit("base = \"../sample/sample_54ft_drogue.toml\"", ""), "sweep.base is missing"},
      {Edit("\"control.TTT\" = 1.5", "\"control.TTX\" = 1.5"), "sweep.set.\"control.TTX\" is not a scalar"},
      {Edit("mean = 0.1\n", ""), "sweep.parameters[1].mean is missing"},
      {Edit("[sweep]", "[swep]"), "swep is not a known key"},
      {Edit("samples = 40", "samples = 4 0"), "TOML syntax error"},
  };
  for (const Bad& b : cases) {
    const std::string message = ErrorOf(b.text);
    EXPECT_NE(message.find(b.message), std::string::npos)
        << "expected \"" << b.message << "\" in \"" << message << "\"";
  }
}

TEST(SweepSpec, GridRejectsDistribution) {
  const char* text = R"(
[sweep]
base = "c.toml"
method = "one-at-a-time"
seed = 3
[[sweep.parameters]]
key = "control.TO"
values = [1]
)";
  EXPECT_NE(ErrorOf(text).find("sweep.seed is for method = \"monte-carlo\" only"), std::string::npos)
      << ErrorOf(text);
}

TEST(SweepSpec, TextIsScreenedBeforeToml) {
  // Was: the spec went to toml++ unscreened, so its known defects (an assertion on "[\0"
  // and "[+", undefined behaviour on a bare "И") were reachable through `drogue sweep`;
  // now the screen of the TOML case reader refuses them first, naming line and column.
  const std::string nul_header = std::string("[sweep]\n[") + '\0';
  EXPECT_NE(ErrorOf(nul_header).find("spec.toml: line 2, column 2: "), std::string::npos);
  EXPECT_NE(ErrorOf("[+").find("line 1, column 2: a line starting with '['"), std::string::npos)
      << ErrorOf("[+");
  EXPECT_NE(ErrorOf("[sweep]\nbase = И\n").find("line 2, column 8: a non-ASCII character"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit("samples = 40", "samples = 4 0")).find("TOML syntax error at line 4"),
            std::string::npos);
}

TEST(SweepSpec, FileIsReadAsTheCaseReadersReadTheirs) {
  // Was: any path was read whole with an ifstream (a directory gave "sweep is missing", a
  // device such as /dev/zero grew memory without bound); now the case readers' size cap
  // and checks apply (core/io/input_file.h).
  std::string message;
  try {
    ReadSweepSpec(DROGUE_DATA_DIR);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("is a directory, not a sweep spec"), std::string::npos) << message;
  message.clear();
  try {
    ReadSweepSpec("/dev/zero");
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("/dev/zero"), std::string::npos) << message;
}

}  // namespace
}  // namespace drogue::core::io
