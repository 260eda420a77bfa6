#pragma once
/// @file
/// Small models for the sequence tests: point masses and rigid bodies under constant
/// gravity in air of constant density (a table atmosphere), so that every trigger time has a
/// closed form. Nodes without aerodynamics move as in vacuum.

#include <string>

#include <gtest/gtest.h>

#include "core/models/error.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::multibody::seqtest {

inline constexpr double kG = 9.81;          ///< [m/s²] constant gravity of the test models
inline constexpr double kRho = 1.2;         ///< [kg/m³] constant air density

/// Constant gravity kG, still air of density kRho from −10 km to 100 km.
inline multibody::Model EmptyModel() {
  multibody::Model m;
  m.gravity.law = models::GravityData::Law::kConstant;
  m.gravity.g = kG;
  models::AtmosphereData& a = m.environment.atmosphere;
  a.model = models::AtmosphereModel::kTable;
  a.table_name = "constant test air";
  a.altitude = {-1e4, 1e5};
  a.temperature = {288.15, 288.15};
  a.pressure = {101325.0, 101325.0};
  a.density = {kRho, kRho};
  a.speed_of_sound = {340.0, 340.0};
  return m;
}

inline multibody::Node PointMass(const std::string& name, double mass_kg) {
  multibody::Node n;
  n.name = name;
  n.kind = multibody::Node::Kind::kPointMass;
  n.mass_kg = mass_kg;
  return n;
}

inline multibody::Node RigidBody(const std::string& name, double mass_kg) {
  multibody::Node n;
  n.name = name;
  n.kind = multibody::Node::Kind::kRigidBody;
  n.mass_kg = mass_kg;
  n.I_Bcm_B = Eigen::Vector3d(2.0, 3.0, 4.0).asDiagonal();
  return n;
}

/// A linear spring of rest length l0 and stiffness k between nodes a and b (their c.g.).
inline multibody::Link Spring(const std::string& name, int a, int b, double l0, double k) {
  multibody::Link l;
  l.name = name;
  l.a.node = a;
  l.b.node = b;
  l.law.form = multibody::LinkLaw::Form::kLinear;
  l.law.stiffness_N_per_m = k;
  l.law.rest_length_m = l0;
  return l;
}

inline multibody::NodeInitialState At(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  multibody::NodeInitialState s;
  s.p_IBcm_I = p;
  s.v_IBcm_I = v;
  return s;
}

/// kAddNode: a point mass `name` at the c.g. of node `host`.
inline sequence::Action AddPointMass(const std::string& name, double mass_kg, const std::string& host) {
  sequence::Action a;
  a.kind = sequence::Action::Kind::kAddNode;
  a.node = PointMass(name, mass_kg);
  a.at_node = host;
  return a;
}

/// kAddRiser: riser `name` from node a to node b, rest length l0, 100 N/m, 2 beads.
inline sequence::Action AddRiser(const std::string& name, const std::string& a, const std::string& b,
                       double l0) {
  sequence::Action r;
  r.kind = sequence::Action::Kind::kAddRiser;
  r.riser.name = name;
  r.riser.law.form = multibody::LinkLaw::Form::kLinear;
  r.riser.law.stiffness_N_per_m = 100.0;
  r.riser.law.rest_length_m = l0;
  r.riser.mass_per_length_kg_per_m = 0.1;
  r.riser.bead_count = 2;
  r.end_a_node = a;
  r.end_b_node = b;
  return r;
}

/// An event whose trigger is the altitude of `node` falling to z [m].
inline sequence::Event AltitudeEvent(const std::string& name, const std::string& node, double z) {
  sequence::Event e;
  e.name = name;
  e.trigger.kind = sequence::Trigger::Kind::kAltitude;
  e.trigger.node = node;
  e.trigger.value = z;
  return e;
}

inline sequence::Event TimeEvent(const std::string& name, double t_s) {
  sequence::Event e;
  e.name = name;
  e.trigger.kind = sequence::Trigger::Kind::kTime;
  e.trigger.value = t_s;
  return e;
}

/// Runs f, expecting an InputError whose message holds every one of `parts`.
template <class F>
void ExpectInputError(F&& f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const models::InputError& e) {
    const std::string msg = e.what();
    for (const char* p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
    }
  }
}

}  // namespace drogue::core::multibody::seqtest
