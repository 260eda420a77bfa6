#pragma once
/// @file
/// SUNDIALS 6 integrators around a multibody::MultibodySystem, for the riser speed benchmark
/// only (issue 14, item 4): CVODE BDF with a dense linear solver and its difference-quotient
/// Jacobian (or, BandOrdering, a band solver on the state reordered so that every link joins
/// nearby states: its band difference quotients cost 2·half-bandwidth + 1 evaluations
/// instead of one per state), and ARKODE ARKStep IMEX with the links implicit (f_I = f − f_E, f_E the model of
/// ExplicitPartModel: gravity, aerodynamics and the rigid
/// bodies' kinematics and gyroscopic terms, which cancel in the difference) and a dense
/// linear solver with its difference-quotient Jacobian of f_I. Neither renormalizes the
/// quaternions (DP5(4) does after each step); their drift over the benchmark's second is
/// part of the accuracy measured.

#include <algorithm>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <arkode/arkode_arkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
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

/// A reordering of the state that makes a chain's Jacobian banded: the nodes in
/// breadth-first order along the links from node 0 (for a pair on a beaded riser: the
/// booster, the beads from end a, the chute), each node's states kept together.
struct BandOrdering {
  std::vector<int> permutation;  ///< state i of the solver is state permutation[i] of x
  int half_bandwidth = 0;        ///< over every link's two nodes and within each node
};

/// The ordering of `system`'s model (nodes not reached from node 0 follow in index order).
inline BandOrdering MakeBandOrdering(const multibody::MultibodySystem& system) {
  const multibody::Model& model = system.model();
  const multibody::StateLayout& layout = system.layout();
  const int nodes = static_cast<int>(model.nodes.size());
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(nodes));
  for (const multibody::Link& l : model.links) {
    neighbours[static_cast<std::size_t>(l.a.node)].push_back(l.b.node);
    neighbours[static_cast<std::size_t>(l.b.node)].push_back(l.a.node);
  }
  std::vector<int> order;
  std::vector<bool> seen(static_cast<std::size_t>(nodes), false);
  for (int start = 0; start < nodes; ++start) {
    if (seen[static_cast<std::size_t>(start)]) continue;
    std::queue<int> q;
    q.push(start);
    seen[static_cast<std::size_t>(start)] = true;
    while (!q.empty()) {
      const int n = q.front();
      q.pop();
      order.push_back(n);
      for (int m : neighbours[static_cast<std::size_t>(n)]) {
        if (!seen[static_cast<std::size_t>(m)]) {
          seen[static_cast<std::size_t>(m)] = true;
          q.push(m);
        }
      }
    }
  }
  const auto size_of = [&](int n) {
    return (n + 1 < nodes ? layout.offset(n + 1) : layout.size()) - layout.offset(n);
  };
  BandOrdering b;
  std::vector<int> first(static_cast<std::size_t>(nodes));  // node → its first solver index
  for (int n : order) {
    first[static_cast<std::size_t>(n)] = static_cast<int>(b.permutation.size());
    for (int k = 0; k < size_of(n); ++k) b.permutation.push_back(layout.offset(n) + k);
    b.half_bandwidth = std::max(b.half_bandwidth, size_of(n) - 1);
  }
  for (const multibody::Link& l : model.links) {
    const int lo = std::min(first[static_cast<std::size_t>(l.a.node)],
                            first[static_cast<std::size_t>(l.b.node)]);
    const int hi = std::max(first[static_cast<std::size_t>(l.a.node)] + size_of(l.a.node),
                            first[static_cast<std::size_t>(l.b.node)] + size_of(l.b.node));
    b.half_bandwidth = std::max(b.half_bandwidth, hi - 1 - lo);
  }
  return b;
}

namespace sundials_internal {

inline void Check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(what) + " failed: flag " + std::to_string(flag));
}

/// Evaluates system at (t, y) into ydot through Eigen copies (the system takes VectorXd).
/// With a permutation p (non-empty): solver state i is x(p[i]).
struct Rhs {
  const multibody::MultibodySystem* system;
  const std::vector<int>* permutation = nullptr;
  mutable Eigen::VectorXd x, xdot;
  void operator()(double t, N_Vector y, N_Vector ydot) const {
    const auto n = static_cast<Eigen::Index>(NV_LENGTH_S(y));
    const double* yd = NV_DATA_S(y);
    double* yo = NV_DATA_S(ydot);
    if (permutation == nullptr) {
      x = Eigen::Map<const Eigen::VectorXd>(yd, n);
      system->CalcDerivative(t, x, &xdot);
      Eigen::Map<Eigen::VectorXd>(yo, n) = xdot;
      return;
    }
    const std::vector<int>& p = *permutation;
    x.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) x(p[static_cast<std::size_t>(i)]) = yd[i];
    system->CalcDerivative(t, x, &xdot);
    for (Eigen::Index i = 0; i < n; ++i) yo[i] = xdot(p[static_cast<std::size_t>(i)]);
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
  /// Dense without `band`; else banded, y0 permuted.
  Workspace(const Eigen::VectorXd& x0, const BandOrdering* band) {
    Check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    const auto n = static_cast<sunindextype>(x0.size());
    y = N_VNew_Serial(n, context);
    double* yd = NV_DATA_S(y);
    if (band == nullptr) {
      Eigen::Map<Eigen::VectorXd>(yd, x0.size()) = x0;
      A = SUNDenseMatrix(n, n, context);
      solver = SUNLinSol_Dense(y, A, context);
      return;
    }
    for (sunindextype i = 0; i < n; ++i) yd[i] = x0(band->permutation[static_cast<std::size_t>(i)]);
    const auto w = static_cast<sunindextype>(band->half_bandwidth);
    A = SUNBandMatrix(n, w, w, context);
    solver = SUNLinSol_Band(y, A, context);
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
  /// The solver's state in the system's order.
  Eigen::VectorXd State(const BandOrdering* band) const {
    const auto n = static_cast<Eigen::Index>(NV_LENGTH_S(y));
    const Eigen::Map<const Eigen::VectorXd> yv(NV_DATA_S(y), n);
    if (band == nullptr) return yv;
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i) x(band->permutation[static_cast<std::size_t>(i)]) = yv(i);
    return x;
  }
};

constexpr long kMaxSteps = 10'000'000;

/// The functions of one SUNDIALS integrator (CVODE or ARKStep) that a run sets and reads:
/// their signatures agree, so one set-up and one read-out serve both.
struct SolverApi {
  using Counter = int (*)(void*, long*);
  int (*tolerances)(void*, double, double);
  int (*user_data)(void*, void*);
  int (*linear_solver)(void*, SUNLinearSolver, SUNMatrix);
  int (*max_steps)(void*, long);
  int (*stop_time)(void*, double);
  Counter steps, jacobians, jacobian_rhs, test_failures, nonlinear_iterations;
};

inline const SolverApi kCvode{CVodeSStolerances,      CVodeSetUserData,      CVodeSetLinearSolver,
                              CVodeSetMaxNumSteps,    CVodeSetStopTime,      CVodeGetNumSteps,
                              CVodeGetNumJacEvals,    CVodeGetNumLinRhsEvals,
                              CVodeGetNumErrTestFails, CVodeGetNumNonlinSolvIters};
inline const SolverApi kArkStep{ARKStepSStolerances,      ARKStepSetUserData,
                                ARKStepSetLinearSolver,   ARKStepSetMaxNumSteps,
                                ARKStepSetStopTime,       ARKStepGetNumSteps,
                                ARKStepGetNumJacEvals,    ARKStepGetNumLinRhsEvals,
                                ARKStepGetNumErrTestFails, ARKStepGetNumNonlinSolvIters};

/// Tolerances, user data, the linear solver, the step limit and the stop time.
inline void Configure(const SolverApi& api, Workspace* w, UserData* data, double rtol,
                      double atol, double t_end) {
  Check(api.tolerances(w->memory, rtol, atol), "setting the tolerances");
  Check(api.user_data(w->memory, data), "setting the user data");
  Check(api.linear_solver(w->memory, w->solver, w->A), "setting the linear solver");
  Check(api.max_steps(w->memory, kMaxSteps), "setting the step limit");
  Check(api.stop_time(w->memory, t_end), "setting the stop time");
}

inline long Read(void* memory, SolverApi::Counter get) {
  long v = 0;
  Check(get(memory, &v), "reading a counter");
  return v;
}

/// The stats of a finished run; `f_per_rhs_call`: f evaluations per call of the function
/// the difference-quotient Jacobian evaluates (ARKODE's f_I = f − f_E: 2).
inline SundialsStats ReadStats(const SolverApi& api, void* memory, long f_calls,
                               long f_per_rhs_call) {
  SundialsStats s;
  s.rhs_evaluations = f_calls;
  s.steps = Read(memory, api.steps);
  s.jacobian_evaluations = Read(memory, api.jacobians);
  s.jacobian_rhs_evaluations = f_per_rhs_call * Read(memory, api.jacobian_rhs);
  s.error_test_failures = Read(memory, api.test_failures);
  s.nonlinear_iterations = Read(memory, api.nonlinear_iterations);
  return s;
}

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

/// CVODE BDF (orders 1–5, Newton, difference-quotient Jacobian; dense LU, or band LU on the
/// state reordered by `band` when given) from (0, *x) to t_end at scalar tolerances rtol,
/// atol; *x is the final state.
inline SundialsStats IntegrateCvodeBdf(const multibody::MultibodySystem& system, double t_end,
                                       double rtol, double atol, Eigen::VectorXd* x,
                                       const BandOrdering* band = nullptr) {
  namespace si = sundials_internal;
  const std::vector<int>* p = band == nullptr ? nullptr : &band->permutation;
  si::UserData data{si::Rhs{&system, p, {}, {}}, si::Rhs{nullptr, nullptr, {}, {}}, {}, 0};
  si::Workspace w(*x, band);
  w.memory = CVodeCreate(CV_BDF, w.context);
  if (w.memory == nullptr) throw std::runtime_error("CVodeCreate failed");
  si::Check(CVodeInit(w.memory, si::FullRhs, 0.0, w.y), "CVodeInit");
  si::Configure(si::kCvode, &w, &data, rtol, atol, t_end);
  double t = 0.0;
  si::Check(CVode(w.memory, t_end, w.y, &t, CV_NORMAL), "CVode");
  *x = w.State(band);
  return si::ReadStats(si::kCvode, w.memory, data.calls, 1);
}

/// ARKODE ARKStep IMEX (the default ARK4(3)6L[2]SA pair: ERK for f_E, ESDIRK for the links'
/// f_I; Newton, dense LU, difference-quotient Jacobian of f_I) from (0, *x) to t_end.
/// rhs_evaluations counts one per f_E call and two per f_I call (f_I = f − f_E).
inline SundialsStats IntegrateArkImex(const multibody::MultibodySystem& system,
                                      const multibody::MultibodySystem& explicit_part,
                                      double t_end, double rtol, double atol,
                                      Eigen::VectorXd* x) {
  namespace si = sundials_internal;
  si::UserData data{si::Rhs{&system, nullptr, {}, {}}, si::Rhs{&explicit_part, nullptr, {}, {}},
                    {}, 0};
  si::Workspace w(*x, nullptr);
  w.arkode = true;
  w.memory = ARKStepCreate(si::ExplicitRhs, si::ImplicitRhs, 0.0, w.y, w.context);
  if (w.memory == nullptr) throw std::runtime_error("ARKStepCreate failed");
  si::Configure(si::kArkStep, &w, &data, rtol, atol, t_end);
  double t = 0.0;
  si::Check(ARKStepEvolve(w.memory, t_end, w.y, &t, ARK_NORMAL), "ARKStepEvolve");
  *x = w.State(nullptr);
  return si::ReadStats(si::kArkStep, w.memory, data.calls, 2);
}

}  // namespace drogue::core::bench
