/// n → 0 mass: a riser of bead_count = 0 is the massless link exactly (bit for bit, the same
/// trajectory as a model given the link directly); a riser of tiny mass (n = 1..3 beads)
/// reproduces the massless link's trajectory to within what its mass can change.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/multibody/riser.h"
#include "core/numerics/integrators.h"

using drogue::core::multibody::DragAreaOpening;
using drogue::core::multibody::ExpandRiser;
using drogue::core::multibody::ExpandedRiser;
using drogue::core::models::GravityData;
using drogue::core::multibody::Link;
using drogue::core::multibody::LinkEnd;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::multibody::PlaceRiserBeads;
using drogue::core::multibody::Riser;
using drogue::core::numerics::Rk4Step;

namespace drogue::core::multibody {
namespace {

constexpr double kStep = 1e-4;     // [s] RK4 (the lightest bead's period ~4 ms at n = 3)
constexpr double kDuration = 2.0;  // [s] a few snatch cycles of the pair

/// Two bodies falling apart on a spring (no damping: a massive segment's damper (n+1)·c on a
/// light bead would be stiff for explicit RK4).
struct Pair {
  Model model;
  std::vector<NodeInitialState> initial;
  Riser riser;
};

Pair MakePair(int beads, double mass_per_length) {
  Pair p;
  Node booster;
  booster.name = "booster";
  booster.mass_kg = 120.0;
  booster.I_Bcm_B = Eigen::Vector3d(10.0, 60.0, 65.0).asDiagonal();
  Node canopy;
  canopy.name = "canopy";
  canopy.kind = Node::Kind::kPointMass;
  canopy.mass_kg = 6.0;
  canopy.aero.kind = NodeAero::Kind::kDragArea;
  canopy.aero.drag_area = DragAreaOpening{4.0, 4.0, 0.0, 0.0};
  p.model.nodes = {booster, canopy};
  p.model.gravity.law = GravityData::Law::kConstant;
  p.model.gravity.g = 9.80665;
  p.riser.name = "riser";
  p.riser.a = LinkEnd{0, Eigen::Vector3d(1.5, 0.0, 0.2)};
  p.riser.b = LinkEnd{1, Eigen::Vector3d::Zero()};
  p.riser.law.strain = {0.0, 0.02, 0.1};
  p.riser.law.load_N = {0.0, 800.0, 9000.0};
  p.riser.law.extrapolate = true;  // the snatch passes 10 %: a test of the limit, not the table's end
  p.riser.law.rest_length_m = 5.0;
  p.riser.mass_per_length_kg_per_m = mass_per_length;
  p.riser.bead_count = beads;
  const ExpandedRiser parts = ExpandRiser(p.riser, &p.model);
  p.initial.resize(2);
  p.initial[0].p_IBcm_I = Eigen::Vector3d(0.0, 0.0, 2000.0);
  p.initial[0].v_IBcm_I = Eigen::Vector3d(3.0, 0.0, -45.0);
  p.initial[0].q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitY()));
  p.initial[0].w_IB_B = Eigen::Vector3d(0.1, 0.4, -0.2);
  p.initial[1].p_IBcm_I = Eigen::Vector3d(1.0, 0.5, 2006.0);
  p.initial[1].v_IBcm_I = Eigen::Vector3d(2.0, 0.5, -25.0);
  PlaceRiserBeads(p.model, p.riser, parts, &p.initial);
  return p;
}

std::vector<Eigen::VectorXd> Trajectory(const MultibodySystem& system, Eigen::VectorXd x) {
  std::vector<Eigen::VectorXd> rows;
  const long n = static_cast<long>(kDuration / kStep);
  for (long i = 0; i < n; ++i) {
    Rk4Step(system, static_cast<double>(i) * kStep, kStep, &x);
    rows.push_back(x);
  }
  return rows;
}

TEST(MultibodyMasslessLimit, NoBeadsIsTheMasslessLinkExactly) {
  const Pair riser = MakePair(0, 0.3);  // μ is ignored without beads
  ASSERT_EQ(riser.model.links.size(), 1u);
  Model direct = riser.model;
  direct.links = {Link{"riser", riser.riser.a, riser.riser.b, riser.riser.law}};
  const MultibodySystem a(riser.model), b(direct);
  const auto ra = Trajectory(a, a.PackState(riser.initial));
  const auto rb = Trajectory(b, b.PackState(riser.initial));
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    for (int k = 0; k < ra[i].size(); ++k) ASSERT_EQ(ra[i](k), rb[i](k)) << i << " " << k;
  }
}

TEST(MultibodyMasslessLimit, TinyMassRiserTracksTheMasslessLink) {
  /// A riser of 5 g against 126 kg of bodies. The bodies' c.g. move apart from the massless
  /// link's by what the riser's inertia changes, linear in its mass: measured 5.4e-4 to
  /// 6.8e-4 m over 2 s for n = 1..3 (snatches of ~0.5 m amplitude).
  constexpr double kMuTiny = 1e-3;        // [kg/m]
  constexpr double kPositionTol = 2e-3;   // [m] the bodies' c.g. over 2 s
  /// The riser's mass does show, in proportion: a 1000× heavier riser (5 kg) moves the bodies
  /// by ~400× more (measured 0.28 to 0.42 m; not 1000×: the response is not linear that far).
  constexpr double kMuHeavy = 1.0;        // [kg/m]
  constexpr double kMinHeavyRatio = 100.0;
  const Pair massless = MakePair(0, 0.0);
  const MultibodySystem reference_system(massless.model);
  const auto reference = Trajectory(reference_system, reference_system.PackState(massless.initial));
  for (int beads = 1; beads <= 3; ++beads) {
    double worst_tiny = 0.0, worst_heavy = 0.0;
    for (const double mu : {kMuTiny, kMuHeavy}) {
      const Pair p = MakePair(beads, mu);
      const MultibodySystem system(p.model);
      const auto rows = Trajectory(system, system.PackState(p.initial));
      double worst = 0.0;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        for (int node = 0; node < 2; ++node) {
          const auto a = rows[i].segment<3>(system.layout().offset(node));
          const auto b = reference[i].segment<3>(reference_system.layout().offset(node));
          worst = std::max(worst, (a - b).norm());
        }
      }
      (mu == kMuTiny ? worst_tiny : worst_heavy) = worst;
    }
    std::printf("n = %d: max body position difference %.3e m (mu %.0e), %.3e m (mu %.0e)\n",
                beads, worst_tiny, kMuTiny, worst_heavy, kMuHeavy);
    EXPECT_LT(worst_tiny, kPositionTol) << beads;
    EXPECT_GT(worst_heavy, kMinHeavyRatio * worst_tiny) << beads;
  }
}

}  // namespace
}  // namespace drogue::core::multibody
