#pragma once
/// @file
/// The shared models' parameters built from a Case, once for both formulations (so the
/// legacy and quaternion runs cannot read the same case into different physics).

#include "core/models/added_mass.h"
#include "core/models/automatic_step.h"
#include "core/models/case.h"
#include "core/models/parachute_inflation.h"
#include "core/models/tether_spring.h"

namespace drogue::core::models {

/// Drag-area history of the case's decelerator (TTIP/SSP used prefix, or the reefed stages);
/// validated. Requires c.decelerator.
InflationParams MakeInflationParams(const Case& c);

/// Added-mass and apparent-inertia parameters; canopy and line masses are the listing's
/// WTC/GO and WTL/GO. Requires c.decelerator.
DeceleratorMassParams MakeDeceleratorMassParams(const Case& c);

/// The quasilinear suspension-line + tether spring; validated. Requires c.decelerator.
QuasilinearTetherParams MakeQuasilinearTetherParams(const Case& c);

/// The constant spring-damper of a TOML case; validated. Requires c.decelerator->tether.constant.
LinearTetherParams MakeLinearTetherParams(const Case& c);

/// The 1974 automatic-step estimate's inputs (OPDT = 1: LS, WTP, WT, GLOAD, FSULT, AERATO).
/// Requires c.decelerator.
AutomaticStepParams MakeAutomaticStepParams(const Case& c);

/// The step DT1 [s]: the case's, or the automatic estimate when OPDT = 1 and the case has a
/// decelerator. Not checked for sign: callers apply their override first.
double CaseStep(const Case& c);

}  // namespace drogue::core::models
