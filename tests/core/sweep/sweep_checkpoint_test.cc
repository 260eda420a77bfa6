// Tests core/sweep/sweep_checkpoint.h: samples come back bit-exactly (NaN, −0, ±inf, a
// subnormal; errors with blanks, newlines, '%' and non-ASCII bytes); a checkpoint whose key
// differs is refused naming the item and both values; a damaged one names its line.
#include "core/sweep/sweep_checkpoint.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

namespace fs = std::filesystem;

std::string Path(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_checkpoint_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::uint64_t Bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

const CheckpointKey kKey = {{"spec", "0123456789abcdef"}, {"--model", "quaternion"}};

std::string ErrorOf(const std::string& path, const CheckpointKey& key) {
  try {
    ReadCheckpoint(path, key);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepCheckpoint, SamplesComeBackBitExactly) {
  StoredSample a;
  a.ok = false;
  a.error = "rejected: tether.CCRIT = -0.01: must be >= 0\n100 % \xc3\xa9 =";
  a.arrays.emplace_back(std::nullopt);
  a.arrays.emplace_back(std::vector<double>{std::nan(""), -0.0, std::numeric_limits<double>::infinity(),
                                            -std::numeric_limits<double>::infinity(),
                                            std::numeric_limits<double>::denorm_min(), 0.1});
  StoredSample b;  // an empty error and an empty array
  b.arrays.emplace_back(std::vector<double>{});
  const std::string path = Path("round_trip.txt");
  WriteCheckpoint(path, kKey, {a, b});
  const std::vector<StoredSample> back = ReadCheckpoint(path, kKey);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_FALSE(back[0].ok);
  EXPECT_EQ(back[0].error, a.error);
  ASSERT_EQ(back[0].arrays.size(), 2u);
  EXPECT_FALSE(back[0].arrays[0].has_value());
  ASSERT_EQ(back[0].arrays[1]->size(), a.arrays[1]->size());
  for (std::size_t i = 0; i < a.arrays[1]->size(); ++i) {
    EXPECT_EQ(Bits((*back[0].arrays[1])[i]), Bits((*a.arrays[1])[i])) << i;
  }
  EXPECT_TRUE(back[1].ok);
  EXPECT_EQ(back[1].error, "");
  ASSERT_EQ(back[1].arrays.size(), 1u);
  EXPECT_TRUE(back[1].arrays[0].has_value() && back[1].arrays[0]->empty());
  EXPECT_FALSE(fs::exists(path + ".part")) << "the temporary is renamed";
}

TEST(SweepCheckpoint, AnotherKeyIsRefusedNamingTheItem) {
  const std::string path = Path("key.txt");
  WriteCheckpoint(path, kKey, {});
  const std::string e = ErrorOf(path, {{"spec", "0123456789abcdef"}, {"--model", "legacy"}});
  EXPECT_NE(e.find("--model differs: the folder's samples ran with quaternion, this sweep has legacy"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(path), std::string::npos) << e;
}

TEST(SweepCheckpoint, DamagedOrMissingIsAnInputErrorNamingTheLine) {
  const std::string path = Path("damaged.txt");
  StoredSample s;
  s.arrays.emplace_back(std::vector<double>{1.0});
  WriteCheckpoint(path, kKey, {s});
  std::ostringstream read;
  read << std::ifstream(path).rdbuf();
  std::string text = read.str();
  const std::size_t value = text.find("3ff0000000000000");
  ASSERT_NE(value, std::string::npos);
  text.replace(value, 16, "3ff00000zz000000");
  std::ofstream(path, std::ios::trunc) << text;
  const std::string e = ErrorOf(path, kKey);
  EXPECT_NE(e.find(path + ": line 5: '3ff00000zz000000' is not a value"), std::string::npos) << e;
  std::ofstream(path, std::ios::trunc) << text.substr(0, text.find("samples"));
  EXPECT_NE(ErrorOf(path, kKey).find("ends at line 3"), std::string::npos) << ErrorOf(path, kKey);
  EXPECT_NE(ErrorOf(Path("none.txt"), kKey).find("no interrupted sweep to resume"), std::string::npos);
}

TEST(SweepCheckpoint, ResultsOfBothKindsOfSweepRoundTrip) {
  SampleResult pair;
  pair.quaternion = MetricValues{};
  pair.quaternion->fill(0.25);
  pair.divergence = DivergenceValues{};
  pair.divergence->fill(-1.5);
  const SampleResult back = RestoreSample(StoreSample(pair), SweepRunOptions{});
  ASSERT_TRUE(back.quaternion && back.divergence);
  EXPECT_FALSE(back.legacy);
  EXPECT_EQ(*back.quaternion, *pair.quaternion);
  EXPECT_EQ(*back.divergence, *pair.divergence);

  SequenceSampleResult sequence;
  sequence.metrics = std::vector<double>{1.0, 2.0, 3.0};
  const SequenceSampleResult seq_back = RestoreSequenceSample(StoreSample(sequence), 3);
  EXPECT_EQ(*seq_back.metrics, *sequence.metrics);
  // A checkpoint of the other kind of sweep, or of another metric set, is refused.
  EXPECT_THROW(RestoreSequenceSample(StoreSample(sequence), 4), InputError);
  EXPECT_THROW(RestoreSample(StoreSample(sequence), SweepRunOptions{}), InputError);
  EXPECT_THROW(RestoreSequenceSample(StoreSample(pair), 3), InputError);
}

TEST(SweepCheckpoint, SequenceEnvelopeTracesRoundTrip) {
  // Issue 21: a sequence sweep with envelopes resumes with each sample's trace (2 points x
  // 2 columns here), bit for bit; a trace in a sweep without envelopes is refused.
  SequenceSweepOptions run;
  run.envelopes = true;
  run.envelope_grid.t0 = 0.0;
  run.envelope_grid.interval = 0.5;
  run.envelope_grid.points = 2;
  SequenceSampleResult sample;
  sample.metrics = std::vector<double>{1.0, 2.0, 3.0};
  sample.envelope = EnvelopeTrace(run.envelope_grid, {0, 1});
  sample.envelope.ObserveValues(0.0, {10.0, std::nan("")});
  sample.envelope.ObserveValues(0.5, {9.5, 1.0 / 3.0});
  const SequenceSampleResult back = RestoreSequenceSample(StoreSample(sample), 3, run, 2);
  ASSERT_EQ(back.envelope.values().size(), 4u);
  EXPECT_EQ(std::memcmp(back.envelope.values().data(), sample.envelope.values().data(),
                        4 * sizeof(double)), 0);
  EXPECT_EQ(*back.metrics, *sample.metrics);
  EXPECT_THROW(RestoreSequenceSample(StoreSample(sample), 3, SequenceSweepOptions{}, 2), InputError);
  EXPECT_THROW(RestoreSequenceSample(StoreSample(sample), 3, run, 3), InputError) << "3 columns";
}

}  // namespace
}  // namespace drogue::core::sweep
