/// MultibodySystem::CalcLinks (every link at one state, each node unpacked once: the peak
/// tracker's and the rows' path) gives exactly CalcLink's values link by link (issue 25).

#include <vector>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/numerics/integrators.h"
#include "tests/core/multibody/chain_model.h"

using drogue::core::multibody::LinkState;
using drogue::core::multibody::MultibodySystem;
using drogue::core::numerics::Rk4Step;

namespace drogue::core::multibody {
namespace {

TEST(MultibodyLinkStates, AllLinksAtOnceAreEachLinksOwn) {
  const test::ChainCase c = test::MakeChain(4, 9.81, 30.0);
  const MultibodySystem system(c.model);
  Eigen::VectorXd x = system.PackState(c.initial);
  std::vector<LinkState> links;
  int taut = 0, compared = 0;
  for (int i = 0; i < 400; ++i) {  // 0.4 s: links going taut and slack, with rates
    const double t = i * 1e-3;
    system.CalcLinks(t, x, &links);
    ASSERT_EQ(links.size(), c.model.links.size());
    for (int l = 0; l < static_cast<int>(links.size()); ++l) {
      const LinkState one = system.CalcLink(t, x, l);
      // The same arithmetic on the same unpacked nodes: bit for bit.
      EXPECT_EQ(links[static_cast<std::size_t>(l)].tension_N, one.tension_N) << l << " " << t;
      EXPECT_EQ(links[static_cast<std::size_t>(l)].length_m, one.length_m) << l << " " << t;
      EXPECT_EQ(links[static_cast<std::size_t>(l)].length_rate_m_s, one.length_rate_m_s);
      EXPECT_EQ(links[static_cast<std::size_t>(l)].slack, one.slack);
      if (!one.slack) ++taut;
      ++compared;
    }
    Rk4Step(system, t, 1e-3, &x);
  }
  EXPECT_GT(taut, compared / 4);  // the comparison covers loaded links, not only slack ones
}

}  // namespace
}  // namespace drogue::core::multibody
