/// The convergence study of docs/convergence.md: the bare tethered pair run from its case
/// (data/benchmarks/tethered_pair.toml, the model `drogue run` builds), 10 s, with
///   - DP5(4) at rtol = atol = 1e-3 … 1e-12, with and without the slack/taut events located
///     (the event function L² − L0² that RunQuaternion gives its DP5(4) segments);
///   - RK4 at h = 10 ms … 12.5 µs, without events (fixed steps across the kinks) and with
///     them (a step that brackets a sign change of the event function is cut at the root,
///     found by the Illinois method on the RK4 step length, and continued from there; the
///     step onto the root still evaluates its last stages on either side of the switch, so
///     this removes the kink's O(h) error only in part: docs/convergence.md).
/// Events: none, the stretch L² − L0² (RunQuaternion's), or the full switch (the stretch
/// and the damper clamp T = 0 where the tether goes slack while still longer than L0).
/// Each line: the decelerator's final c.g. position error against the reference (DP5(4)
/// with events at rtol 1e-13) and the derivative evaluations it cost (those spent locating
/// roots included). Output: a Markdown table on stdout; with a path argument also the same
/// as CSV. Run: build/tests/benchmarks/tethered_pair_convergence [out.csv]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/read_case.h"
#include "core/multibody/multibody_system.h"
#include "core/numerics/integrators.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_run_state.h"
#include "tests/benchmarks/tethered_pair_case.h"

using drogue::core::models::Case;
using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::numerics::IntegrationStats;
using drogue::core::quaternion::MakeCaseMultibodyModel;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::QuaternionRunState;
using drogue::core::numerics::Rk4Step;
using drogue::core::numerics::StateEvent;
using drogue::core::models::UnpackRigidBody;

namespace drogue::core {
namespace {

using Idx = bench::PairStateIndex;
using State = bench::PairState;

constexpr double kDuration = 10.0;              // [s] the case's TTT
constexpr double kReferenceTolerance = 1e-13;   // DP5(4) rtol = atol of the reference
constexpr int kRootIterations = 60;             // Illinois iterations at most per crossing
constexpr double kRootTimeTolerance = 1e-13;    // [s] bracket width that ends a root search
constexpr double kRestLength = 2.0;             // [m] L0 of the case's tether
constexpr double kDampingOverStiffness = 1e4 / 1.5e6;  // [s] c / k of the case's tether


/// Which tether switches a run locates.
enum class Events {
  kNone,     ///< none: the steps run across the kinks
  kStretch,  ///< L² − L0² (what RunQuaternion gives its DP5(4) segments): the taut onset
  kSwitch,   ///< also the damper clamp T = k (L − L0) + c L̇ = 0 while L > L0 (the slack onset)
};
const char* Name(Events e) {
  return e == Events::kNone ? "none" : e == Events::kStretch ? "stretch L = L0" : "stretch and clamp T = 0";
}

/// The event function of `events` at x: its sign changes where the tether's force law does.
/// kSwitch: min(L − L0, T_law / k), positive exactly while the tether pulls (T > 0, L > L0).
double Switch(const multibody::MultibodySystem& system, const State& x, Events events) {
  if (events == Events::kStretch) return system.CalcLinkStretchFunction(0.0, x, 0);
  const auto fb = UnpackRigidBody<double>(x, Idx::kForebody);
  const auto dc = UnpackRigidBody<double>(x, Idx::kDecelerator);
  const Eigen::Vector3d p = dc.PointPosition(system.model().links[0].b.p_BcmQ_B) - fb.PointPosition(system.model().links[0].a.p_BcmQ_B);
  const Eigen::Vector3d v = dc.PointVelocity(system.model().links[0].b.p_BcmQ_B) - fb.PointVelocity(system.model().links[0].a.p_BcmQ_B);
  const double length = p.norm();
  const double elongation = length - kRestLength;
  return std::min(elongation, elongation + kDampingOverStiffness * p.dot(v) / length);
}

struct Result {
  std::string method;
  Events events;
  double parameter;  // rtol or h [s]
  long evaluations;
  double error;  // [m]
};

State RunDp5(const multibody::MultibodySystem& system, const State& x0, double tol, Events events, long* evals) {
  DormandPrinceOptions o;
  o.rtol = tol;
  o.atol = tol;
  DormandPrince54<multibody::MultibodySystem, State> dp(system, o);
  if (events != Events::kNone) {
    StateEvent<State> e;
    e.g = [&system, events](double, const State& y) { return Switch(system, y, events); };
    dp.AddEvent(e);
  }
  State x = x0;
  const IntegrationStats st = dp.Integrate(0.0, &x, kDuration, {}, [](double, const State&) {});
  *evals = st.rhs_evaluations;
  return x;
}

// One RK4 step of length h from (t, x), projected as the runs project.
State Rk4(const multibody::MultibodySystem& system, double t, const State& x, double h, long* evals) {
  State y = x;
  *evals += Rk4Step(system, t, h, &y);
  system.Project(&y);
  return y;
}

State RunRk4(const multibody::MultibodySystem& system, const State& x0, double h, Events events, long* evals) {
  State x = x0;
  *evals = 0;
  const long n = std::lround(kDuration / h);
  double t = 0.0;
  for (long k = 0; k < n; ++k) {
    const double t_next = static_cast<double>(k + 1) * h;
    State y = Rk4(system, t, x, t_next - t, evals);
    if (events != Events::kNone) {
      // Cut the step at each sign change of the event function inside it (Illinois on the
      // step length).
      while (true) {
        const double g0 = Switch(system, x, events), g1 = Switch(system, y, events);
        if ((g0 > 0) == (g1 > 0)) break;
        double a = 0.0, b = t_next - t, ga = g0, gb = g1;
        int side = 0;
        for (int i = 0; i < kRootIterations && b - a > kRootTimeTolerance; ++i) {
          const double c = b - gb * (b - a) / (gb - ga);
          const double gc = Switch(system, Rk4(system, t, x, c, evals), events);
          if ((gc > 0) == (gb > 0)) {
            b = c;
            gb = gc;
            if (side == +1) ga *= 0.5;
            side = +1;
          } else {
            a = c;
            ga = gc;
            if (side == -1) gb *= 0.5;
            side = -1;
          }
        }
        // Continue from just past the root (b: the kink is behind), then to t_next.
        x = Rk4(system, t, x, b, evals);
        t += b;
        if (!(t < t_next)) break;
        y = Rk4(system, t, x, t_next - t, evals);
      }
    }
    x = y;
    t = t_next;
  }
  return x;
}

}  // namespace
}  // namespace drogue::core

int main(int argc, char** argv) {
  using namespace drogue::core;
  const Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/benchmarks/tethered_pair.toml");
  const QuaternionModel model = MakeQuaternionModel(c, QuaternionOptions{});
  QuaternionRunState run;
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(model, run));
  const State x0 = model.initial_state;
  long evals = 0;
  const Eigen::Vector3d p_ref =
      RunDp5(system, x0, kReferenceTolerance, Events::kSwitch, &evals).segment<3>(Idx::kPpx);
  const Eigen::Vector3d p_check =
      RunDp5(system, x0, 1e-12, Events::kSwitch, &evals).segment<3>(Idx::kPpx);
  const Eigen::Vector3d p_rk4 =
      RunRk4(system, x0, 1.25e-5, Events::kSwitch, &evals).segment<3>(Idx::kPpx);
  std::printf("reference: DP5(4) locating both switches, rtol = atol = %.0e: decelerator c.g. at "
              "(%.9f, %.9f, %.9f) m; the same at 1e-12 differs by %.2e m, RK4 locating both at "
              "h = 12.5 us by %.2e m\n\n",
              kReferenceTolerance, p_ref.x(), p_ref.y(), p_ref.z(), (p_check - p_ref).norm(),
              (p_rk4 - p_ref).norm());
  std::vector<Result> results;
  for (int k = 3; k <= 12; ++k) {
    const double tol = std::pow(10.0, -k);
    for (const Events events : {Events::kNone, Events::kStretch, Events::kSwitch}) {
      const State x = RunDp5(system, x0, tol, events, &evals);
      results.push_back({"DP5(4)", events, tol, evals, (x.segment<3>(Idx::kPpx) - p_ref).norm()});
    }
  }
  for (const double h : {1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2.5e-5, 1.25e-5}) {
    for (const Events events : {Events::kNone, Events::kStretch, Events::kSwitch}) {
      const State x = RunRk4(system, x0, h, events, &evals);
      results.push_back({"RK4", events, h, evals, (x.segment<3>(Idx::kPpx) - p_ref).norm()});
    }
  }
  std::printf("| integrator | events located | rtol = atol or step h [s] | derivative evaluations | final decelerator position error [m] |\n");
  std::printf("| --- | --- | --- | --- | --- |\n");
  for (const Result& r : results) {
    std::printf("| %s | %s | %.3g | %ld | %.2e |\n", r.method.c_str(), Name(r.events),
                r.parameter, r.evaluations, r.error);
  }
  if (argc > 1) {
    std::ofstream csv(argv[1]);
    csv << "integrator,events,parameter,evaluations,error_m\n";
    for (const Result& r : results) {
      char line[160];
      std::snprintf(line, sizeof line, "%s,%d,%.6g,%ld,%.6e\n", r.method.c_str(), static_cast<int>(r.events),
                    r.parameter, r.evaluations, r.error);
      csv << line;
    }
  }
  return 0;
}
