#pragma once
/// @file
/// The equations of motion of a multibody::Model — the quaternion Newton–Euler formulation of
/// core/quaternion/tethered_system.h generalized to a tree of rigid bodies and point masses
/// joined by tension-only links. The class holds only the immutable model (ẋ is a pure
/// function of t and x), so one instance may be shared by integrators and threads.
/// Everything on the path to ẋ is templated on the scalar T.
///
/// Per node, in this order: gravity at its c.g. (CalcGravity(model.gravity, Z) along −Z of
/// I), its aerodynamics (core/multibody/node_aero.h), then every link's tension in link order
/// at its two ends (T/L·p_ab on end a, the opposite on end b). Rigid bodies move by
/// core/quaternion/rigid_body_dynamics.h (WriteRigidBodyDerivative, or by division by the
/// principal moments for Node::principal_axes_division), point masses by F/m.
///
/// The pair as a special case: two rigid bodies (the second with principal_axes_division),
/// one LinkLaw::Form::kLinear link, constant gravity and no aerodynamics give
/// TetheredSystem<LinearTetherLaw>'s derivative bit for bit (tests/core/multibody/
/// pair_equivalence_test.cc). Not covered: the 1974 decelerator with inflation, apparent
/// mass, the quasilinear two-table tether and its case loads stays on TetheredSystem
/// (core/quaternion/quaternion_model.h); the legacy formulation stays the 1974 pair.

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/models/gravity.h"
#include "core/models/scalar_part.h"
#include "core/multibody/link_law.h"
#include "core/multibody/multibody_model.h"
#include "core/multibody/node_aero.h"
#include "core/multibody/node_kinematics.h"
#include "core/multibody/state_layout.h"
#include "core/quaternion/rigid_body_dynamics.h"
#include "core/quaternion/tethered_system.h"

namespace drogue::core::multibody {

template <typename T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

/// One link's geometry and load at a state.
struct LinkState {
  double length_m = 0.0;       ///< [m] distance between the two ends
  double length_rate_m_s = 0.0;  ///< [m/s] (0 while L ≤ L0: not evaluated)
  double tension_N = 0.0;      ///< [N] ≥ 0
  bool slack = true;
};

/// Power balance terms at one state (tests of energy accounting; every term in watts).
struct PowerBreakdown {
  /// [W] Σ over nodes of the aerodynamic force's power on the node's c.g. velocity plus its
  /// moment about the c.g. times ω (the work rate of the external non-gravity loads).
  double aerodynamic_W = 0.0;
  /// [W] ≥ 0: Σ over taut links of (T − F(L))·L̇, the rate at which the links take energy out
  /// beyond their strain energy: c·L̇² while T = F + c·L̇ > 0, −F·L̇ while the tension-only
  /// clamp holds T at 0 on a shortening stretched link.
  double dissipation_W = 0.0;
};

namespace multibody_internal {

/// One link's geometry and tension at one evaluation: TetheredSystem's TetherState, with
/// p_BtPc_I read as from end a's point to end b's (CalcTensionOnlyLink fills both).
template <typename T>
using LinkGeometry = TetherState<T>;

/// Everything one evaluation computes before the derivative is written.
template <typename T>
struct Evaluation {
  std::vector<NodeKinematics<T>> nodes;
  std::vector<LinkGeometry<T>> links;
  std::vector<ForceTorqueAboutCm<T>> aero;   ///< per node, node axes (about the c.g.)
  std::vector<ForceTorqueAboutCm<T>> total;  ///< per node, node axes (about the c.g.)
};

}  // namespace multibody_internal

class MultibodySystem {
 public:
  /// Validates `model` (InputError naming the node or link, the field and the value).
  explicit MultibodySystem(Model model);

  const Model& model() const { return model_; }
  const StateLayout& layout() const { return layout_; }
  int state_size() const { return layout_.size(); }

  /// ẋ = f(t, x); *xdot is resized to state_size().
  template <typename T>
  void CalcDerivative(double t, const VectorX<T>& x, VectorX<T>* xdot) const;
  /// The form the integrators call.
  void operator()(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const {
    CalcDerivative(t, x, &xdot);
  }
  /// Renormalizes every rigid body's quaternion (after each accepted step).
  void Project(Eigen::VectorXd* x) const;

  /// Link `link`'s length, rate and tension at (t, x).
  LinkState CalcLink(double t, const Eigen::VectorXd& x, int link) const;
  /// [m²] L² − L0² of link `link` at (t, x): the event function of line stretch (rises
  /// through 0 when the link's length reaches its rest length; as TetheredSystem's
  /// CalcTetherStretchFunction, with L² as computed for the slack test).
  double CalcLinkStretchFunction(double t, const Eigen::VectorXd& x, int link) const;
  /// [Pa] ½ρ|u|² of node `node` (u air-relative, at its c.g.).
  double CalcDynamicPressure(double t, const Eigen::VectorXd& x, int node) const;

  /// The state of the given per-node initial states (one per node), and back.
  Eigen::VectorXd PackState(const std::vector<NodeInitialState>& nodes) const;
  std::vector<NodeInitialState> UnpackState(const Eigen::VectorXd& x) const;

  /// [J] Σ ½m|v|² + ½ωᵀIω.
  double CalcKineticEnergy(const Eigen::VectorXd& x) const;
  /// [J] Σ m·Φ(Z) at each c.g. (CalcGravityPotential of the model's gravity law).
  double CalcGravityPotential(const Eigen::VectorXd& x) const;
  /// [J] Σ over links of the strain energy at their lengths (CalcLinkStrainEnergy).
  double CalcElasticEnergy(const Eigen::VectorXd& x) const;
  /// The aerodynamic and dissipated powers at (t, x): d/dt(kinetic + gravity potential +
  /// elastic) = aerodynamic_W − dissipation_W along any solution.
  PowerBreakdown CalcPowers(double t, const Eigen::VectorXd& x) const;
  /// [kg m/s] Σ m v, inertial.
  Eigen::Vector3d CalcLinearMomentum(const Eigen::VectorXd& x) const;
  /// [kg m²/s] Σ m p × v + R_IB I ω about the inertial origin, inertial axes.
  Eigen::Vector3d CalcAngularMomentum(const Eigen::VectorXd& x) const;

 private:
  template <typename T>
  multibody_internal::Evaluation<T> Evaluate(double t, const VectorX<T>& x) const;
  template <typename T>
  multibody_internal::LinkGeometry<T> CalcLinkGeometry(
      const Link& link, const std::vector<NodeKinematics<T>>& nodes) const;
  // The unit chord between the far ends of a cross-flow node's two tangent links (false when
  // they coincide).
  // Link `link`'s geometry at x (its two nodes unpacked; t is unused by every law yet).
  multibody_internal::LinkGeometry<double> CalcLinkAt(const Eigen::VectorXd& x, int link) const;
  template <typename T>
  bool CalcChord(int node, const std::vector<NodeKinematics<T>>& nodes, Vector3<T>* e_I) const;

  Model model_;
  StateLayout layout_;
  std::vector<RigidBodyModel> bodies_;  ///< per node (point masses: unused)
};

// ---------------------------------------------------------------------------------------

template <typename T>
multibody_internal::LinkGeometry<T> MultibodySystem::CalcLinkGeometry(
    const Link& link, const std::vector<NodeKinematics<T>>& nodes) const {
  const NodeKinematics<T>& ka = nodes[static_cast<std::size_t>(link.a.node)];
  const NodeKinematics<T>& kb = nodes[static_cast<std::size_t>(link.b.node)];
  return CalcTensionOnlyLink<T>(
      kb.PointPosition(link.b.p_BcmQ_B) - ka.PointPosition(link.a.p_BcmQ_B),
      link.law.rest_length_m,
      [&] {
        return Vector3<T>(kb.PointVelocity(link.b.p_BcmQ_B) - ka.PointVelocity(link.a.p_BcmQ_B));
      },
      [&](const T& length, const T& length_rate) {
        CheckLinkStrain(link, length);
        return CalcLinkTension(link.law, length, length_rate);
      });
}

template <typename T>
bool MultibodySystem::CalcChord(int node, const std::vector<NodeKinematics<T>>& nodes,
                                Vector3<T>* e_I) const {
  using std::sqrt;
  const NodeAero& aero = model_.nodes[static_cast<std::size_t>(node)].aero;
  Vector3<T> far[2];
  for (int s = 0; s < 2; ++s) {
    const Link& l = model_.links[static_cast<std::size_t>(aero.tangent_links[s])];
    const LinkEnd& end = l.a.node == node ? l.b : l.a;
    far[s] = nodes[static_cast<std::size_t>(end.node)].PointPosition(end.p_BcmQ_B);
  }
  // The free end bead of a riser released at that end has one link (given twice): its own
  // position to the link's far end.
  if (aero.tangent_links[0] == aero.tangent_links[1]) {
    far[0] = nodes[static_cast<std::size_t>(node)].body.p_IBcm_I;
  }
  const Vector3<T> d = far[1] - far[0];
  const T d2 = d.squaredNorm();
  if (!(ScalarPart(d2) > 0.0)) return false;
  *e_I = d / T(sqrt(d2));
  return true;
}

template <typename T>
multibody_internal::Evaluation<T> MultibodySystem::Evaluate(double t,
                                                            const VectorX<T>& x) const {
  const std::size_t n = model_.nodes.size();
  multibody_internal::Evaluation<T> e;
  e.nodes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    e.nodes.push_back(UnpackNode<T>(model_, layout_, static_cast<int>(i), x));
  }
  e.links.reserve(model_.links.size());
  for (const Link& link : model_.links) e.links.push_back(CalcLinkGeometry(link, e.nodes));

  e.aero.resize(n);
  e.total.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = model_.nodes[i];
    const NodeKinematics<T>& k = e.nodes[i];
    // Gravity at the c.g., along −Z.
    const T g = CalcGravity(model_.gravity, k.body.p_IBcm_I.z());
    const Vector3<T> w_I(T(0.0), T(0.0), -(node.mass_kg * g));
    e.total[i].f_B = k.ToNodeAxes(w_I);
    if (node.aero.kind == NodeAero::Kind::kNone) continue;
    Vector3<T> chord_I;
    const bool has_chord = node.aero.kind == NodeAero::Kind::kRiserCrossflow &&
                           CalcChord(static_cast<int>(i), e.nodes, &chord_I);
    AddNodeAero(node, model_.environment, t, k, has_chord ? &chord_I : nullptr, &e.aero[i]);
    e.total[i].f_B += e.aero[i].f_B;
    e.total[i].tau_Bcm_B += e.aero[i].tau_Bcm_B;
  }

  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    const multibody_internal::LinkGeometry<T>& s = e.links[l];
    if (s.slack) continue;
    const Link& link = model_.links[l];
    // On a's point toward b: +T u, u = p_ab/L; on b's point, −T u.
    const Vector3<T> f_a_I = (s.tension / s.length) * s.p_BtPc_I;
    const auto a = static_cast<std::size_t>(link.a.node);
    const auto b = static_cast<std::size_t>(link.b.node);
    if (e.nodes[a].rigid) {
      e.total[a].AddForceAt(Vector3<T>(e.nodes[a].R_BI * f_a_I),
                            link.a.p_BcmQ_B.template cast<T>());
    } else {
      e.total[a].f_B += f_a_I;
    }
    if (e.nodes[b].rigid) {
      e.total[b].AddForceAt(Vector3<T>(-(e.nodes[b].R_BI * f_a_I)),
                            link.b.p_BcmQ_B.template cast<T>());
    } else {
      e.total[b].f_B -= f_a_I;
    }
  }
  return e;
}

template <typename T>
void MultibodySystem::CalcDerivative(double t, const VectorX<T>& x, VectorX<T>* xdot) const {
  using RIdx = RigidBodyStateIndex;
  using PIdx = PointMassStateIndex;
  const multibody_internal::Evaluation<T> e = Evaluate(t, x);
  xdot->resize(layout_.size());
  VectorX<T>& d = *xdot;
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    const Node& node = model_.nodes[i];
    const int o = layout_.offset(static_cast<int>(i));
    const NodeKinematics<T>& k = e.nodes[i];
    const ForceTorqueAboutCm<T>& total = e.total[i];
    if (!k.rigid) {
      d.template segment<3>(o + PIdx::kPx) = k.body.v_IBcm_I;
      d.template segment<3>(o + PIdx::kVx) = total.f_B / node.mass_kg;
    } else if (node.principal_axes_division) {
      // TetheredSystem's plain decelerator (no apparent mass), term for term.
      d.template segment<3>(o + RIdx::kPx) = k.body.v_IBcm_I;
      d.template segment<4>(o + RIdx::kQ0) = CalcQuaternionRate(k.body.q_IB, k.body.w_IB_B);
      d.template segment<3>(o + RIdx::kVx) = (k.body.R_IB * total.f_B) / node.mass_kg;
      d.template segment<3>(o + RIdx::kWx) = CalcPrincipalAngularAcceleration(
          Eigen::Vector3d(node.I_Bcm_B.diagonal()), k.body.w_IB_B, total.tau_Bcm_B);
    } else {
      WriteRigidBodyDerivative(bodies_[i], k.body, total, &d, o);
    }
  }
}

}  // namespace drogue::core::multibody
