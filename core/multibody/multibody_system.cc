#include "core/multibody/multibody_system.h"

#include <string>
#include <utility>

#include "core/models/error.h"
#include "core/multibody/model_validation.h"

using drogue::core::models::CalcGravity;
using drogue::core::models::ForceTorqueAboutCm;
using drogue::core::models::InputError;
using drogue::core::models::RigidBodyModel;
using drogue::core::models::RigidBodyParameters;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::ScalarPart;

namespace drogue::core::multibody {
namespace {

// No 1974 pair evaluation: what CalcLinkGeometry takes for a model without Model::case_1974.
constexpr const multibody_internal::Case1974Evaluation<double>* kNoPair = nullptr;

RigidBodyModel BodyOf(const Node& node) {
  RigidBodyParameters p;
  p.mass = node.mass_kg;
  p.I_Bcm_B = node.I_Bcm_B;
  return RigidBodyModel(p);
}

}  // namespace

MultibodySystem::MultibodySystem(Model model)
    : model_((ValidateModel(model), std::move(model))), layout_(model_) {
  bodies_.reserve(model_.nodes.size());
  for (const Node& node : model_.nodes) {
    bodies_.push_back(node.kind == Node::Kind::kRigidBody ? BodyOf(node) : RigidBodyModel());
  }
  bool all_rigid = true;
  for (const Node& node : model_.nodes) all_rigid &= node.kind == Node::Kind::kRigidBody;
  if (all_rigid && model_.nodes.size() <= 2 &&
      model_.links.size() <= static_cast<std::size_t>(multibody_internal::kMaxPairLinks)) {
    fixed_bodies_ = static_cast<int>(model_.nodes.size());
  }
  if (model_.case_1974) {
    CaseParameters<double>& q = binding_parameters_.emplace();
    q.tether_stiffness_scale = model_.case_1974->tether_stiffness_scale;
    q.tether_damping_ratio = model_.case_1974->tether_damping_ratio;
  }
}

multibody_internal::LinkGeometry<double> MultibodySystem::CalcLinkAt(double t,
                                                                    const Eigen::VectorXd& x,
                                                                    int link) const {
  if (link < 0 || link >= static_cast<int>(model_.links.size())) {
    throw InputError("link index " + std::to_string(link) + " out of range [0, " +
                     std::to_string(model_.links.size()) + ")");
  }
  if (model_.case_1974) {
    multibody_internal::Evaluation<double>& e = ScratchEvaluation<double>();
    Evaluate(t, x, static_cast<const CaseParameters<double>*>(nullptr), &e);
    return e.links[static_cast<std::size_t>(link)];
  }
  const Link& l = model_.links[static_cast<std::size_t>(link)];
  // Only the link's two nodes are read: this thread's vector is reused (no allocation and no
  // construction of every node's kinematics per call; the peak tracker's refinement calls
  // this many times per step).
  thread_local std::vector<NodeKinematics<double>> nodes;
  if (nodes.size() < model_.nodes.size()) nodes.resize(model_.nodes.size());
  nodes[static_cast<std::size_t>(l.a.node)] = UnpackNode<double>(model_, layout_, l.a.node, x);
  nodes[static_cast<std::size_t>(l.b.node)] = UnpackNode<double>(model_, layout_, l.b.node, x);
  return CalcLinkGeometry(l, nodes, kNoPair);
}

namespace {

LinkState ToLinkState(const multibody_internal::LinkGeometry<double>& g) {
  LinkState s;
  s.length_m = std::sqrt(g.length_squared);
  s.length_rate_m_s = g.length_rate;
  s.tension_N = g.tension;
  s.slack = g.slack;
  return s;
}

}  // namespace

void MultibodySystem::CalcNodeLoads(double t, const Eigen::VectorXd& x,
                                    std::vector<NodeLoads>* out,
                                    std::vector<LinkState>* links) const {
  multibody_internal::Evaluation<double>& e = ScratchEvaluation<double>();
  Evaluate(t, x, static_cast<const CaseParameters<double>*>(nullptr), &e);
  if (links != nullptr) {
    links->clear();
    for (const auto& g : e.links) links->push_back(ToLinkState(g));
  }
  out->resize(model_.nodes.size());
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    const Node& node = model_.nodes[i];
    NodeLoads& l = (*out)[i];
    l.aero_N = e.aero[i].f_B.norm();
    Eigen::Vector3d f = e.total[i].f_B;
    if (node.aero.kind != NodeAero::Kind::kForebody1974 &&
        node.aero.kind != NodeAero::Kind::kDecelerator1974) {
      // Evaluate's weight at the c.g., taken out again (the 1974 nodes' is in CaseLoads').
      const NodeKinematics<double>& k = e.nodes[i];
      const double g = CalcGravity(model_.gravity, k.body.p_IBcm_I.z());
      f -= k.ToNodeAxes(Eigen::Vector3d(0.0, 0.0, -(node.mass_kg * g)));
    }
    l.body_load_N = f.norm();
  }
}

LinkState MultibodySystem::CalcLink(double t, const Eigen::VectorXd& x, int link) const {
  return ToLinkState(CalcLinkAt(t, x, link));
}

void MultibodySystem::CalcLinks(double t, const Eigen::VectorXd& x,
                                std::vector<LinkState>* links) const {
  links->clear();
  if (model_.case_1974) {
    multibody_internal::Evaluation<double>& e = ScratchEvaluation<double>();
    Evaluate(t, x, static_cast<const CaseParameters<double>*>(nullptr), &e);
    for (const auto& g : e.links) links->push_back(ToLinkState(g));
    return;
  }
  // Each node unpacked once (a rigid body's rotation matrix is most of a link's cost).
  thread_local std::vector<NodeKinematics<double>> nodes;
  nodes.resize(model_.nodes.size());
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    nodes[i] = UnpackNode<double>(model_, layout_, static_cast<int>(i), x);
  }
  for (const Link& l : model_.links) {
    links->push_back(ToLinkState(CalcLinkGeometry(l, nodes, kNoPair)));
  }
}

double MultibodySystem::CalcLinkStretchFunction(double t, const Eigen::VectorXd& x,
                                                int link) const {
  const double l2 = CalcLinkAt(t, x, link).length_squared;  // checks the index
  const double rest = model_.links[static_cast<std::size_t>(link)].law.rest_length_m;
  return l2 - rest * rest;
}

double MultibodySystem::CalcDynamicPressure(double t, const Eigen::VectorXd& x,
                                            int node) const {
  static_cast<void>(t);
  if (node < 0 || node >= static_cast<int>(model_.nodes.size())) {
    throw InputError("CalcDynamicPressure: node index " + std::to_string(node) +
                     " out of range [0, " + std::to_string(model_.nodes.size()) + ")");
  }
  return CalcNodeDynamicPressure(model_.environment,
                                 UnpackNode<double>(model_, layout_, node, x));
}

Eigen::VectorXd MultibodySystem::PackState(const std::vector<NodeInitialState>& nodes) const {
  if (nodes.size() != model_.nodes.size()) {
    throw InputError("PackState: " + std::to_string(nodes.size()) + " node states for " +
                     std::to_string(model_.nodes.size()) + " nodes");
  }
  using RIdx = RigidBodyStateIndex;
  using PIdx = PointMassStateIndex;
  Eigen::VectorXd x(layout_.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int o = layout_.offset(static_cast<int>(i));
    const NodeInitialState& s = nodes[i];
    if (model_.nodes[i].kind == Node::Kind::kPointMass) {
      x.segment<3>(o + PIdx::kPx) = s.p_IBcm_I;
      x.segment<3>(o + PIdx::kVx) = s.v_IBcm_I;
      continue;
    }
    x.segment<3>(o + RIdx::kPx) = s.p_IBcm_I;
    x.segment<3>(o + RIdx::kVx) = s.v_IBcm_I;
    x.segment<4>(o + RIdx::kQ0) << s.q_IB.w(), s.q_IB.x(), s.q_IB.y(), s.q_IB.z();
    x.segment<3>(o + RIdx::kWx) = s.w_IB_B;
  }
  return x;
}

std::vector<NodeInitialState> MultibodySystem::UnpackState(const Eigen::VectorXd& x) const {
  using RIdx = RigidBodyStateIndex;
  using PIdx = PointMassStateIndex;
  std::vector<NodeInitialState> out(model_.nodes.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int o = layout_.offset(static_cast<int>(i));
    NodeInitialState& s = out[i];
    if (model_.nodes[i].kind == Node::Kind::kPointMass) {
      s.p_IBcm_I = x.segment<3>(o + PIdx::kPx);
      s.v_IBcm_I = x.segment<3>(o + PIdx::kVx);
      continue;
    }
    s.p_IBcm_I = x.segment<3>(o + RIdx::kPx);
    s.v_IBcm_I = x.segment<3>(o + RIdx::kVx);
    s.q_IB = Eigen::Quaterniond(x(o + RIdx::kQ0), x(o + RIdx::kQ0 + 1), x(o + RIdx::kQ0 + 2),
                                x(o + RIdx::kQ0 + 3));
    s.w_IB_B = x.segment<3>(o + RIdx::kWx);
  }
  return out;
}

double MultibodySystem::CalcKineticEnergy(const Eigen::VectorXd& x) const {
  double e = 0.0;
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    const Node& node = model_.nodes[i];
    const auto k = UnpackNode<double>(model_, layout_, static_cast<int>(i), x);
    e += 0.5 * node.mass_kg * k.body.v_IBcm_I.squaredNorm();
    if (k.rigid) e += 0.5 * k.body.w_IB_B.dot(node.I_Bcm_B * k.body.w_IB_B);
  }
  return e;
}

double MultibodySystem::CalcGravityPotential(const Eigen::VectorXd& x) const {
  double e = 0.0;
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    const int o = layout_.offset(static_cast<int>(i));  // p is first for both kinds
    e += model_.nodes[i].mass_kg * core::models::CalcGravityPotential(model_.gravity, x(o + 2));
  }
  return e;
}

double MultibodySystem::CalcElasticEnergy(const Eigen::VectorXd& x) const {
  double e = 0.0;
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    e += CalcLinkStrainEnergy(model_.links[l].law, CalcLink(0.0, x, static_cast<int>(l)).length_m);
  }
  return e;
}

PowerBreakdown MultibodySystem::CalcPowers(double t, const Eigen::VectorXd& x) const {
  multibody_internal::Evaluation<double> e;
  Evaluate(t, x, static_cast<const CaseParameters<double>*>(nullptr), &e);
  PowerBreakdown p;
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    const NodeKinematics<double>& k = e.nodes[i];
    const ForceTorqueAboutCm<double>& a = e.aero[i];
    p.aerodynamic_W += a.f_B.dot(k.ToNodeAxes(k.body.v_IBcm_I));
    if (k.rigid) p.aerodynamic_W += a.tau_Bcm_B.dot(k.body.w_IB_B);
  }
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    const multibody_internal::LinkGeometry<double>& g = e.links[l];
    const LinkLaw& law = model_.links[l].law;
    if (ScalarPart(g.length_squared) <= law.rest_length_m * law.rest_length_m) continue;
    // Taut by length: the spring's force F alone would change the strain energy by F·L̇; the
    // bodies receive −T·L̇; the difference leaves the system.
    const double length = std::sqrt(g.length_squared);
    const double spring = CalcLinkTension(law, length, 0.0);
    double rate = g.length_rate;
    if (g.slack) {  // clamped: CalcLinkGeometry left the rate unset
      const Link& link = model_.links[l];
      const auto& ka = e.nodes[static_cast<std::size_t>(link.a.node)];
      const auto& kb = e.nodes[static_cast<std::size_t>(link.b.node)];
      const Eigen::Vector3d v_ab =
          kb.PointVelocity(link.b.p_BcmQ_B) - ka.PointVelocity(link.a.p_BcmQ_B);
      rate = g.p_BtPc_I.dot(v_ab) / length;
    }
    p.dissipation_W += (g.tension - spring) * rate;
  }
  return p;
}

Eigen::Vector3d MultibodySystem::CalcLinearMomentum(const Eigen::VectorXd& x) const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    const int o = layout_.offset(static_cast<int>(i));  // v at 3 for both kinds
    p += model_.nodes[i].mass_kg * x.segment<3>(o + 3);
  }
  return p;
}

Eigen::Vector3d MultibodySystem::CalcAngularMomentum(const Eigen::VectorXd& x) const {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    const Node& node = model_.nodes[i];
    const auto k = UnpackNode<double>(model_, layout_, static_cast<int>(i), x);
    h += node.mass_kg * k.body.p_IBcm_I.cross(k.body.v_IBcm_I);
    if (k.rigid) h += k.body.R_IB * (node.I_Bcm_B * k.body.w_IB_B);
  }
  return h;
}

}  // namespace drogue::core::multibody
