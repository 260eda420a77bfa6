#pragma once
/// @file
/// SUNDIALS 6 integrators around a multibody::MultibodySystem, for the riser speed benchmark
/// only (issue 14, item 4): CVODE BDF with a dense linear solver and its difference-quotient
/// Jacobian, and ARKODE ARKStep IMEX with the links implicit (f_I = f − f_E, f_E the model of
/// ExplicitPartModel: gravity, aerodynamics and the rigid
/// bodies' kinematics and gyroscopic terms, which cancel in the difference) and a dense
/// linear solver with its difference-quotient Jacobian of f_I. Neither renormalizes the
/// quaternions (DP5(4) does after each step); their drift over the benchmark's second is
/// part of the accuracy measured.

#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <arkode/arkode_arkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "core/multibody/multibody_system.h"

namespace drogue::core::bench {

/// What one SUNDIALS run did.
struct SundialsStats {
  long rhs_evaluations = 0;  ///< of the full f (ARKODE: f_E + f_I calls, each an f)
  long steps = 0;
  long jacobian_evaluations = 0;  ///< difference-quotient Jacobians formed
  long jacobian_rhs_evaluations = 0;  ///< f calls inside them (included in rhs_evaluations)
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
};

namespace sundials_internal {

inline void Check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(what) + " failed: flag " + std::to_string(flag));
}

/// Evaluates system at (t, y) into ydot through Eigen copies (the system takes VectorXd).
struct Rhs {
  const multibody::MultibodySystem* system;
  mutable Eigen::VectorXd x, xdot;
  void operator()(double t, N_Vector y, N_Vector ydot) const {
    const auto n = static_cast<Eigen::Index>(NV_LENGTH_S(y));
    x = Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(y), n);
    system->CalcDerivative(t, x, &xdot);
    Eigen::Map<Eigen::VectorXd>(NV_DATA_S(ydot), n) = xdot;
  }
};

/// f (CVODE), f_E and f_I = f − f_E (ARKODE).
struct UserData {
  Rhs full, explicit_part;
  mutable Eigen::VectorXd fe;
  mutable long calls = 0;
};

inline int FullRhs(double t, N_Vector y, N_Vector ydot, void* data) {
  const auto* d = static_cast<const UserData*>(data);
  d->full(t, y, ydot);
  ++d->calls;
  return 0;
}

inline int ExplicitRhs(double t, N_Vector y, N_Vector ydot, void* data) {
  const auto* d = static_cast<const UserData*>(data);
  d->explicit_part(t, y, ydot);
  ++d->calls;
  return 0;
}

inline int ImplicitRhs(double t, N_Vector y, N_Vector ydot, void* data) {
  const auto* d = static_cast<const UserData*>(data);
  const auto n = static_cast<Eigen::Index>(NV_LENGTH_S(y));
  d->explicit_part(t, y, ydot);
  d->fe = Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(ydot), n);
  d->full(t, y, ydot);
  Eigen::Map<Eigen::VectorXd>(NV_DATA_S(ydot), n) -= d->fe;
  d->calls += 2;
  return 0;
}

/// Owns the SUNDIALS objects of one run.
struct Workspace {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  bool arkode = false;
  explicit Workspace(const Eigen::VectorXd& x0) {
    Check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    const auto n = static_cast<sunindextype>(x0.size());
    y = N_VNew_Serial(n, context);
    Eigen::Map<Eigen::VectorXd>(NV_DATA_S(y), x0.size()) = x0;
    A = SUNDenseMatrix(n, n, context);
    solver = SUNLinSol_Dense(y, A, context);
  }
  ~Workspace() {
    if (memory != nullptr) {
      if (arkode) {
        ARKStepFree(&memory);
      } else {
        CVodeFree(&memory);
      }
    }
    SUNLinSolFree(solver);
    SUNMatDestroy(A);
    N_VDestroy(y);
    SUNContext_Free(&context);
  }
  Eigen::VectorXd State() const {
    return Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(y), static_cast<Eigen::Index>(NV_LENGTH_S(y)));
  }
};

constexpr long kMaxSteps = 10'000'000;

}  // namespace sundials_internal

/// The explicit part of the IMEX split: `model` with every link's spring and damper zeroed
/// (the links stay, so riser cross-flow tangents stay valid).
inline multibody::Model ExplicitPartModel(multibody::Model model) {
  for (multibody::Link& link : model.links) {
    link.law.form = multibody::LinkLaw::Form::kLinear;
    link.law.stiffness_N_per_m = 0.0;
    link.law.damping_Ns_per_m = 0.0;
  }
  return model;
}

/// CVODE BDF (orders 1–5, Newton, dense LU, difference-quotient Jacobian) from (0, *x) to
/// t_end at scalar tolerances rtol, atol; *x is the final state.
inline SundialsStats IntegrateCvodeBdf(const multibody::MultibodySystem& system, double t_end,
                                       double rtol, double atol, Eigen::VectorXd* x) {
  namespace si = sundials_internal;
  si::UserData data{si::Rhs{&system, {}, {}}, si::Rhs{nullptr, {}, {}}, {}, 0};
  si::Workspace w(*x);
  w.memory = CVodeCreate(CV_BDF, w.context);
  if (w.memory == nullptr) throw std::runtime_error("CVodeCreate failed");
  si::Check(CVodeInit(w.memory, si::FullRhs, 0.0, w.y), "CVodeInit");
  si::Check(CVodeSStolerances(w.memory, rtol, atol), "CVodeSStolerances");
  si::Check(CVodeSetUserData(w.memory, &data), "CVodeSetUserData");
  si::Check(CVodeSetLinearSolver(w.memory, w.solver, w.A), "CVodeSetLinearSolver");
  si::Check(CVodeSetMaxNumSteps(w.memory, si::kMaxSteps), "CVodeSetMaxNumSteps");
  si::Check(CVodeSetStopTime(w.memory, t_end), "CVodeSetStopTime");
  double t = 0.0;
  si::Check(CVode(w.memory, t_end, w.y, &t, CV_NORMAL), "CVode");
  *x = w.State();
  SundialsStats s;
  long v = 0;
  CVodeGetNumSteps(w.memory, &v);
  s.steps = v;
  CVodeGetNumJacEvals(w.memory, &v);
  s.jacobian_evaluations = v;
  CVodeGetNumLinRhsEvals(w.memory, &v);
  s.jacobian_rhs_evaluations = v;
  CVodeGetNumErrTestFails(w.memory, &v);
  s.error_test_failures = v;
  CVodeGetNumNonlinSolvIters(w.memory, &v);
  s.nonlinear_iterations = v;
  s.rhs_evaluations = data.calls;
  return s;
}

/// ARKODE ARKStep IMEX (the default ARK4(3)6L[2]SA pair: ERK for f_E, ESDIRK for the links'
/// f_I; Newton, dense LU, difference-quotient Jacobian of f_I) from (0, *x) to t_end.
/// rhs_evaluations counts one per f_E call and two per f_I call (f_I = f − f_E).
inline SundialsStats IntegrateArkImex(const multibody::MultibodySystem& system,
                                      const multibody::MultibodySystem& explicit_part,
                                      double t_end, double rtol, double atol,
                                      Eigen::VectorXd* x) {
  namespace si = sundials_internal;
  si::UserData data{si::Rhs{&system, {}, {}}, si::Rhs{&explicit_part, {}, {}}, {}, 0};
  si::Workspace w(*x);
  w.arkode = true;
  w.memory = ARKStepCreate(si::ExplicitRhs, si::ImplicitRhs, 0.0, w.y, w.context);
  if (w.memory == nullptr) throw std::runtime_error("ARKStepCreate failed");
  si::Check(ARKStepSStolerances(w.memory, rtol, atol), "ARKStepSStolerances");
  si::Check(ARKStepSetUserData(w.memory, &data), "ARKStepSetUserData");
  si::Check(ARKStepSetLinearSolver(w.memory, w.solver, w.A), "ARKStepSetLinearSolver");
  si::Check(ARKStepSetMaxNumSteps(w.memory, si::kMaxSteps), "ARKStepSetMaxNumSteps");
  si::Check(ARKStepSetStopTime(w.memory, t_end), "ARKStepSetStopTime");
  double t = 0.0;
  si::Check(ARKStepEvolve(w.memory, t_end, w.y, &t, ARK_NORMAL), "ARKStepEvolve");
  *x = w.State();
  SundialsStats s;
  long v = 0;
  ARKStepGetNumSteps(w.memory, &v);
  s.steps = v;
  ARKStepGetNumJacEvals(w.memory, &v);
  s.jacobian_evaluations = v;
  ARKStepGetNumLinRhsEvals(w.memory, &v);
  s.jacobian_rhs_evaluations = 2 * v;
  ARKStepGetNumErrTestFails(w.memory, &v);
  s.error_test_failures = v;
  ARKStepGetNumNonlinSolvIters(w.memory, &v);
  s.nonlinear_iterations = v;
  s.rhs_evaluations = data.calls;
  return s;
}

}  // namespace drogue::core::bench
