// The sample's booster passes vertical twice (θ up through 90° at ~1.75 s, back down at
// ~4.7 s) and its drogue starts at θp = 275°. The quaternion rows' Euler angles, extracted on
// the branch nearest the previous row (EulerBranch::kContinuous, the default), overlay the
// legacy's integrated angles through both passages within compare's attitude threshold; the
// principal branch (θ in [−90°, 90°]) does not: the same attitude drawn up to 180° apart.
#include <cmath>
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/compare/divergence.h"
#include "core/io/read_case.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue {
namespace {

namespace col = core::output::col;
using core::output::OutputRow;

/// Row times of the two runs are t0 + k·0.01 s up to the rounding of their sums.
constexpr double kSameTime = 1e-6;

core::models::Case Sample() {
  return core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml")
      .at(0);
}

/// Every legacy row (after the ETA1 step cut at ~1.73 s its rows leave the 0.01 s grid).
std::vector<OutputRow> LegacyRows(const core::models::Case& c) {
  std::vector<OutputRow> rows;
  const legacy_euler::RunSummary s = legacy_euler::RunLegacy(
      c, legacy_euler::LegacyOptions{}, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_NE(s.reason, legacy_euler::EndReason::kError) << s.error;
  return rows;
}

std::vector<OutputRow> QuaternionRows(const core::models::Case& c, core::quaternion::EulerBranch branch) {
  core::quaternion::QuaternionOptions o;
  o.euler_branch = branch;
  // The listing's decelerator damping, like for like with legacy_euler (the roll-invariant
  // default differs from it by up to 0.6° in θ on the sample: a physics difference, not the
  // branch this test is about).
  o.decelerator_damping = core::models::DeceleratorDamping::kListing;
  std::vector<OutputRow> rows;
  core::quaternion::RunQuaternion(c, o, [&](const OutputRow& r) { rows.push_back(r); });
  return rows;
}

/// The largest |quaternion − legacy| [rad] of each angle column over the legacy rows, the
/// quaternion rows (every 0.01 s) linearly interpolated to the legacy's times: that adds at
/// most h²/8·max|θ̈| ≈ 1e-4/8 · 2 rad/s² ≈ 3e-5 rad (0.002°) on the sample.
std::map<std::string, double> LargestDifferences(const std::vector<OutputRow>& q,
                                                 const std::vector<OutputRow>& l) {
  const std::map<std::string, std::size_t> angles = {
      {"PSIE", col::PSIE}, {"THEE", col::THEE}, {"PHIE", col::PHIE},
      {"PSIPE", col::PSIPE}, {"THEPE", col::THEPE}};
  std::map<std::string, double> out;
  for (const auto& [name, k] : angles) out[name] = 0;
  std::size_t i = 0;
  for (const OutputRow& r : l) {
    const double t = r[col::T];
    while (i + 2 < q.size() && q[i + 1][col::T] < t) ++i;
    if (t < q[i][col::T] - kSameTime || t > q[i + 1][col::T] + kSameTime) continue;
    const double w = (t - q[i][col::T]) / (q[i + 1][col::T] - q[i][col::T]);
    for (const auto& [name, k] : angles) {
      const double qa = q[i][k] + w * (q[i + 1][k] - q[i][k]);
      out[name] = std::max(out[name], std::abs(qa - r[k]));
    }
  }
  return out;
}

TEST(EulerOverlay, SampleEulerColumnsOverlayTheLegacyThroughBothPassages) {
  const core::models::Case c = Sample();
  const std::vector<OutputRow> q = QuaternionRows(c, core::quaternion::EulerBranch::kContinuous);
  ASSERT_EQ(q.size(), 501u);
  const std::vector<OutputRow> legacy = LegacyRows(c);
  ASSERT_GT(legacy.size(), 500u);
  // Both passages are in the run: the legacy θ crosses 90° upward and then downward.
  int crossings = 0;
  double previous = legacy.front()[col::THEE];
  for (const OutputRow& r : legacy) {
    if ((previous - M_PI / 2) * (r[col::THEE] - M_PI / 2) < 0) ++crossings;
    previous = r[col::THEE];
  }
  ASSERT_EQ(crossings, 2);

  const double threshold =
      core::compare::DefaultThresholds()[static_cast<std::size_t>(
          core::compare::Quantity::kAttitude)];  // 0.1°
  for (const auto& [name, d] : LargestDifferences(q, legacy)) {
    EXPECT_LT(d, threshold) << name << ": " << d * 180 / M_PI << " deg";
  }
  // The principal branch: θ turns back at 90° while the legacy's goes on, ψ and φ jump by
  // 180°, θp reads −85° for 275°.
  const std::map<std::string, double> principal = LargestDifferences(
      QuaternionRows(c, core::quaternion::EulerBranch::kPrincipal), legacy);
  EXPECT_GT(principal.at("THEE"), M_PI / 4);
  EXPECT_GT(principal.at("PSIE"), M_PI / 2);
  EXPECT_GT(principal.at("THEPE"), M_PI);
}

}  // namespace
}  // namespace drogue
