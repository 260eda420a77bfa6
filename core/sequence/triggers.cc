#include "core/sequence/triggers.h"

#include <sstream>

#include "core/multibody/node_kinematics.h"
#include "core/models/rigid_body_dynamics.h"

using drogue::core::multibody::LinkEnd;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::multibody::UnpackNode;

namespace drogue::core::sequence {

bool IsStateTrigger(const Trigger& trigger) {
  return trigger.kind == Trigger::Kind::kAltitude ||
         trigger.kind == Trigger::Kind::kDynamicPressure ||
         trigger.kind == Trigger::Kind::kLinkStretch;
}

Eigen::Vector3d EndPosition(const MultibodySystem& system, const Eigen::VectorXd& x,
                            const LinkEnd& end) {
  return UnpackNode<double>(system.model(), system.layout(), end.node, x)
      .PointPosition(end.p_BcmQ_B);
}

bool MakeTriggerFunction(const Trigger& trigger, const MultibodySystem& system,
                         const PhaseState& phase, TriggerFunction* out) {
  const Model& model = system.model();
  const double value = trigger.value;
  switch (trigger.kind) {
    case Trigger::Kind::kAltitude: {
      const int node = FindNode(model, trigger.node);
      if (node < 0) return false;
      const int iz = system.layout().offset(node) + RigidBodyStateIndex::kPx + 2;
      out->g = [iz, value](double, const Eigen::VectorXd& x) { return x[iz] - value; };
      out->direction = -1;
      return true;
    }
    case Trigger::Kind::kDynamicPressure: {
      const int node = FindNode(model, trigger.node);
      if (node < 0) return false;
      const MultibodySystem* s = &system;
      out->g = [s, node, value](double t, const Eigen::VectorXd& x) {
        return s->CalcDynamicPressure(t, x, node) - value;
      };
      out->direction = trigger.direction >= 0 ? +1 : -1;
      return true;
    }
    case Trigger::Kind::kLinkStretch: {
      const MultibodySystem* s = &system;
      const int link = FindLink(model, trigger.link);
      if (link >= 0) {
        // L² − L0², the link's own slack test (no square root).
        out->g = [s, link](double t, const Eigen::VectorXd& x) {
          return s->CalcLinkStretchFunction(t, x, link);
        };
        out->direction = +1;
        return true;
      }
      const int riser = FindRiser(phase, trigger.link);
      if (riser < 0) return false;
      const RiserParts& r = phase.risers[static_cast<std::size_t>(riser)];
      if (r.end_a_node.empty() || r.end_b_node.empty()) return false;  // released: one end free
      const int first = FindLink(model, r.links.front());
      const int last = FindLink(model, r.links.back());
      if (first < 0 || last < 0) return false;
      const LinkEnd a = model.links[static_cast<std::size_t>(first)].a;
      const LinkEnd b = model.links[static_cast<std::size_t>(last)].b;
      const double l0 = r.rest_length_m;
      out->g = [s, a, b, l0](double, const Eigen::VectorXd& x) {
        return (EndPosition(*s, x, b) - EndPosition(*s, x, a)).norm() - l0;
      };
      out->direction = +1;
      return true;
    }
    case Trigger::Kind::kTime:
    case Trigger::Kind::kAfterEvent:
      return false;
  }
  return false;
}

bool TriggerHolds(const TriggerFunction& f, double t, const Eigen::VectorXd& x) {
  const double g = f.g(t, x);
  return f.direction >= 0 ? g >= 0.0 : g <= 0.0;
}

std::string DescribeTrigger(const Trigger& trigger) {
  std::ostringstream s;
  s.precision(12);
  switch (trigger.kind) {
    case Trigger::Kind::kTime: s << "time reached " << trigger.value << " s"; break;
    case Trigger::Kind::kAltitude:
      s << "altitude of " << trigger.node << " fell to " << trigger.value << " m";
      break;
    case Trigger::Kind::kDynamicPressure:
      s << "dynamic pressure of " << trigger.node << (trigger.direction >= 0 ? " rose" : " fell")
        << " to " << trigger.value << " Pa";
      break;
    case Trigger::Kind::kLinkStretch:
      s << "link " << trigger.link << " reached its rest length";
      break;
    case Trigger::Kind::kAfterEvent:
      s << trigger.delay_s << " s after event " << trigger.event;
      break;
  }
  return s.str();
}

}  // namespace drogue::core::sequence
