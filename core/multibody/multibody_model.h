#pragma once
/// @file
/// The description of a tree of bodies joined by tension-only links (issue 14): rigid bodies
/// and point masses (a riser's lumped masses, a confluence), each with its aerodynamics, and
/// links between attachment points. This is the immutable model of one phase of a recovery
/// sequence; core/multibody/multibody_system.h gives its equations of motion (the quaternion
/// Newton–Euler formulation of every quaternion run, the 1974 pair's included), and
/// core/sequence/sequence_case.h the events that change it during a run.
///
/// Units SI, frames as docs/conventions.md §1: I inertial (Z up), each rigid body's axes at its c.g.
/// Names are free text chosen by the case (unique among nodes, and among links).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/models/aero_loads.h"
#include "core/models/environment.h"
#include "core/models/gravity.h"
#include "core/multibody/canopy_inflation.h"
#include "core/multibody/kirchhoff_decelerator.h"

namespace drogue::core::models {
struct InflationState;  // core/models/parachute_inflation.h
class ClampLog;         // core/models/aero_table.h
}  // namespace drogue::core::models

namespace drogue::core::multibody {
struct QuaternionModel;  // core/multibody/case_1974_laws.h
}  // namespace drogue::core::multibody

namespace drogue::core::multibody {

/// The 1974 forebody aerodynamics (coefficient tables over Mach and α), as a booster node's
/// model: the case's tables, shared read-only by every phase and thread.
struct ForebodyTablesAero {
  models::ForebodyAeroParams params;
  std::shared_ptr<const models::ForebodyAeroTables> tables;
  Eigen::Vector3d p_BcmBo_B{Eigen::Vector3d::Zero()};  ///< [m] the tables' reference point O
};

/// Aerodynamics of one node. Velocities are air-relative (Environment::Wind at the node).
struct NodeAero {
  enum class Kind {
    kNone,
    /// Drag ½ρ|u|² CdS along −u (u: air-relative velocity of the c.g.), at the c.g.: a canopy
    /// or a pilot chute given by its drag area, CdS(t) = drag_area.At(t) (a canopy's
    /// inflation schedule, `canopy`, sets drag_area stage by stage).
    kDragArea,
    /// Cross-flow drag of a riser element: ½ρ Cd d ℓ |u_n| u_n opposing the velocity
    /// component u_n normal to the local riser direction (the chord between the two
    /// neighbouring link ends, `tangent_links`); axial friction neglected.
    kRiserCrossflow,
    /// The 1974 forebody tables (ForebodyTablesAero), force and moment at O.
    kForebodyTables,
    /// The 1974 pair's forebody (Model::case_1974's `forebody`): CaseLoads' tables at O with
    /// the air at O, and its weight with g at O's altitude moved to O, as the listing puts
    /// it (the node's own gravity at its c.g. is then not applied).
    kForebody1974,
    /// The 1974 pair's decelerator (Model::case_1974's `decelerator`): CaseLoads' decelerator
    /// tables and damping law, the mass-flux load and its weight with g at O (the listing's
    /// one DENS(Z) call per evaluation), or a direct decelerator's drag and weight at its own
    /// c.g. (the node's own gravity is then not applied).
    kDecelerator1974,
  };
  Kind kind = Kind::kNone;
  DragAreaOpening drag_area;           ///< kDragArea: the opening in progress (or a constant)
  CanopyInflation canopy;              ///< kDragArea: the inflation schedule (none: no stages)
  double crossflow_area_m2 = 0.0;      ///< kRiserCrossflow: Cd·d·ℓ [m²]
  int tangent_links[2] = {-1, -1};     ///< kRiserCrossflow: the links on either side
  ForebodyTablesAero forebody;         ///< kForebodyTables
};

/// One node: a rigid body (13 states: p, v, q, ω as RigidBodyStateIndex) or a point mass
/// (6 states: p, v).
struct Node {
  enum class Kind { kRigidBody, kPointMass };
  std::string name;
  Kind kind = Kind::kRigidBody;
  double mass_kg = 1.0;                                   ///< > 0
  Eigen::Matrix3d I_Bcm_B{Eigen::Matrix3d::Identity()};  ///< [kg m²] rigid bodies: about c.g.
  NodeAero aero;
  /// Rigid bodies with a diagonal I_Bcm_B only: Euler's equations by division by the
  /// principal moments, ω̇ = (τ − ω × Jω) ./ J (an axisymmetric body such as the 1974
  /// decelerator without apparent mass), instead of the product with the precomputed
  /// inverse used for general bodies (and the 1974 forebody). The two differ in the
  /// last bit.
  bool principal_axes_division = false;
  /// Engaged: the 1974 decelerator, moving by the Kirchhoff equations with the apparent mass
  /// of Model::case_1974 (core/multibody/kirchhoff_decelerator.h); mass_kg and I_Bcm_B then
  /// hold its rigid part (the same values) for the energy and momentum diagnostics.
  std::optional<KirchhoffDecelerator> kirchhoff;
};

/// A point of a node where a link is attached: from its c.g., in its axes (zero for a point
/// mass).
struct LinkEnd {
  int node = -1;                                      ///< index into Model::nodes
  Eigen::Vector3d p_BcmQ_B{Eigen::Vector3d::Zero()};  ///< [m]
};

/// The tension of a link, the quasilinear form of core/models/tether_spring.h per unit
/// length: T = F(ε) + c·L̇ with ε = (L − L0)/L0 and F piecewise linear through
/// (strain[i], load_N[i]) from (0, 0); past the last point a RunError naming the link, the
/// strain and the table's last point (as the 1974 pair's TableOverrun::kError), unless
/// `extrapolate` continues the last slope; tension only: T = 0 when L ≤ L0 or when F + c·L̇ ≤ 0 (a damper cannot push).
/// Form::kLinear is the constant spring T = k·(L − L0) + c·L̇ instead (the table unused),
/// evaluated in the operations of the former pair's linear tether law, so that a pair
/// case's constant spring keeps its digits (a 2-point table gives the same spring but rounds
/// differently: F1·((L − L0)/L0)/ε1 is not k·(L − L0) in floating point).
/// core/multibody/link_law.h evaluates both forms.
/// Form::kCase1974 is the 1974 pair's tether (CaseTetherLaw of Model::case_1974: the
/// quasilinear lines + tether in series with the inflation-dependent cone angle and damping
/// and the two load–strain tables, or the case's constant spring); only rest_length_m is
/// read then.
struct LinkLaw {
  enum class Form { kTable, kLinear, kCase1974 };
  Form form = Form::kTable;
  std::vector<double> strain{0.0, 1.0};  ///< [-] kTable: strictly increasing, from 0
  std::vector<double> load_N{0.0, 0.0};  ///< [N] kTable: strictly increasing, from 0
  double stiffness_N_per_m = 0.0;        ///< [N/m] kLinear: k ≥ 0 (EA/L0)
  double rest_length_m = 1.0;            ///< [m] L0 > 0
  double damping_Ns_per_m = 0.0;         ///< [N s/m] c ≥ 0
  /// kTable: past the last strain, continue the last slope (true) or stop the run (false).
  bool extrapolate = false;
};

/// A tension-only link between two attachment points.
struct Link {
  std::string name;
  LinkEnd a, b;
  LinkLaw law;
};

/// A riser with its own mass, before expansion: `bead_count` lumped masses between `a` and
/// `b`, joined by bead_count + 1 equal segments. Each segment has rest length L0/(n+1), the
/// same load–strain table (strain is intensive; a kLinear law's k becomes (n+1)·k) and
/// damping (n+1)·c, so the chain in series has the riser's stiffness and damping; each bead
/// carries μ·L0/(n+1) (and its share of the cross-flow drag). bead_count = 0 gives the
/// massless link. core/multibody/riser.h expands it (ExpandRiser) and names the parts.
struct Riser {
  std::string name;
  LinkEnd a, b;
  LinkLaw law;                     ///< of the whole riser
  double mass_per_length_kg_per_m = 0.0;  ///< μ
  int bead_count = 0;              ///< n ≥ 0
  double drag_coefficient = 0.0;   ///< Cd of the cross-flow (0: no riser drag)
  double diameter_m = 0.0;         ///< d
};

/// The initial state of a node, inertial (rigid bodies: at the c.g.; point masses: p, v).
struct NodeInitialState {
  Eigen::Vector3d p_IBcm_I{Eigen::Vector3d::Zero()};  ///< [m]
  Eigen::Vector3d v_IBcm_I{Eigen::Vector3d::Zero()};  ///< [m/s]
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};  ///< rigid bodies
  Eigen::Vector3d w_IB_B{Eigen::Vector3d::Zero()};    ///< [rad/s] rigid bodies
};

/// The 1974 pair's models composed into a multibody model (core/multibody/case_1974_laws.h):
/// the case's QuaternionModel and the run state its laws read and write. A model holding it
/// belongs to that run (the latch is the run's); the pointers must outlive it.
struct Case1974Binding {
  const QuaternionModel* model = nullptr;
  const models::InflationState* inflation = nullptr;  ///< the run's latch, read
  models::ClampLog* clamp = nullptr;                  ///< the run's clamping log, written
  int forebody = 0;                           ///< node index (kForebody1974)
  int decelerator = -1;                       ///< node index (kDecelerator1974); -1: none
  /// The differentiable parameters' values (CaseParametersOf): the tether's stiffness scale
  /// and damping ratio, as CaseParameters (MultibodySystem::CalcDerivative can take Jets).
  double tether_stiffness_scale = 1.0;
  double tether_damping_ratio = 0.0;
};

/// One phase's model: immutable once built, shared by integrators and threads (unless it
/// holds a Case1974Binding: then it is one run's).
struct Model {
  std::vector<Node> nodes;
  std::vector<Link> links;
  models::Environment environment;  ///< atmosphere and wind
  models::GravityData gravity;      ///< along −Z of I
  /// Engaged when nodes or links use the 1974 laws (kForebody1974, kDecelerator1974,
  /// Node::kirchhoff, LinkLaw::Form::kCase1974): their shared per-evaluation environment is
  /// computed once per derivative from these two nodes.
  std::optional<Case1974Binding> case_1974;
};

}  // namespace drogue::core::multibody
