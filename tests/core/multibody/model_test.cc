/// The multibody model's pieces: the link law's tension and strain energy, riser expansion
/// and bead placement, validation messages, and the derivative through ceres::Jet.

#include <cmath>
#include <string>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "core/models/error.h"
#include "core/multibody/link_law.h"
#include "core/multibody/model_validation.h"
#include "core/multibody/multibody_system.h"
#include "core/multibody/riser.h"
#include "tests/core/multibody/chain_model.h"

using drogue::core::multibody::CalcLinkStrainEnergy;
using drogue::core::multibody::CalcLinkTension;
using drogue::core::multibody::DragAreaOpening;
using drogue::core::multibody::ExpandRiser;
using drogue::core::multibody::ExpandedRiser;
using drogue::core::models::GravityData;
using drogue::core::models::InputError;
using drogue::core::multibody::Link;
using drogue::core::multibody::LinkEnd;
using drogue::core::multibody::LinkLaw;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::multibody::PlaceRiserBeads;
using drogue::core::multibody::Riser;
using drogue::core::multibody::ValidateModel;
using drogue::core::multibody::VectorX;
using drogue::core::models::WindModel;

namespace drogue::core::multibody {
namespace {

LinkLaw Table() {
  LinkLaw law;
  law.strain = {0.0, 0.1, 0.3};
  law.load_N = {0.0, 100.0, 500.0};
  law.rest_length_m = 2.0;
  law.damping_Ns_per_m = 10.0;
  return law;
}

/// The strain (L − L0)/L0 is rounded once: values agree with the hand figures to ~1e-15.
constexpr double kRoundingRelTol = 1e-13;

void ExpectClose(double actual, double expected) {
  EXPECT_NEAR(actual, expected, kRoundingRelTol * std::abs(expected));
}

TEST(LinkLaw, TableTensionAndEnergy) {
  const LinkLaw law = Table();
  // ε = 0.05: half the first segment; ε = 0.2: half the second; ε = 0.4: extrapolated.
  ExpectClose(CalcLinkTension(law, 2.1, 0.0), 50.0);
  ExpectClose(CalcLinkTension(law, 2.4, 0.0), 300.0);
  ExpectClose(CalcLinkTension(law, 2.8, 0.0), 700.0);
  ExpectClose(CalcLinkTension(law, 2.1, -1.0), 40.0);  // + c·L̇
  // E = L0 ∫ F dε: 2·(½·50·0.05) = 2.5 J; at ε = 0.2: 2·(5 + ½(100 + 300)·0.1) = 50 J.
  ExpectClose(CalcLinkStrainEnergy(law, 2.1), 2.5);
  ExpectClose(CalcLinkStrainEnergy(law, 2.4), 50.0);
  EXPECT_DOUBLE_EQ(CalcLinkStrainEnergy(law, 1.9), 0.0);
  // dE/dL = F, through a Jet.
  using J = ceres::Jet<double, 1>;
  for (const double length : {2.05, 2.3, 2.7}) {
    const J e = CalcLinkStrainEnergy(law, J(length, 0));
    EXPECT_NEAR(e.v[0], CalcLinkTension(law, length, 0.0), 1e-9) << length;
  }
}

TEST(LinkLaw, LinearForm) {
  LinkLaw law;
  law.form = LinkLaw::Form::kLinear;
  law.stiffness_N_per_m = 1.5e6;
  law.damping_Ns_per_m = 1e4;
  law.rest_length_m = 2.0;
  EXPECT_EQ(CalcLinkTension(law, 2.3, -0.1), 1.5e6 * (2.3 - 2.0) + 1e4 * -0.1);
  ExpectClose(CalcLinkStrainEnergy(law, 2.3), 0.5 * 1.5e6 * 0.09);
}

TEST(Riser, ExpansionAndPlacement) {
  Model m;
  Node body;
  body.name = "a";
  m.nodes.push_back(body);
  body.name = "b";
  m.nodes.push_back(body);
  Riser r;
  r.name = "riser";
  r.a = LinkEnd{0, Eigen::Vector3d(1.0, 0.0, 0.0)};
  r.b = LinkEnd{1, Eigen::Vector3d(-1.0, 0.0, 0.0)};
  r.law = Table();
  r.mass_per_length_kg_per_m = 0.3;
  r.bead_count = 3;
  r.drag_coefficient = 1.2;
  r.diameter_m = 0.02;
  const ExpandedRiser parts = ExpandRiser(r, &m);
  ASSERT_EQ(parts.beads.size(), 3u);
  ASSERT_EQ(parts.links.size(), 4u);
  ASSERT_EQ(m.nodes.size(), 5u);
  ASSERT_EQ(m.links.size(), 4u);
  EXPECT_EQ(m.nodes[2].name, "riser/bead1");
  EXPECT_EQ(m.links[3].name, "riser/seg4");
  EXPECT_DOUBLE_EQ(m.nodes[3].mass_kg, 0.3 * 0.5);
  EXPECT_DOUBLE_EQ(m.nodes[3].aero.crossflow_area_m2, 1.2 * 0.02 * 0.5);
  EXPECT_EQ(m.nodes[3].aero.tangent_links[0], 1);
  EXPECT_EQ(m.nodes[3].aero.tangent_links[1], 2);
  EXPECT_DOUBLE_EQ(m.links[0].law.rest_length_m, 0.5);
  EXPECT_DOUBLE_EQ(m.links[0].law.damping_Ns_per_m, 40.0);
  EXPECT_EQ(m.links[0].a.node, 0);
  EXPECT_EQ(m.links[0].b.node, 2);
  EXPECT_EQ(m.links[3].a.node, 4);
  EXPECT_EQ(m.links[3].b.node, 1);
  EXPECT_NO_THROW(ValidateModel(m));

  std::vector<NodeInitialState> s(2);
  s[1].p_IBcm_I = Eigen::Vector3d(6.0, 0.0, 0.0);
  s[1].v_IBcm_I = Eigen::Vector3d(4.0, 0.0, 0.0);
  PlaceRiserBeads(m, r, parts, &s);
  ASSERT_EQ(s.size(), 5u);
  // Chord from (1, 0, 0) to (5, 0, 0): beads at 2, 3, 4; velocities 1, 2, 3.
  EXPECT_DOUBLE_EQ(s[2].p_IBcm_I.x(), 2.0);
  EXPECT_DOUBLE_EQ(s[4].p_IBcm_I.x(), 4.0);
  EXPECT_DOUBLE_EQ(s[3].v_IBcm_I.x(), 2.0);
}

/// The message of the InputError `f` throws.
template <class F>
std::string Message(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(ModelValidation, NamesTheNodeOrLinkTheFieldAndTheValue) {
  const Model good = test::MakeChain(2, 9.81, 1.0).model;
  EXPECT_NO_THROW(ValidateModel(good));
  const auto with = [&](auto change) {
    Model m = good;
    change(m);
    return Message([&] { ValidateModel(m); });
  };
  EXPECT_NE(with([](Model& m) { m.nodes[1].mass_kg = -2.0; }).find("\"confluence\": mass_kg = -2"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.nodes[0].I_Bcm_B(0, 2) = 1.0; }).find("I_Bcm_B"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.nodes[0].I_Bcm_B(0, 0) = -1.0; }).find("positive definite"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.links[0].b.node = 0; }).find("must differ"), std::string::npos);
  EXPECT_NE(with([](Model& m) { m.links[1].a.node = 9; }).find("\"riser/seg2\": a.node = 9"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.links[3].law.load_N[2] = 1.0; }).find("law.load_N[2] = 1"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.links[3].law.strain[0] = 0.001; }).find("law.strain[0]"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.links[3].law.rest_length_m = 0.0; }).find("rest_length_m = 0"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.links[3].law.damping_Ns_per_m = -1.0; }).find("damping"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.nodes[2].name = "booster"; }).find("must be unique"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) {
              m.nodes[2].aero.kind = NodeAero::Kind::kDragArea;
              m.nodes[2].aero.drag_area.to_m2 = -3.0;
            }).find("\"canopy\": aero.drag_area.to_m2 = -3"),
            std::string::npos);
  EXPECT_NE(with([](Model& m) { m.gravity.g = -1.0; }).find("gravity"), std::string::npos);
}

TEST(MultibodySystem, JetDerivativeMatchesTheDoubleOne) {
  using J = ceres::Jet<double, 2>;
  test::ChainCase c = test::MakeChain(2, 9.81, 5.0);
  c.model.nodes[2].aero.kind = NodeAero::Kind::kDragArea;
  c.model.nodes[2].aero.drag_area = DragAreaOpening{3.0, 3.0, 0.0, 0.0};
  const MultibodySystem system(c.model);
  Eigen::VectorXd x = system.PackState(c.initial);
  x(system.layout().offset(1) + 2) += 0.5;  // the riser taut
  Eigen::VectorXd xdot;
  system(0.0, x, xdot);
  VectorX<J> xj(x.size());
  for (int i = 0; i < x.size(); ++i) xj(i) = J(x(i));
  xj(2).v[0] = 1.0;  // ∂/∂ booster Z
  VectorX<J> xdot_j;
  system.CalcDerivative(0.0, xj, &xdot_j);
  // Eigen's products of Jets are not vectorized as those of doubles: the sums may round
  // differently in the last bits, and a bead's acceleration is the difference of two
  // tensions of ~1e4 N on 0.4 kg, so compare against the largest rate.
  const double scale = xdot.cwiseAbs().maxCoeff();
  for (int i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(xdot_j(i).a, xdot(i), kRoundingRelTol * scale) << i;
  }
  // The Jet's derivative against a central difference.
  constexpr double kDz = 1e-6;  // [m]
  // (a unit vector, not up(2) += kDz: GCC's -Wnull-dereference cannot see x is not empty)
  const Eigen::VectorXd e_z = Eigen::VectorXd::Unit(x.size(), 2);
  Eigen::VectorXd up = x + kDz * e_z, down = x - kDz * e_z, f_up, f_down;
  system(0.0, up, f_up);
  system(0.0, down, f_down);
  for (int i = 0; i < x.size(); ++i) {
    const double fd = (f_up(i) - f_down(i)) / (2.0 * kDz);
    EXPECT_NEAR(xdot_j(i).v[0], fd, 1e-5 * (1.0 + std::abs(fd))) << i;
  }
}

/// Drag of a point-mass canopy and cross-flow drag of a bead, against their hand formulas:
/// ½ρ|u|² CdS along −u (u air-relative), and ½ρ (Cd d ℓ)|u_n|² against the normal velocity.
TEST(NodeAero, DragAreaAndCrossflowByHand) {
  Model m;
  Node canopy;
  canopy.name = "canopy";
  canopy.kind = Node::Kind::kPointMass;
  canopy.mass_kg = 10.0;
  canopy.aero.kind = NodeAero::Kind::kDragArea;
  canopy.aero.drag_area = DragAreaOpening{2.0, 6.0, 1.0, 2.0};  // 4 m² at t = 2 s
  Node end = canopy;
  end.name = "end";
  end.aero = NodeAero{};
  Node bead = end;
  bead.name = "bead";
  bead.mass_kg = 0.5;
  m.nodes = {canopy, end, bead};
  Link l0{"l0", LinkEnd{1, Eigen::Vector3d::Zero()}, LinkEnd{2, Eigen::Vector3d::Zero()}, Table()};
  Link l1{"l1", LinkEnd{2, Eigen::Vector3d::Zero()}, LinkEnd{0, Eigen::Vector3d::Zero()}, Table()};
  l0.law.rest_length_m = l1.law.rest_length_m = 100.0;  // slack: aero alone
  m.links = {l0, l1};
  m.nodes[2].aero.kind = NodeAero::Kind::kRiserCrossflow;
  m.nodes[2].aero.crossflow_area_m2 = 0.03;
  m.nodes[2].aero.tangent_links[0] = 0;
  m.nodes[2].aero.tangent_links[1] = 1;
  m.gravity.law = GravityData::Law::kConstant;
  m.gravity.g = 9.81;
  m.environment.wind.model = WindModel::kSteady;
  m.environment.wind.velocity = {3.0, 0.0, 0.0};
  const MultibodySystem system(m);
  std::vector<NodeInitialState> s(3);
  s[0].p_IBcm_I = Eigen::Vector3d(0.0, 0.0, 1000.0);
  s[0].v_IBcm_I = Eigen::Vector3d(3.0, 4.0, -12.0);  // air-relative (0, 4, −12)
  s[1].p_IBcm_I = Eigen::Vector3d(0.0, 0.0, 990.0);
  s[2].p_IBcm_I = Eigen::Vector3d(0.0, 0.0, 995.0);  // on the vertical chord
  s[2].v_IBcm_I = Eigen::Vector3d(3.0, -2.0, 7.0);   // air-relative (0, −2, 7): normal (0, −2, 0)
  const Eigen::VectorXd x = system.PackState(s);
  Eigen::VectorXd xdot;
  system(2.0, x, xdot);
  const double rho0 = m.environment.Atmosphere(1000.0).density;
  const Eigen::Vector3d u0(0.0, 4.0, -12.0);
  const Eigen::Vector3d g(0.0, 0.0, 9.81);
  const Eigen::Vector3d a0 = -0.5 * rho0 * 4.0 * u0.norm() * u0 / 10.0 - g;
  const double rho2 = m.environment.Atmosphere(995.0).density;
  const Eigen::Vector3d un(0.0, -2.0, 0.0);
  const Eigen::Vector3d a2 = -0.5 * rho2 * 0.03 * un.norm() * un / 0.5 - g;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(xdot(3 + k), a0(k), kRoundingRelTol * 100.0) << k;
    EXPECT_NEAR(xdot(system.layout().offset(2) + 3 + k), a2(k), kRoundingRelTol * 100.0) << k;
  }
  EXPECT_NEAR(system.CalcDynamicPressure(2.0, x, 0), 0.5 * rho0 * u0.squaredNorm(), 1e-9);
}

}  // namespace
}  // namespace drogue::core::multibody
