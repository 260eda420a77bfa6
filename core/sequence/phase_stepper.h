#pragma once
/// @file
/// The integrator of one phase of a sequence run (issue 25): DP5(4) (core/numerics/
/// integrators.h), or CVODE BDF with the exact Jet Jacobian (core/numerics/cvode_bdf.h) when
/// the phase's fastest link mode is overdamped, behind one interface (the runner's hook).
///
/// Why that criterion (docs/riser.md, docs/performance.md "Stiff phases"): an explicit step
/// is held below 3.4/|λ| by the fastest link mode (core/multibody/stable_step.h). While that
/// mode oscillates (γ ≤ 2ω: a riser that rings) its waves must be resolved by any method and
/// DP5(4) is the cheapest; once it is overdamped (γ > 2ω, a riser's Kelvin–Voigt damping)
/// its eigenvalues are real, fast and decay: BDF steps over them at the step the slow motion
/// needs, and DP5(4) would spend its steps on stability alone.

#include <utility>
#include <optional>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/multibody/multibody_system.h"
#include "core/multibody/stable_step.h"
#include "core/numerics/cvode_bdf.h"
#include "core/numerics/integrators.h"

namespace drogue::core::multibody {

enum class PhaseMethod { kDormandPrince, kCvodeBdf };

/// kCvodeBdf when the model's fastest link mode (FindFastestLinkMode) is overdamped, its
/// damping bound γ above twice its stiffness bound ω; else kDormandPrince.
inline PhaseMethod ChoosePhaseMethod(const Model& model) {
  const FastestLinkMode mode = FindFastestLinkMode(model);
  return mode.gamma_per_s > 2.0 * mode.omega_rad_s ? PhaseMethod::kCvodeBdf
                                                   : PhaseMethod::kDormandPrince;
}

/// The chosen integrator, forwarding DormandPrince54's interface.
class PhaseStepper {
 public:
  using State = Eigen::VectorXd;

 private:
  // Calls f on the chosen integrator (defined first: its return type is deduced).
  template <class F>
  decltype(auto) With(F&& f) {
    if (bdf_) return f(*bdf_);
    return f(*dp5_);
  }

 public:
  PhaseStepper(const MultibodySystem& system, const DormandPrinceOptions& options,
               PhaseMethod method) {
    if (method == PhaseMethod::kCvodeBdf) {
      bdf_.emplace(system, options);
    } else {
      dp5_.emplace(system, options);
    }
  }

  int AddEvent(StateEvent<State> e) {
    return With([&](auto& s) { return s.AddEvent(std::move(e)); });
  }
  void SetStopTimes(std::vector<double> times, std::function<void(double, State*)> on_stop) {
    With([&](auto& s) { s.SetStopTimes(std::move(times), std::move(on_stop)); });
  }
  void SetStepObserver(std::function<void(double, double)> on_step) {
    With([&](auto& s) { s.SetStepObserver(std::move(on_step)); });
  }
  template <class Observer>
  IntegrationStats Integrate(double t0, State* x, double t_end,
                             const std::vector<double>& output_times, Observer&& observer) {
    return With([&](auto& s) { return s.Integrate(t0, x, t_end, output_times, observer); });
  }
  const IntegrationStats& stats() const { return bdf_ ? bdf_->stats() : dp5_->stats(); }
  State DenseOutput(double t) const {
    return bdf_ ? bdf_->DenseOutput(t) : dp5_->DenseOutput(t);
  }

 private:
  std::optional<DormandPrince54<MultibodySystem, State>> dp5_;
  std::optional<CvodeBdf<MultibodySystem>> bdf_;
};

}  // namespace drogue::core::multibody
