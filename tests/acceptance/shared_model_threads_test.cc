/// One model shared by several threads (docs/conventions.md §4, issue 7 item 1): for the sample deck and
/// every case of data/cases/, each formulation's model is built once and run by
/// kThreadsPerModel std::threads at once — the quaternion model with RK4 and DP5(4) options
/// in alternate threads — and every thread's rows, bit for bit (memcmp of the doubles), and
/// its summary equal a serial run of the Case. A model that held run state (a latch, a log,
/// a counter) would mix the threads' runs and fail here; under ThreadSanitizer the same
/// test reports any write to shared data.

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/error.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue {
namespace {

using Rows = std::vector<core::output::OutputRow>;

/// Threads per shared model: more than the two cores of the reference machine, so that the
/// runs interleave.
constexpr int kThreadsPerModel = 4;

/// [s] End time of every run: long enough to cover the sample's deployment, inflation and
/// tether stretch (TFI ≈ 0.5 s) and the free tumbles' first passages, short enough to keep
/// the suite fast.
constexpr double kEndTime = 1.0;

std::vector<core::models::Case> TestCases() {
  const std::string data = DROGUE_DATA_DIR;
  std::vector<core::models::Case> cases;
  cases.push_back(core::io::ReadCases(data + "/sample/sample_54ft_drogue.deck").at(0));
  std::vector<std::string> tomls;
  for (const auto& entry : std::filesystem::directory_iterator(data + "/cases")) {
    if (entry.path().extension() == ".toml") tomls.push_back(entry.path().string());
  }
  std::sort(tomls.begin(), tomls.end());
  for (const std::string& path : tomls) cases.push_back(core::io::ReadCase(path));
  for (core::models::Case& c : cases) c.control.ttt = std::min(c.control.ttt, kEndTime);
  return cases;
}

/// True when both row sets have the same number of rows with the same bits.
bool BitIdentical(const Rows& a, const Rows& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(core::output::OutputRow)) == 0);
}

bool BitIdentical(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

struct QuaternionResult {
  core::quaternion::RunSummary summary;
  Rows rows;
};

core::quaternion::QuaternionOptions QuaternionOptionsFor(int thread) {
  core::quaternion::QuaternionOptions o;
  o.integrator = thread % 2 == 0 ? core::quaternion::QuaternionIntegrator::kRk4
                                 : core::quaternion::QuaternionIntegrator::kDormandPrince54;
  return o;
}

TEST(SharedModelThreads, QuaternionRunsOfOneModelAreBitIdenticalToSerialRuns) {
  for (const core::models::Case& c : TestCases()) {
    SCOPED_TRACE(c.title);
    // Serial references, from the Case (a model of their own).
    std::vector<QuaternionResult> serial(2);
    for (int k = 0; k < 2; ++k) {
      serial[k].summary = core::quaternion::RunQuaternion(
          c, QuaternionOptionsFor(k), [&](const core::output::OutputRow& r) { serial[k].rows.push_back(r); });
      ASSERT_NE(serial[k].summary.reason, core::quaternion::EndReason::kError)
          << serial[k].summary.error;
      ASSERT_GT(serial[k].rows.size(), 1u);
    }
    const core::multibody::QuaternionModel model = core::quaternion::MakeQuaternionModel(c, core::quaternion::QuaternionOptions{});
    std::vector<QuaternionResult> results(kThreadsPerModel);
    std::vector<std::thread> threads;
    for (int i = 0; i < kThreadsPerModel; ++i) {
      threads.emplace_back([&model, &results, i] {
        QuaternionResult& out = results[static_cast<std::size_t>(i)];
        out.summary = core::quaternion::RunQuaternion(model, QuaternionOptionsFor(i),
                                          [&out](const core::output::OutputRow& r) { out.rows.push_back(r); });
      });
    }
    for (std::thread& t : threads) t.join();
    for (int i = 0; i < kThreadsPerModel; ++i) {
      const QuaternionResult& got = results[static_cast<std::size_t>(i)];
      const QuaternionResult& want = serial[static_cast<std::size_t>(i % 2)];
      SCOPED_TRACE("thread " + std::to_string(i) + ", " + want.summary.integrator);
      EXPECT_TRUE(BitIdentical(got.rows, want.rows));
      EXPECT_TRUE(BitIdentical(got.summary.final_state, want.summary.final_state));
      EXPECT_EQ(got.summary.rhs_evaluations, want.summary.rhs_evaluations);
      EXPECT_EQ(got.summary.steps, want.summary.steps);
      EXPECT_EQ(got.summary.clamping, want.summary.clamping);
      EXPECT_EQ(got.summary.final_inflation_state.latched,
                want.summary.final_inflation_state.latched);
      EXPECT_EQ(got.summary.final_inflation_state.stage_start_velocity,
                want.summary.final_inflation_state.stage_start_velocity);
    }
  }
}

TEST(SharedModelThreads, RunOfABuiltModelRejectsOtherMassRates) {
  const core::models::Case c = TestCases().at(0);
  const core::multibody::QuaternionModel model = core::quaternion::MakeQuaternionModel(c, core::quaternion::QuaternionOptions{});
  core::quaternion::QuaternionOptions kirchhoff;
  kirchhoff.mass_rates = core::models::ApparentMassRates::kKirchhoff;
  EXPECT_THROW(core::quaternion::RunQuaternion(model, kirchhoff, [](const core::output::OutputRow&) {}),
               core::models::InputError);
}

struct LegacyResult {
  legacy_euler::RunSummary summary;
  Rows rows;
};

TEST(SharedModelThreads, LegacyRunsOfOneModelAreBitIdenticalToSerialRuns) {
  for (const core::models::Case& c : TestCases()) {
    SCOPED_TRACE(c.title);
    LegacyResult serial;
    serial.summary = legacy_euler::RunLegacy(
        c, legacy_euler::LegacyOptions{}, [&](const core::output::OutputRow& r) { serial.rows.push_back(r); });
    ASSERT_NE(serial.summary.reason, legacy_euler::EndReason::kError) << serial.summary.error;
    ASSERT_GT(serial.rows.size(), 1u);
    const legacy_euler::LegacyModel model =
        legacy_euler::MakeLegacyModel(c, legacy_euler::LegacyOptions{});
    std::vector<LegacyResult> results(kThreadsPerModel);
    std::vector<std::thread> threads;
    for (int i = 0; i < kThreadsPerModel; ++i) {
      threads.emplace_back([&model, &results, i] {
        LegacyResult& out = results[static_cast<std::size_t>(i)];
        out.summary = legacy_euler::RunLegacy(
            model, [&out](const core::output::OutputRow& r) { out.rows.push_back(r); });
      });
    }
    for (std::thread& t : threads) t.join();
    for (int i = 0; i < kThreadsPerModel; ++i) {
      const LegacyResult& got = results[static_cast<std::size_t>(i)];
      SCOPED_TRACE("thread " + std::to_string(i));
      EXPECT_TRUE(BitIdentical(got.rows, serial.rows));
      EXPECT_EQ(got.summary.steps, serial.summary.steps);
      EXPECT_EQ(got.summary.tniny, serial.summary.tniny);
      EXPECT_EQ(got.summary.frozen_steps, serial.summary.frozen_steps);
      EXPECT_EQ(got.summary.windows.size(), serial.summary.windows.size());
      EXPECT_EQ(got.summary.clamping, serial.summary.clamping);
    }
  }
}

}  // namespace
}  // namespace drogue
