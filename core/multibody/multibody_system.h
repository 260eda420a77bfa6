#pragma once
/// @file
/// The equations of motion of a multibody::Model — the quaternion Newton–Euler formulation of
/// a tree of rigid bodies and point masses joined by tension-only links. The class holds
/// only the model (ẋ is a pure function of t and x), so one instance may be shared by
/// integrators and threads — unless the model holds a Case1974Binding, whose laws read one
/// run's inflation latch (then it is that run's). Everything on the path to ẋ is templated
/// on the scalar T.
///
/// Per node, in this order: gravity at its c.g. (CalcGravity(model.gravity, Z) along −Z of
/// I), its aerodynamics (core/multibody/node_aero.h), then every link's tension in link order
/// at its two ends (T/L·p_ab on end a, the opposite on end b). Rigid bodies move by
/// core/models/rigid_body_dynamics.h (WriteRigidBodyDerivative, or by division by the
/// principal moments for Node::principal_axes_division), point masses by F/m, the 1974
/// decelerator (Node::kirchhoff) by the Kirchhoff equations with its apparent mass.
///
/// The 1974 pair (Model::case_1974, core/multibody/case_1974_laws.h): once per derivative,
/// before the links, the pair's environment (air and g at the forebody's O, the drag-area
/// history, the decelerator's mass properties) and CaseLoads' two body loads are computed;
/// the kForebody1974 and kDecelerator1974 nodes take those loads in place of gravity and
/// aerodynamics (the listing puts both bodies' weight with g at O), the kCase1974 link its
/// tension from CaseTetherLaw with the same environment. This is every quaternion run of a
/// 1974 deck or pair case (core/quaternion/quaternion_simulation.cc), term for term in the
/// operation order the pair's own system had. The legacy formulation stays the 1974 pair.

#include <array>
#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "core/models/gravity.h"
#include "core/models/scalar_part.h"
#include "core/multibody/canopy_apparent_mass.h"
#include "core/multibody/case_1974_laws.h"
#include "core/multibody/kirchhoff_decelerator.h"
#include "core/multibody/link_law.h"
#include "core/multibody/multibody_model.h"
#include "core/multibody/node_aero.h"
#include "core/multibody/node_kinematics.h"
#include "core/multibody/state_layout.h"
#include "core/multibody/tension_only_link.h"
#include "core/models/rigid_body_dynamics.h"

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

/// One node's loads at a state (the body loads of a sequence's peaks, load_peaks.h).
struct NodeLoads {
  /// [N] |F_aero|: the node's aerodynamic force (drag, riser cross-flow, the forebody tables'
  /// force; the 1974 pair's nodes: CaseLoads', their weight included); not the inertia of
  /// the air a canopy carries.
  double aero_N = 0.0;
  /// [N] |F − W|: the resultant of every external load but the node's weight at its c.g.
  /// (aerodynamics + links; the 1974 pair's nodes: with their weight, which CaseLoads holds).
  double body_load_N = 0.0;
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

/// One link's geometry and tension at one evaluation: a TetherState, with p_BtPc_I read as
/// from end a's point to end b's (CalcTensionOnlyLink fills both).
template <typename T>
using LinkGeometry = TetherState<T>;

/// What the 1974 pair's laws share in one evaluation (Model::case_1974).
template <typename T>
struct Case1974Evaluation {
  /// The tether law's stiffness scale and damping ratio: the caller's, or the binding's
  /// values (not copied: a CaseParameters holds the dispersion block).
  const CaseParameters<T>* parameters;
  DeceleratorEnvironment<T> env;     ///< set (and read) when the pair has a decelerator
  models::BodyLoad<T> forebody_load;         ///< CaseLoads' forebody load (at O, weight included)
  models::BodyLoad<T> decelerator_load;      ///< CaseLoads' decelerator load (at Po, weight included)

  /// The parameters `p` (which outlive the evaluation) and the environment env_of(p), built
  /// in place (env_of's result is not copied; it may point into `p`, as the environment's
  /// dispersion).
  template <class EnvOf>
  Case1974Evaluation(const CaseParameters<T>& p, EnvOf&& env_of)
      : parameters(&p), env(env_of(p)) {}
};

/// Everything one evaluation computes before the derivative is written, per node and per
/// link. kBodies: Eigen::Dynamic, vectors sized to the model (a thread's reusable scratch:
/// they keep their capacity); or a count of rigid bodies fixed at compile time with at most
/// kMaxPairLinks links, arrays held on the stack (FixedEvaluation: the 1974 pair's 26 or 13
/// states), so the pair's derivative reaches no thread-local storage, no vector and no
/// allocation, and its loops over nodes have a fixed trip count and no point-mass branches.
template <typename T, int kBodies = Eigen::Dynamic>
struct Evaluation {
  static constexpr int kBodyCount = kBodies;
  static constexpr bool kFixed = kBodies != Eigen::Dynamic;
  template <class E, int kCount>
  using Sequence =
      std::conditional_t<kFixed, std::array<E, (kCount > 0 ? kCount : 1)>, std::vector<E>>;
  using Kinematics = std::conditional_t<kFixed, RigidNodeKinematics<T>, NodeKinematics<T>>;
  Sequence<Kinematics, kBodies> nodes;
  Sequence<LinkGeometry<T>, 1> links;  ///< fixed: room for the pair's tether
  Sequence<models::ForceTorqueAboutCm<T>, kBodies> aero;   ///< per node, node axes (about the c.g.)
  Sequence<models::ForceTorqueAboutCm<T>, kBodies> total;  ///< per node, node axes (about the c.g.)
  /// [kg/m³] per node: the air density at its c.g. where its aerodynamics took it
  /// (has_rho_cg), for its canopy's apparent mass.
  Sequence<T, kBodies> rho_cg;
  Sequence<char, kBodies> has_rho_cg;
  /// Node i's rho_cg, or nullptr.
  const T* RhoAtCg(std::size_t i) const { return has_rho_cg[i] ? &rho_cg[i] : nullptr; }
  /// Engaged with Model::case_1974 only (built per evaluation: nothing of it for other models).
  std::optional<Case1974Evaluation<T>> pair;
  /// The binding's parameters at T when a Jet derivative takes none (pair->parameters then
  /// points here; in double they are the system's own).
  std::optional<CaseParameters<T>> own_parameters;

  /// The number of nodes of a model of `model_nodes` nodes (fixed: kBodies, which the caller
  /// has checked).
  static std::size_t NodeCount(std::size_t model_nodes) {
    if constexpr (kFixed) {
      static_cast<void>(model_nodes);
      return kBodies;
    } else {
      return model_nodes;
    }
  }
  /// Room for `node_count` nodes and `link_count` links (arrays: their fixed counts, which
  /// the caller has checked).
  void Size(std::size_t node_count, std::size_t link_count) {
    if constexpr (!kFixed) {
      nodes.resize(node_count);
      aero.resize(node_count);
      total.resize(node_count);
      rho_cg.resize(node_count);
      has_rho_cg.resize(node_count);
      links.resize(link_count);
    }
    static_cast<void>(node_count);
    static_cast<void>(link_count);
  }
};

/// The most links a FixedEvaluation holds: the 1974 pair's tether.
inline constexpr int kMaxPairLinks = 1;
/// The evaluation of a model of `kBodies` rigid bodies and at most one link (the 1974 pair,
/// or the forebody alone), in arrays.
template <typename T, int kBodies>
using FixedEvaluation = Evaluation<T, kBodies>;

}  // namespace multibody_internal

class MultibodySystem {
 public:
  /// Validates `model` (InputError naming the node or link, the field and the value).
  explicit MultibodySystem(Model model);

  const Model& model() const { return model_; }
  const StateLayout& layout() const { return layout_; }
  int state_size() const { return layout_.size(); }

  /// ẋ = f(t, x); *xdot is resized to state_size(). N: Eigen::Dynamic, or the state size
  /// fixed at compile time (the 1974 pair's 26 or 13, whose integrator norms then reduce as
  /// they always have).
  template <typename T, int N>
  void CalcDerivative(double t, const Eigen::Matrix<T, N, 1>& x,
                      Eigen::Matrix<T, N, 1>* xdot) const {
    CalcDerivativeWith(t, x, static_cast<const CaseParameters<T>*>(nullptr), xdot);
  }
  /// As above with the 1974 tether law's parameters `p` (e.g. Jets for ∂ẋ/∂p) in place of
  /// the binding's values (Model::case_1974).
  template <typename T, int N>
  void CalcDerivative(double t, const Eigen::Matrix<T, N, 1>& x, const CaseParameters<T>& p,
                      Eigen::Matrix<T, N, 1>* xdot) const {
    CalcDerivativeWith(t, x, &p, xdot);
  }
  /// The form the integrators call.
  template <int N>
  void operator()(double t, const Eigen::Matrix<double, N, 1>& x,
                  Eigen::Matrix<double, N, 1>& xdot) const {
    CalcDerivative(t, x, &xdot);
  }
  /// Renormalizes every rigid body's quaternion (after each accepted step).
  template <int N>
  void Project(Eigen::Matrix<double, N, 1>* x) const {
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
      if (model_.nodes[i].kind == Node::Kind::kRigidBody) {
        models::NormalizeQuaternionAt(x, layout_.offset(static_cast<int>(i)));
      }
    }
  }

  /// Link `link`'s length, rate and tension at (t, x).
  LinkState CalcLink(double t, const Eigen::VectorXd& x, int link) const;
  /// Every link's CalcLink at (t, x), in link order, into *links (its capacity reused): each
  /// node unpacked once, the same values as CalcLink link by link.
  void CalcLinks(double t, const Eigen::VectorXd& x, std::vector<LinkState>* links) const;
  /// [m²] L² − L0² of link `link` at (t, x): the event function of line stretch (rises
  /// through 0 when the link's length reaches its rest length, with L² as computed for the
  /// slack test: the 1974 pair's slack/taut event).
  double CalcLinkStretchFunction(double t, const Eigen::VectorXd& x, int link) const;
  /// Every node's loads at (t, x), one per node (*out resized); with `links`, also every
  /// link's CalcLinks from the same evaluation (the same values: one evaluation, not two).
  void CalcNodeLoads(double t, const Eigen::VectorXd& x, std::vector<NodeLoads>* out,
                     std::vector<LinkState>* links = nullptr) const;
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
  template <typename T, int N>
  void CalcDerivativeWith(double t, const Eigen::Matrix<T, N, 1>& x,
                          const CaseParameters<T>* p, Eigen::Matrix<T, N, 1>* xdot) const;
  // The derivative of a model that fits a FixedEvaluation of kBodies bodies (fixed_bodies_).
  template <int kBodies, typename T, int N>
  void CalcFixedDerivative(double t, const Eigen::Matrix<T, N, 1>& x, const CaseParameters<T>* p,
                           Eigen::Matrix<T, N, 1>* xdot) const;
  // CalcFixedDerivative in double (every run of the 1974 pair) with every call inside it
  // inlined ([[gnu::flatten]], GCC and Clang): the pair's own system had its laws inlined by
  // its template arguments, while GCC leaves the engine's laws, the 1974 environment and
  // Eigen's 3×3 products out of line (docs/performance.md, issue 21 item 7). The same
  // operations, so the same digits. Jets are not flattened (large code, slow to compile).
  template <int kBodies, int N>
  [[gnu::flatten]] void CalcPairDerivative(double t, const Eigen::Matrix<double, N, 1>& x,
                                           const CaseParameters<double>* p,
                                           Eigen::Matrix<double, N, 1>* xdot) const;
  // `p`: the 1974 tether's parameters (nullptr: the binding's values).
  // Fills *e (every field overwritten; a reused vector evaluation keeps its capacity, so it
  // allocates nothing). E: a multibody_internal::Evaluation<T, …> with room for the model.
  template <typename T, int N, class E>
  void Evaluate(double t, const Eigen::Matrix<T, N, 1>& x, const CaseParameters<T>* p,
                E* e) const;
  // ẋ from the evaluation e of (t, x), with `p`'s forebody mass properties where a
  // sensitivity run disperses them (DispersedForebody).
  template <typename T, int N, class E>
  void WriteDerivative(double t, const CaseParameters<T>* p, const E& e,
                       Eigen::Matrix<T, N, 1>* xdot) const;
  // This thread's reusable Evaluation: ẋ allocates nothing after a thread's first call, and
  // the system stays immutable (shared by sweep threads). Valid until the thread's next
  // Evaluate into it (no evaluation nests another).
  template <typename T>
  static multibody_internal::Evaluation<T>& ScratchEvaluation() {
    thread_local multibody_internal::Evaluation<T> e;
    return e;
  }
  // The 1974 pair's shared environment and body loads (Model::case_1974) into e->pair.
  // The dispersed values of `p` when node `i` is the 1974 forebody and `p` carries them
  // (a sensitivity run), else null.
  template <typename T>
  const CaseDispersion<T>* DispersedForebody(const CaseParameters<T>* p, std::size_t i) const {
    if (p == nullptr || !p->dispersion || !model_.case_1974) return nullptr;
    return static_cast<int>(i) == model_.case_1974->forebody ? &*p->dispersion : nullptr;
  }
  template <typename T, class E>
  void EvaluateCase1974(double t, const CaseParameters<T>* p, E* e) const;
  // `nodes`: every node's kinematics, indexed by node (a vector or an array); `pair`: read
  // by a kCase1974 law only (the evaluation's environment).
  template <typename T, class Nodes>
  multibody_internal::LinkGeometry<T> CalcLinkGeometry(
      const Link& link, const Nodes& nodes,
      const multibody_internal::Case1974Evaluation<T>* pair) const;
  // Link `link`'s geometry at (t, x) (its two nodes unpacked; the whole evaluation with the
  // 1974 laws, whose tether reads the pair's environment).
  multibody_internal::LinkGeometry<double> CalcLinkAt(double t, const Eigen::VectorXd& x,
                                                     int link) const;
  // The unit chord between the far ends of a cross-flow node's two tangent links (false when
  // they coincide).
  template <typename T, class Nodes>
  bool CalcChord(int node, const Nodes& nodes, models::Vector3<T>* e_I) const;

  Model model_;
  StateLayout layout_;
  std::vector<models::RigidBodyModel> bodies_;  ///< per node (point masses: unused)
  /// The number of rigid bodies when the model fits a multibody_internal::FixedEvaluation
  /// (only rigid bodies, at most two, at most kMaxPairLinks links: the 1974 pair's shape);
  /// 0 when it does not.
  int fixed_bodies_ = 0;
  /// With Model::case_1974: the binding's tether parameters as CaseParameters (a double
  /// derivative without parameters of its own reads them).
  std::optional<CaseParameters<double>> binding_parameters_;
};

// ---------------------------------------------------------------------------------------

template <typename T, class Nodes>
multibody_internal::LinkGeometry<T> MultibodySystem::CalcLinkGeometry(
    const Link& link, const Nodes& nodes,
    const multibody_internal::Case1974Evaluation<T>* pair) const {
  const auto& ka = nodes[static_cast<std::size_t>(link.a.node)];
  const auto& kb = nodes[static_cast<std::size_t>(link.b.node)];
  return CalcTensionOnlyLink<T>(
      kb.PointPosition(link.b.p_BcmQ_B) - ka.PointPosition(link.a.p_BcmQ_B),
      link.law.rest_length_m,
      [&] {
        return models::Vector3<T>(kb.PointVelocity(link.b.p_BcmQ_B) - ka.PointVelocity(link.a.p_BcmQ_B));
      },
      [&](const T& length, const T& length_rate) -> T {
        if (link.law.form == LinkLaw::Form::kCase1974) {
          return CaseTetherLaw<T>::CalcLoadOf(*model_.case_1974->model, *pair->parameters,
                                              length, length_rate, &pair->env)
              .total;  // TPD = TENS + DAMP
        }
        CheckLinkStrain(link, length);
        return CalcLinkTension(link.law, length, length_rate);
      });
}

template <typename T, class E>
void MultibodySystem::EvaluateCase1974(double t, const CaseParameters<T>* p, E* e) const {
  const Case1974Binding& b = *model_.case_1974;
  // The binding's values (the model's own dispersion: disengaged) when p is null.
  const CaseParameters<T>* q = p;
  if (q == nullptr) {
    if constexpr (std::is_same_v<T, double>) {
      q = &*binding_parameters_;
    } else {
      CaseParameters<T>& own = e->own_parameters.emplace();
      own.tether_stiffness_scale = T(b.tether_stiffness_scale);
      own.tether_damping_ratio = T(b.tether_damping_ratio);
      q = &own;
    }
  }
  const CaseLoads loads{b.model, b.inflation, b.clamp};
  const models::RigidBodyKinematics<T>& fb = e->nodes[static_cast<std::size_t>(b.forebody)].body;
  if (b.decelerator < 0) {  // the forebody alone: its air only (env unset: nothing reads it)
    multibody_internal::Case1974Evaluation<T>& pair =
        e->pair.emplace(*q, [](const CaseParameters<T>&) { return DeceleratorEnvironment<T>{}; });
    loads.CalcLoads(t, fb, static_cast<const models::RigidBodyKinematics<T>*>(nullptr),
                    &pair.forebody_load, &pair.decelerator_load);
    return;
  }
  const models::RigidBodyKinematics<T>& dc = e->nodes[static_cast<std::size_t>(b.decelerator)].body;
  multibody_internal::Case1974Evaluation<T>& pair =
      e->pair.emplace(*q, [&](const CaseParameters<T>& with) {
        return loads.CalcEnvironment(t, fb, dc, with.dispersion ? &*with.dispersion : nullptr);
      });
  loads.CalcLoads(t, fb, &dc, &pair.forebody_load, &pair.decelerator_load, pair.env);
}

template <typename T, class Nodes>
bool MultibodySystem::CalcChord(int node, const Nodes& nodes, models::Vector3<T>* e_I) const {
  using std::sqrt;
  const NodeAero& aero = model_.nodes[static_cast<std::size_t>(node)].aero;
  models::Vector3<T> far[2];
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
  const models::Vector3<T> d = far[1] - far[0];
  const T d2 = d.squaredNorm();
  if (!(models::ScalarPart(d2) > 0.0)) return false;
  *e_I = d / T(sqrt(d2));
  return true;
}

template <typename T, int N, class E>
void MultibodySystem::Evaluate(double t, const Eigen::Matrix<T, N, 1>& x,
                               const CaseParameters<T>* p, E* out) const {
  const std::size_t n = E::NodeCount(model_.nodes.size());
  E& e = *out;
  e.Size(n, model_.links.size());
  for (std::size_t i = 0; i < n; ++i) {
    if constexpr (E::kFixed) {  // rigid bodies only, in order: 13 states each
      UnpackRigidNodeInto(static_cast<int>(i) * models::RigidBodyStateIndex::kSize, x, &e.nodes[i]);
    } else {
      UnpackNodeInto(model_, layout_, static_cast<int>(i), x, &e.nodes[i]);
    }
  }
  if (model_.case_1974) {
    EvaluateCase1974(t, p, &e);
  } else {
    e.pair.reset();
  }
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    e.links[l] = CalcLinkGeometry(model_.links[l], e.nodes, e.pair ? &*e.pair : nullptr);
  }

  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = model_.nodes[i];
    const auto& k = e.nodes[i];
    if constexpr (!E::kFixed) {  // a reused vector's last values (arrays start at zero)
      e.aero[i] = models::ForceTorqueAboutCm<T>{};
      e.total[i] = models::ForceTorqueAboutCm<T>{};
    }
    e.has_rho_cg[i] = 0;
    if (node.aero.kind == NodeAero::Kind::kForebody1974) {  // weight included, at O
      e.aero[i].Add(e.pair->forebody_load, model_.case_1974->model->p_BoBcm_B);
      e.total[i].f_B += e.aero[i].f_B;
      e.total[i].tau_Bcm_B += e.aero[i].tau_Bcm_B;
      continue;
    }
    if (node.aero.kind == NodeAero::Kind::kDecelerator1974) {  // weight included, at Po
      e.aero[i].Add(e.pair->decelerator_load, Eigen::Vector3d::Zero());
      e.total[i].f_B += e.aero[i].f_B;
      e.total[i].tau_Bcm_B += e.aero[i].tau_Bcm_B;
      continue;
    }
    // Gravity at the c.g., along −Z.
    const T g = models::CalcGravity(model_.gravity, k.body.p_IBcm_I.z());
    const models::Vector3<T> w_I(T(0.0), T(0.0), -(node.mass_kg * g));
    e.total[i].f_B = k.ToNodeAxes(w_I);
    if (node.aero.kind == NodeAero::Kind::kNone) continue;
    models::Vector3<T> chord_I;
    const bool has_chord = node.aero.kind == NodeAero::Kind::kRiserCrossflow &&
                           CalcChord(static_cast<int>(i), e.nodes, &chord_I);
    e.has_rho_cg[i] = AddNodeAero(node, model_.environment, t, k, has_chord ? &chord_I : nullptr,
                                  &e.aero[i], &e.rho_cg[i]);
    e.total[i].f_B += e.aero[i].f_B;
    e.total[i].tau_Bcm_B += e.aero[i].tau_Bcm_B;
  }

  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    const multibody_internal::LinkGeometry<T>& s = e.links[l];
    if (s.slack) continue;
    const Link& link = model_.links[l];
    // On a's point toward b: +T u, u = p_ab/L; on b's point, −T u.
    const models::Vector3<T> f_a_I = (s.tension / s.length) * s.p_BtPc_I;
    const auto a = static_cast<std::size_t>(link.a.node);
    const auto b = static_cast<std::size_t>(link.b.node);
    if (E::kFixed || e.nodes[a].rigid) {
      e.total[a].AddForceAt(models::Vector3<T>(e.nodes[a].R_BI * f_a_I),
                            link.a.p_BcmQ_B.template cast<T>());
    } else {
      e.total[a].f_B += f_a_I;
    }
    if (E::kFixed || e.nodes[b].rigid) {
      e.total[b].AddForceAt(models::Vector3<T>(-(e.nodes[b].R_BI * f_a_I)),
                            link.b.p_BcmQ_B.template cast<T>());
    } else {
      e.total[b].f_B -= f_a_I;
    }
  }
}

template <typename T, int N>
void MultibodySystem::CalcDerivativeWith(double t, const Eigen::Matrix<T, N, 1>& x,
                                         const CaseParameters<T>* p,
                                         Eigen::Matrix<T, N, 1>* xdot) const {
  constexpr int kBodies = N / models::RigidBodyStateIndex::kSize;
  if constexpr (N != Eigen::Dynamic && (kBodies == 1 || kBodies == 2) &&
                N % models::RigidBodyStateIndex::kSize == 0) {
    if (fixed_bodies_ == kBodies) {  // the 1974 pair's 26 or 13 states: arrays on the stack
      if constexpr (std::is_same_v<T, double>) {
        CalcPairDerivative<kBodies>(t, x, p, xdot);
      } else {
        CalcFixedDerivative<kBodies>(t, x, p, xdot);
      }
      return;
    }
  }
  multibody_internal::Evaluation<T>& e = ScratchEvaluation<T>();
  Evaluate(t, x, p, &e);
  WriteDerivative(t, p, e, xdot);
}

template <int kBodies, typename T, int N>
void MultibodySystem::CalcFixedDerivative(double t, const Eigen::Matrix<T, N, 1>& x,
                                          const CaseParameters<T>* p,
                                          Eigen::Matrix<T, N, 1>* xdot) const {
  multibody_internal::FixedEvaluation<T, kBodies> e;
  Evaluate(t, x, p, &e);
  WriteDerivative(t, p, e, xdot);
}

template <int kBodies, int N>
[[gnu::flatten]] void MultibodySystem::CalcPairDerivative(double t,
                                                          const Eigen::Matrix<double, N, 1>& x,
                                                          const CaseParameters<double>* p,
                                                          Eigen::Matrix<double, N, 1>* xdot) const {
  CalcFixedDerivative<kBodies>(t, x, p, xdot);
}

template <typename T, int N, class E>
void MultibodySystem::WriteDerivative(double t, const CaseParameters<T>* p, const E& e,
                                      Eigen::Matrix<T, N, 1>* xdot) const {
  using RIdx = models::RigidBodyStateIndex;
  using PIdx = PointMassStateIndex;
  xdot->resize(layout_.size());
  Eigen::Matrix<T, N, 1>& d = *xdot;
  for (std::size_t i = 0; i < E::NodeCount(model_.nodes.size()); ++i) {
    const Node& node = model_.nodes[i];
    const int o = E::kFixed ? static_cast<int>(i) * models::RigidBodyStateIndex::kSize
                            : layout_.offset(static_cast<int>(i));
    const auto& k = e.nodes[i];
    const models::ForceTorqueAboutCm<T>& total = e.total[i];
    if (!E::kFixed && !k.rigid) {
      d.template segment<3>(o + PIdx::kPx) = k.body.v_IBcm_I;
      d.template segment<3>(o + PIdx::kVx) = total.f_B / node.mass_kg;
    } else if (node.kirchhoff) {
      const Case1974Binding& b = *model_.case_1974;
      const ApparentMass<T> a = CaseApparentMass{b.model, b.inflation}.template Calc<T>(
          t, e.nodes[static_cast<std::size_t>(b.forebody)].body, k.body, e.pair->env);
      WriteKirchhoffDeceleratorDerivative(*node.kirchhoff, k.body, total, a, &d, o);
    } else if (node.principal_axes_division) {
      // An axisymmetric body in principal axes (the 1974 decelerator without apparent mass).
      d.template segment<3>(o + RIdx::kPx) = k.body.v_IBcm_I;
      d.template segment<4>(o + RIdx::kQ0) = models::CalcQuaternionRate(k.body.q_IB, k.body.w_IB_B);
      d.template segment<3>(o + RIdx::kVx) = (k.body.R_IB * total.f_B) / node.mass_kg;
      d.template segment<3>(o + RIdx::kWx) = models::CalcPrincipalAngularAcceleration(
          Eigen::Vector3d(node.I_Bcm_B.diagonal()), k.body.w_IB_B, total.tau_Bcm_B);
    } else if (const CaseDispersion<T>* dispersed = DispersedForebody(p, i)) {
      // A sensitivity run's forebody mass properties at T (their values: bodies_[i]'s).
      const ForebodyMassDispersion<T>& f = dispersed->forebody;
      models::WriteRigidBodyDerivative(f.mass, f.I_Bcm_B, f.I_Bcm_B_inverse, k.body, total, &d, o);
    } else {
      models::WriteRigidBodyDerivative(bodies_[i], k.body, total, &d, o);
    }
    if (node.aero.canopy.has_apparent_mass()) {  // the air it carries (canopy_apparent_mass.h)
      const models::Vector3<T> f_I = k.rigid ? models::Vector3<T>(k.body.R_IB * total.f_B) : total.f_B;
      d.template segment<3>(o + (k.rigid ? int{RIdx::kVx} : int{PIdx::kVx})) =
          CalcCanopyAcceleration(node, model_.environment, t, k.body, f_I, e.RhoAtCg(i));
    }
  }
}

}  // namespace drogue::core::multibody
