#pragma once
/// @file
/// SUBR: one evaluation of the 1974 model at (t, q, q̇) — the shared core models (atmosphere,
/// inflation, added mass, aerodynamics, tether spring) followed by the Euler-angle equations
/// of motion — with the listing's side effects made explicit: the freeze of the forebody
/// accelerations within EPSI of θ = ±90°, the TNINY count, the stage latches of the
/// inflation model, the step halving it asks for, and the spring constant KS kept while
/// the tether is slack.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/output/output_schema.h"
#include "legacy_euler/equations_of_motion.h"
#include "legacy_euler/state.h"

namespace drogue::legacy_euler {

/// Options of the port that are not in a 1974 deck.
struct LegacyOptions {
  /// Evaluate sin/cos in single precision as the 1974 program did (SIN(SNGL(X))).
  bool single_precision_trig = true;
  /// Replace DT1 (for step-refinement studies); empty: the case's (or OPDT's) DT1.
  std::optional<double> dt1_override;
  /// Clamp the tether load at zero when the damper would push (TPD < 0: slack, TENS = 0), as
  /// the quaternion pair does; the listing lets TPD go negative. For cross-formulation
  /// studies (docs/cross-formulation.md), where it isolates that one physics difference.
  bool tension_only_tether = false;
};

/// The SUBR evaluation and the state it carries between calls.
class Subr {
 public:
  Subr(const core::Case& c, const LegacyOptions& options);
  ~Subr();
  Subr(const Subr&) = delete;
  Subr& operator=(const Subr&) = delete;

  /// Evaluates the accelerations at (t, state). `dt` is the listing's DT: the inflation model
  /// may halve it (as the listing does inside SUBR). Counts TNINY by `dt` when in the window.
  LegacyAccelerations Evaluate(double t, const LegacyState& state, double& dt);

  /// Fills the 98 output variables (SI, radians) of the last evaluation, plus FROZEN.
  void FillRow(double t, const LegacyState& state, core::OutputRow& row) const;

  /// True when the last evaluation held the forebody accelerations (the freeze).
  bool frozen() const;
  /// The listing's TNINY: DT summed over every SUBR call made inside the window.
  double tniny() const;
  /// The integration step DT1 [s]: the override, the case's, or OPDT's estimate.
  double dt1() const;
  /// Confluence distance AP [m] (for the initial decelerator placement).
  double ap() const;
  /// Tether tension of the last evaluation [N] (TENS).
  double tens() const;
  /// Table lookups that fell outside a table and were clamped, one line per table/axis.
  std::vector<std::string> ClampingReport() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace drogue::legacy_euler
