// The one physics difference between the formulations that the sample case does not show:
// the 1974 decelerator has no roll DOF (its body roll rate is −ψ̇p sin θp by construction),
// while the quaternion decelerator spins freely behind its swivel. With the drogue yawing the
// difference appears; planar it does not (docs/quaternion-formulation.md).

#include <string>

#include <gtest/gtest.h>

#include "core/compare/divergence.h"
#include "core/io/read_case.h"
#include "core/models/units.h"
#include "core/compare/comparison.h"

namespace drogue::core::compare {
namespace {

using core::compare::Quantity;

double MaxDifference(const core::models::Case& c, Quantity q) {
  ComparisonSettings s;
  s.error_factor = 0;
  // Fine legacy step and double trig: what remains is formulation and physics.
  s.legacy.dt1_override = 0.001;
  s.legacy.single_precision_trig = false;
  const Comparison cmp = RunComparison(c, s);
  EXPECT_FALSE(cmp.failed());
  return cmp.divergence.stats[static_cast<std::size_t>(q)].max;
}

TEST(DeceleratorRollTest, YawingDrogueShowsTheMissingRollDof) {
  core::models::Case planar =
      core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  planar.control.ttt = 1.0;
  core::models::Case yawing = planar;
  yawing.initial.psi_p_dot = 30.0 * core::models::units::kRadianPerDegree;
  const double planar_axis = MaxDifference(planar, Quantity::kDeceleratorAxis);
  const double yawing_axis = MaxDifference(yawing, Quantity::kDeceleratorAxis);
  // Measured when written: 5.1e-4° planar (step and the 1974 damper push), 0.27° yawing.
  EXPECT_LT(planar_axis, 0.01 * core::models::units::kRadianPerDegree);
  EXPECT_GT(yawing_axis, 100.0 * planar_axis);
}

}  // namespace
}  // namespace drogue::core::compare
