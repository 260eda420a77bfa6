#pragma once
/// @file
/// A small tree for the physics tests: three rigid bodies (a booster, a confluence, a
/// canopy) and a riser of beads, joined by tension-only links with damping and attachments
/// off the c.g., spinning and moving apart so that links go taut and slack. SI.

#include <cmath>
#include <vector>

#include "core/multibody/multibody_model.h"
#include "core/multibody/riser.h"

namespace drogue::core::multibody::test {

/// A kTable law through (0, 0) with a stiffening second segment, continued past its last
/// point (the motions here strain it to ~40 %: these tests are of conservation, not of the
/// table's end, which stops a run unless the law extrapolates, issue 22).
inline multibody::LinkLaw TableLaw(double rest_length, double load_at_1pct, double damping) {
  multibody::LinkLaw law;
  law.extrapolate = true;
  law.strain = {0.0, 0.01, 0.05};
  law.load_N = {0.0, load_at_1pct, 8.0 * load_at_1pct};
  law.rest_length_m = rest_length;
  law.damping_Ns_per_m = damping;
  return law;
}

inline multibody::Node Body(const char* name, double mass, const Eigen::Vector3d& inertia_diag,
                 double product) {
  multibody::Node n;
  n.name = name;
  n.mass_kg = mass;
  n.I_Bcm_B = inertia_diag.asDiagonal();
  n.I_Bcm_B(0, 1) = n.I_Bcm_B(1, 0) = product;  // not principal axes
  return n;
}

/// The tree and its initial state (beads placed along their chord). `gravity`: constant g
/// [m/s²] (0: none).
struct ChainCase {
  multibody::Model model;
  std::vector<multibody::NodeInitialState> initial;
};

inline ChainCase MakeChain(int beads, double gravity, double damping) {
  ChainCase c;
  multibody::Model& m = c.model;
  m.nodes = {Body("booster", 300.0, {40.0, 300.0, 320.0}, 5.0),
             Body("confluence", 8.0, {0.5, 0.6, 0.7}, 0.05),
             Body("canopy", 20.0, {6.0, 4.0, 4.5}, -0.3)};
  m.gravity.law = models::GravityData::Law::kConstant;
  m.gravity.g = gravity;
  // Booster → confluence: a riser with beads; confluence → canopy: a plain link; a second,
  // branch link from the booster's side to the canopy (a tree with a loop is allowed too).
  multibody::Riser riser;
  riser.name = "riser";
  riser.a = multibody::LinkEnd{0, Eigen::Vector3d(2.0, 0.3, -0.1)};
  riser.b = multibody::LinkEnd{1, Eigen::Vector3d(-0.2, 0.0, 0.05)};
  riser.law = TableLaw(6.0, 2.0e3, damping);
  riser.mass_per_length_kg_per_m = 0.2;
  riser.bead_count = beads;
  const multibody::ExpandedRiser expanded = multibody::ExpandRiser(riser, &m);
  multibody::Link lines;
  lines.name = "lines";
  lines.a = multibody::LinkEnd{1, Eigen::Vector3d(0.2, 0.0, 0.0)};
  lines.b = multibody::LinkEnd{2, Eigen::Vector3d(-0.8, 0.1, 0.0)};
  lines.law = TableLaw(3.0, 1.0e3, 0.5 * damping);
  m.links.push_back(lines);

  c.initial.resize(m.nodes.size());
  const double h = std::sqrt(0.5);
  c.initial[0].p_IBcm_I = Eigen::Vector3d(0.0, 0.0, 1000.0);
  c.initial[0].v_IBcm_I = Eigen::Vector3d(1.0, -0.5, -20.0);
  c.initial[0].q_IB = Eigen::Quaterniond(h, 0.0, h, 0.0).normalized();
  c.initial[0].w_IB_B = Eigen::Vector3d(0.3, -0.2, 0.4);
  c.initial[1].p_IBcm_I = Eigen::Vector3d(0.5, 0.2, 1006.5);
  c.initial[1].v_IBcm_I = Eigen::Vector3d(-1.0, 1.5, -14.0);
  c.initial[1].q_IB = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  c.initial[1].w_IB_B = Eigen::Vector3d(-1.0, 2.0, 0.5);
  c.initial[2].p_IBcm_I = Eigen::Vector3d(0.3, -0.4, 1010.2);
  c.initial[2].v_IBcm_I = Eigen::Vector3d(0.5, 0.0, -12.0);
  c.initial[2].q_IB = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5).normalized();
  c.initial[2].w_IB_B = Eigen::Vector3d(0.8, -0.6, 1.2);
  multibody::PlaceRiserBeads(m, riser, expanded, &c.initial);
  // Give the beads a transverse velocity of their own: the riser whips.
  for (std::size_t i = 0; i < expanded.beads.size(); ++i) {
    c.initial[static_cast<std::size_t>(expanded.beads[i])].v_IBcm_I +=
        Eigen::Vector3d(std::sin(1.0 + static_cast<double>(i)), 0.7, 0.0);
  }
  return c;
}

}  // namespace drogue::core::multibody::test
