#include "core/sequence/sequence_work.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/multibody/stable_step.h"
#include "core/multibody/state_layout.h"
#include "core/sequence/phase_state.h"
#include "core/sequence/sequence_validation.h"

using drogue::core::multibody::CalcModeRate;
using drogue::core::models::CheckWorkCount;
using drogue::core::multibody::FastestLinkMode;
using drogue::core::multibody::FindFastestLinkMode;
using drogue::core::models::FormatCount;
using drogue::core::multibody::StateLayout;
using drogue::core::models::WorkLimits;
using drogue::core::multibody::kDormandPrinceStabilityRadius;
using drogue::core::models::kMaxWorkLimit;

namespace drogue::core::sequence {
namespace {

// An estimate for a message: three digits.
std::string Approx(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// The riser whose bead is `node`, or nullptr.
const RiserParts* RiserOfBead(const PhaseState& phase, const std::string& node) {
  for (const RiserParts& r : phase.risers) {
    if (std::find(r.beads.begin(), r.beads.end(), node) != r.beads.end()) return &r;
  }
  return nullptr;
}

// The most beads (< the riser's n0) whose run fits both limits, scaling the bead's bounds
// with n as the riser's expansion does (ω ∝ n + 1, γ ∝ (n + 1)², 6 states a bead); 0: none.
int MostBeadsThatFit(const FastestLinkMode& mode, int n0, double state_size, double run_s,
                     double max_steps, double max_work) {
  for (int n = n0 - 1; n >= 1; --n) {
    const double s = static_cast<double>(n + 1) / static_cast<double>(n0 + 1);
    const double rate = CalcModeRate(mode.omega_rad_s * s, mode.gamma_per_s * s * s);
    const double steps = run_s * rate / kDormandPrinceStabilityRadius;
    const double states = state_size - 6.0 * static_cast<double>(n0 - n);
    if (steps <= max_steps && steps * states <= max_work) return n;
  }
  return 0;
}

void CheckPhase(const PhaseState& phase, double run_s, const WorkLimits& limits) {
  const FastestLinkMode mode = FindFastestLinkMode(phase.model);
  if (mode.node < 0) return;
  const double state_size = static_cast<double>(StateLayout(phase.model).size());
  const double steps = run_s * mode.rate_per_s / kDormandPrinceStabilityRadius;
  const double max_steps = std::min(limits.max_steps, kMaxWorkLimit);
  const double max_work = std::min(limits.max_work, kMaxWorkLimit);
  if (steps <= max_steps && steps * state_size <= max_work) return;

  const std::string& node = phase.model.nodes[static_cast<std::size_t>(mode.node)].name;
  const RiserParts* riser = RiserOfBead(phase, node);
  const std::string who = riser != nullptr
      ? "riser '" + riser->name + "' with " + std::to_string(riser->beads.size()) + " beads"
      : "the links at body '" + node + "'";
  const std::string inputs =
      who + ": its fastest mode, |λ| ≈ " + Approx(mode.rate_per_s) + " 1/s, limits DP5(4) to " +
      "steps ≤ " + Approx(kDormandPrinceStabilityRadius / mode.rate_per_s) + " s, " +
      Approx(steps) + " steps of " + FormatCount(state_size) + " states over t_end − t0 = " +
      FormatCount(run_s) + " s";
  std::string fewer;
  if (riser != nullptr) {
    const int n = MostBeadsThatFit(mode, static_cast<int>(riser->beads.size()), state_size, run_s,
                                   max_steps, max_work);
    if (n > 0) fewer = ", or give riser '" + riser->name + "' at most " + std::to_string(n) + " beads";
  }
  CheckWorkCount(std::round(steps), max_steps, "steps", inputs, "--max-steps" + fewer);
  CheckWorkCount(std::round(steps * state_size), max_work, "state-steps (steps × state size)", inputs,
                 "--max-work" + fewer);
}

}  // namespace

void CheckSequenceWork(const SequenceCase& sequence, const WorkLimits& limits) {
  const double run_s = sequence.t_end_s - sequence.t0_s;
  ForEachSequencePhase(sequence, [&](const PhaseState& phase) { CheckPhase(phase, run_s, limits); });
}

}  // namespace drogue::core::sequence
