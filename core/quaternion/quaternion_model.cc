#include "core/quaternion/quaternion_model.h"

#include "core/multibody/multibody_system.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/models/case_models.h"
#include "core/models/error.h"
#include "core/models/euler_kinematics_1974.h"

using drogue::core::models::AtmosphereModel;
using drogue::core::models::BodyInitialData;
using drogue::core::models::CalcCp;
using drogue::core::models::CalcDeceleratorMassProperties;
using drogue::core::models::Case;
using drogue::core::multibody::CaseParameters;
using drogue::core::models::CaseStep;
using drogue::core::models::DeceleratorBodyRates;
using drogue::core::models::DeceleratorMassProperties;
using drogue::core::models::DirectBodyData;
using drogue::core::multibody::DirectDeceleratorModel;
using drogue::core::models::EulerAngles1974;
using drogue::core::models::EulerSinesP1974;
using drogue::core::models::EvaluateInflation;
using drogue::core::models::ExtractDeceleratorAngles1974;
using drogue::core::models::ExtractEulerAngles1974;
using drogue::core::models::ForebodyData;
using drogue::core::models::InertiaTensorFrom1974;
using drogue::core::models::InflationOutput;
using drogue::core::models::InflationState;
using drogue::core::models::InputError;
using drogue::core::multibody::KirchhoffDecelerator;
using drogue::core::models::MakeDeceleratorAeroTables;
using drogue::core::models::MakeDeceleratorMassModel;
using drogue::core::models::MakeDeceleratorMassParams;
using drogue::core::models::MakeEnvironment;
using drogue::core::models::MakeForebodyAeroParams;
using drogue::core::models::MakeForebodyAeroTables;
using drogue::core::models::MakeInflationParams;
using drogue::core::models::MakeLinearTetherParams;
using drogue::core::models::MakeQuasilinearTetherParams;
using drogue::core::multibody::QuaternionModel;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::RotationBIFrom1974;
using drogue::core::models::SinesOfP1974;
using drogue::core::models::UnpackRigidBody;
using drogue::core::models::ValidateGravity;
using drogue::core::models::kListingG0;

namespace drogue::core::quaternion {
namespace {

Eigen::Vector3d ToVector(const std::array<double, 3>& a) {
  return Eigen::Vector3d(a[0], a[1], a[2]);
}

Eigen::Matrix3d ToMatrix(const std::array<std::array<double, 3>, 3>& a) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  }
  return m;
}

/// A forebody given directly: its mass properties as given (the reader checked them).
void SetDirectForebody(const DirectBodyData& b, QuaternionModel* m) {
  m->forebody_mass = b.mass;
  m->p_BoBcm_B = ToVector(b.p_BoBcm_B);
  m->p_BoBt_B = ToVector(b.p_BoBt_B);
  m->I_Bcm_B = ToMatrix(b.I_Bcm_B);
}

}  // namespace

QuaternionModel MakeQuaternionModel(const Case& c, const QuaternionOptions& o) {
  QuaternionModel m;
  ValidateGravity(c.gravity, "environment: ");
  m.gravity = c.gravity;
  const ForebodyData& fb = c.forebody;
  if (c.bodies.forebody) {
    SetDirectForebody(*c.bodies.forebody, &m);
  } else {
  m.forebody_mass = fb.weight / kListingG0;
  if (!(m.forebody_mass > 0)) {
    throw InputError("item z: WT = " + std::to_string(fb.weight) + " must be positive");
  }
  m.p_BoBcm_B = ToVector(fb.p_BoBcm_B);
  m.p_BoBt_B = ToVector(fb.p_BoBt_B);
  // I_O (about the body axes at O, 1974 sign of the products) → I_cm by the parallel-axis
  // theorem: I_O = I_cm + M (|r|² 1 − r rᵀ).
  const Eigen::Matrix3d I_O =
      InertiaTensorFrom1974(fb.ixb, fb.iyb, fb.izb, fb.ixyb, fb.ixzb, fb.iyzb);
  const Eigen::Vector3d& r = m.p_BoBcm_B;
  m.I_Bcm_B = I_O - m.forebody_mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() -
                                       r * r.transpose());
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.I_Bcm_B).eigenvalues().minCoeff() <= 0) {
    throw InputError("items z/aa: the inertia about the c.g. (IXB … about O less M·offset²) is "
                     "not positive definite");
  }
  }
  m.environment = MakeEnvironment(c);
  if (c.forebody_aero) {
    m.f_tables = MakeForebodyAeroTables(*c.forebody_aero);
    m.f_params = MakeForebodyAeroParams(*c.forebody_aero, fb.ref_area, fb.ref_length);
  }
  m.mass_rates = o.mass_rates;
  m.decelerator_damping = o.decelerator_damping;
  m.added_mass_terms = o.added_mass_terms;
  if (m.added_mass_terms.density_rate && c.atmosphere.model != AtmosphereModel::k1962) {
    // ρ̇ is taken through the 1962 model's layers (CalcDensityRate1962) only.
    throw InputError("--added-mass-terms density-rate: needs the 1962 atmosphere (the case "
                     "sets environment.atmosphere to another model)");
  }
  if (c.decelerator && c.bodies.decelerator) {
    m.has_decelerator = true;
    const DirectBodyData& b = *c.bodies.decelerator;
    DirectDeceleratorModel& d = m.direct_decelerator.emplace();
    d.mass = b.mass;
    d.I_Po_P = ToMatrix(b.I_Bcm_B);
    d.p_PoPc_P = ToVector(b.p_BoBt_B);
    d.drag_area = c.bodies.decelerator_drag_area.value_or(0.0);
    m.mass_model.real_mass = b.mass;  // the rows' decelerator weight
    if (!c.decelerator->tether.constant) {
      throw InputError("tether: a decelerator given directly needs the constant tether (KS, CS)");
    }
    m.tether_lin = MakeLinearTetherParams(c);
  } else if (c.decelerator) {
    m.has_decelerator = true;
    m.inflation = MakeInflationParams(c);
    m.mass_model = MakeDeceleratorMassModel(MakeDeceleratorMassParams(c));
    if (c.decelerator->aero) {
      m.p_tables = MakeDeceleratorAeroTables(*c.decelerator->aero);
      m.p_params.reference_length = c.decelerator->body.dp;
      m.p_params.cg_to_confluence = m.mass_model.confluence_distance;
    }
    if (c.decelerator->tether.constant) {
      m.tether_lin = MakeLinearTetherParams(c);
    } else {
      m.tether_q = MakeQuasilinearTetherParams(c);
    }
    // The rigid decelerator's inertia: IXPB, IYPB at T0 (the apparent-mass model carries
    // their change as the canopy inflates). Evaluated with no latch: at T0 the automatic
    // model is before (or at) TOTR0, where SP = SPR0.
    const InflationState unlatched;
    const InflationOutput<double> in =
        EvaluateInflation<double>(m.inflation, unlatched, c.control.t0, 0.0);
    const DeceleratorMassProperties<double> mp = CalcDeceleratorMassProperties(
        m.mass_model, in.area, in.area_rate, m.environment.Atmosphere(c.initial.p_IBo_I[2]).density,
        0.0);
    m.ixpb0 = mp.ixpb;
    m.iypb0 = mp.iypb;
  }
  m.t0 = c.control.t0;
  m.t_final = c.control.ttt;
  m.min_altitude = c.control.hhh;
  m.step = RunStep(c);
  m.output_steps = std::max(1.0, std::round(c.control.dtp));
  m.initial_state = MakeInitialState(c, m);
  m.initial_euler = {c.initial.psi, c.initial.theta, c.initial.phi};
  m.initial_decelerator_angles = {c.initial.psi_p, c.initial.theta_p};
  // A body given directly: the first row's branch is its initial attitude's (or its
  // given Euler angles).
  if (c.bodies.forebody) {
    const BodyInitialData& in = c.bodies.forebody->initial;
    const auto fb0 = UnpackRigidBody<double>(m.initial_state, CaseMultibodyIndex::kForebodyState);
    m.initial_euler = in.euler ? EulerAngles1974{(*in.euler)[0], (*in.euler)[1], (*in.euler)[2]}
                               : ExtractEulerAngles1974(fb0.R_IB.transpose());
  }
  if (c.bodies.decelerator) {
    const auto dc0 = UnpackRigidBody<double>(m.initial_state, CaseMultibodyIndex::kDeceleratorState);
    m.initial_decelerator_angles = ExtractDeceleratorAngles1974(Eigen::Vector3d(dc0.R_IB.col(0)));
  }
  return m;
}

double RunStep(const Case& c) {
  const double dt1 = CaseStep(c);
  if (!(dt1 > 0)) throw InputError("item mm: DT1 = " + std::to_string(dt1) + " must be positive");
  return dt1;
}

namespace {

void WriteBody(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Matrix3d& R_IB,
               const Eigen::Vector3d& w_B, int offset, Eigen::VectorXd* x) {
  using Idx = RigidBodyStateIndex;
  x->segment<3>(offset + Idx::kPx) = p;
  x->segment<3>(offset + Idx::kVx) = v;
  Eigen::Quaterniond q(R_IB);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;  // scalar part ≥ 0 (either sign is the same attitude)
  (*x)(offset + Idx::kQ0) = q.w();
  (*x)(offset + Idx::kQ0 + 1) = q.x();
  (*x)(offset + Idx::kQ0 + 2) = q.y();
  (*x)(offset + Idx::kQ0 + 3) = q.z();
  x->segment<3>(offset + Idx::kWx) = w_B;
}

/// A body given directly: its own initial state, the quaternion as given (normalized).
void WriteDirectBody(const BodyInitialData& in, int offset, Eigen::VectorXd* x) {
  using Idx = RigidBodyStateIndex;
  x->segment<3>(offset + Idx::kPx) = ToVector(in.p_IBcm_I);
  x->segment<3>(offset + Idx::kVx) = ToVector(in.v_IBcm_I);
  for (int i = 0; i < 4; ++i) (*x)(offset + Idx::kQ0 + i) = in.q_IB[static_cast<std::size_t>(i)];
  x->segment<3>(offset + Idx::kWx) = ToVector(in.w_IB_B);
}

/// The 1974 decelerator's initial state from the tether attachment Bt (eq. 15–17 and the
/// listing's XP = X + A·CC(1,1) … − (LTO + DLTO + AP)·CCP(1,1)).
void PlaceDecelerator1974(const Case& c, const QuaternionModel& m, const Eigen::Vector3d& p_IBt_I,
                          Eigen::VectorXd* x_out) {
  const core::models::InitialState& ic = c.initial;
  const EulerSinesP1974<double> sp = SinesOfP1974(ic.psi_p, ic.theta_p);
  const Eigen::Matrix3d Cp = CalcCp(sp);  // [Cp] of eq. (6): R_PI
  const double reach = c.decelerator->tether.lto + c.decelerator->tether.dlto +
                       m.mass_model.confluence_distance;
  const Eigen::Vector3d p_IPo_I = p_IBt_I - reach * Cp.row(0).transpose();
  const Eigen::Vector3d v_IPo_I(ic.vp * std::cos(ic.gam_p) * std::cos(ic.chi_p),
                                ic.vp * std::cos(ic.gam_p) * std::sin(ic.chi_p),
                                ic.vp * std::sin(ic.gam_p));
  // No roll of its own at the start (eq. 15–17).
  const Eigen::Vector3d w_P = DeceleratorBodyRates(sp, ic.psi_p_dot, ic.theta_p_dot);
  WriteBody(p_IPo_I, v_IPo_I, Cp.transpose(), w_P, CaseMultibodyIndex::kDeceleratorState, x_out);
}

}  // namespace

Eigen::VectorXd MakeInitialState(const Case& c, const QuaternionModel& m) {
  const core::models::InitialState& ic = c.initial;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.has_decelerator ? 26 : 13);
  if (c.bodies.forebody) WriteDirectBody(c.bodies.forebody->initial, 0, &x);
  if (c.bodies.decelerator) {
    WriteDirectBody(c.bodies.decelerator->initial, CaseMultibodyIndex::kDeceleratorState, &x);
  }
  if (c.bodies.forebody && (c.bodies.decelerator || !m.has_decelerator)) return x;
  if (c.bodies.forebody) {
    // A 1974 decelerator behind a direct forebody: placed from the attachment as below.
    const auto fb = UnpackRigidBody<double>(x, CaseMultibodyIndex::kForebodyState);
    PlaceDecelerator1974(c, m, fb.PointPosition(Eigen::Vector3d(m.p_BoBt_B - m.p_BoBcm_B)), &x);
    return x;
  }
  const Eigen::Matrix3d C = RotationBIFrom1974({ic.psi, ic.theta, ic.phi});
  const Eigen::Matrix3d R_IB = C.transpose();
  const Eigen::Vector3d w_B = ToVector(ic.w_IB_B);
  const Eigen::Vector3d p_IBo_I = ToVector(ic.p_IBo_I);
  // XD = V·CGAM·CCHI, YD = V·CGAM·SCHI, ZD = V·SGAM: the velocity of O.
  const Eigen::Vector3d v_IBo_I(ic.v * std::cos(ic.gam) * std::cos(ic.chi),
                                ic.v * std::cos(ic.gam) * std::sin(ic.chi),
                                ic.v * std::sin(ic.gam));
  const Eigen::Vector3d p_IBcm_I = p_IBo_I + R_IB * m.p_BoBcm_B;
  const Eigen::Vector3d v_IBcm_I = v_IBo_I + R_IB * w_B.cross(m.p_BoBcm_B);
  WriteBody(p_IBcm_I, v_IBcm_I, R_IB, w_B, 0, &x);
  if (m.has_decelerator && !c.bodies.decelerator) {
    PlaceDecelerator1974(c, m, p_IBo_I + R_IB * m.p_BoBt_B, &x);
  }
  return x;
}

CaseParameters<double> CaseParametersOf(const QuaternionModel& m) {
  CaseParameters<double> p;
  p.tether_stiffness_scale = 1.0;
  p.tether_damping_ratio = m.tether_q ? m.tether_q->damping_ratio : 0.0;
  return p;
}

Eigen::Vector3d TetherPointOnForebody(const QuaternionModel& m) {
  return m.p_BoBt_B - m.p_BoBcm_B;
}

Eigen::Vector3d TetherPointOnDecelerator(const QuaternionModel& m) {
  if (m.direct_decelerator) return m.direct_decelerator->p_PoPc_P;
  return Eigen::Vector3d(m.mass_model.confluence_distance, 0.0, 0.0);
}

multibody::Model MakeCaseMultibodyModel(const QuaternionModel& m, QuaternionRunState& run) {
  multibody::Model model = MakeCaseMultibodyModel(m);
  model.case_1974->inflation = &run.inflation;
  model.case_1974->clamp = &run.clamp;
  return model;
}

sequence::SequenceCase MakeCaseSequence(const QuaternionModel& m, long rows) {
  sequence::SequenceCase s;
  s.initial = MakeCaseMultibodyModel(m);
  s.initial_state = multibody::MultibodySystem(s.initial).UnpackState(m.initial_state);
  s.t0_s = m.t0;
  s.output_interval_s = m.step * m.output_steps;
  s.t_end_s = s.t0_s + static_cast<double>(rows) * s.output_interval_s;  // the last row's time
  return s;
}

multibody::Model MakeCaseMultibodyModel(const QuaternionModel& m) {
  using Idx = CaseMultibodyIndex;
  multibody::Model model;
  model.environment = m.environment;
  model.gravity = m.gravity;  // not applied: CaseLoads puts g(Z) at O on both bodies
  multibody::Case1974Binding b;
  b.model = &m;
  b.forebody = Idx::kForebody;
  const CaseParameters<double> p = CaseParametersOf(m);
  b.tether_stiffness_scale = p.tether_stiffness_scale;
  b.tether_damping_ratio = p.tether_damping_ratio;

  multibody::Node forebody;
  forebody.name = "forebody";
  forebody.mass_kg = m.forebody_mass;
  forebody.I_Bcm_B = m.I_Bcm_B;
  forebody.aero.kind = multibody::NodeAero::Kind::kForebody1974;
  model.nodes.push_back(forebody);
  if (m.has_decelerator) {
    b.decelerator = Idx::kDecelerator;
    multibody::Node decelerator;
    decelerator.name = "decelerator";
    decelerator.aero.kind = multibody::NodeAero::Kind::kDecelerator1974;
    if (m.direct_decelerator) {  // a general rigid body: Newton–Euler, full tensor
      decelerator.mass_kg = m.direct_decelerator->mass;
      decelerator.I_Bcm_B = m.direct_decelerator->I_Po_P;
    } else {
      KirchhoffDecelerator k;
      k.mass = m.mass_model.real_mass;
      k.axial_inertia = m.ixpb0;
      k.transverse_inertia = m.iypb0;
      decelerator.kirchhoff = k;
      decelerator.mass_kg = k.mass;
      decelerator.I_Bcm_B = Eigen::Vector3d(m.ixpb0, m.iypb0, m.iypb0).asDiagonal();
    }
    model.nodes.push_back(decelerator);
    multibody::Link tether;
    tether.name = "tether";
    tether.a.node = Idx::kForebody;
    tether.a.p_BcmQ_B = TetherPointOnForebody(m);
    tether.b.node = Idx::kDecelerator;
    tether.b.p_BcmQ_B = TetherPointOnDecelerator(m);
    tether.law.form = multibody::LinkLaw::Form::kCase1974;
    tether.law.rest_length_m =
        m.tether_q ? m.tether_q->tether_rest_length : m.tether_lin->rest_length;
    model.links.push_back(tether);
  }
  model.case_1974 = b;
  return model;
}

}  // namespace drogue::core::quaternion
