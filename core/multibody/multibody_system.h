#pragma once
/// @file
/// CONTRACT (to be implemented): the equations of motion of a multibody::Model — the
/// quaternion Newton–Euler formulation of core/quaternion/tethered_system.h generalized to a
/// tree of rigid bodies and point masses joined by tension-only links. The class holds only
/// the immutable model (ẋ is a pure function of t and x), so one instance may be shared by
/// integrators and threads. Everything on the path to ẋ is templated on the scalar T.
///
/// The declarations below are the interface the sequence runner (core/sequence) and the
/// readers rely on; the implementation may add members but should keep these.

#include <Eigen/Core>

#include "core/multibody/multibody_model.h"
#include "core/multibody/state_layout.h"

namespace drogue::core::multibody {

template <typename T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

/// One link's geometry and load at a state.
struct LinkState {
  double length_m = 0.0;       ///< [m] distance between the two ends
  double length_rate_m_s = 0.0;  ///< [m/s]
  double tension_N = 0.0;      ///< [N] ≥ 0
  bool slack = true;
};

class MultibodySystem {
 public:
  /// Validates `model` (InputError naming the node or link, the field and the value).
  explicit MultibodySystem(Model model);

  const Model& model() const;
  const StateLayout& layout() const;
  int state_size() const;

  /// ẋ = f(t, x).
  template <typename T>
  void CalcDerivative(double t, const VectorX<T>& x, VectorX<T>* xdot) const;
  /// The form the integrators call.
  void operator()(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const;
  /// Renormalizes every rigid body's quaternion (after each accepted step).
  void Project(Eigen::VectorXd* x) const;

  /// Link `link`'s length, rate and tension at (t, x).
  LinkState CalcLink(double t, const Eigen::VectorXd& x, int link) const;
  /// [Pa] ½ρ|u|² of node `node` (u air-relative, at its c.g.).
  double CalcDynamicPressure(double t, const Eigen::VectorXd& x, int node) const;

  /// The state of the given per-node initial states (one per node), and back.
  Eigen::VectorXd PackState(const std::vector<NodeInitialState>& nodes) const;
  std::vector<NodeInitialState> UnpackState(const Eigen::VectorXd& x) const;
};

}  // namespace drogue::core::multibody
