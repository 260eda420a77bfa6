#pragma once
/// @file
/// `drogue linearize` / drogue.linearize, once: the time checked finite (the message names
/// the option in the front end's spelling, OptionStyle) before the quaternion run to it and
/// the Jacobian there (core/quaternion/linearization.h, which checks it is in [T0, TTT]).

#include "core/app/option_checks.h"
#include "core/models/case.h"
#include "core/quaternion/linearization.h"

namespace drogue::core::app {

/// LinearizeAt(c, at) after InputError "LABEL T: must be a finite number".
quaternion::Linearization LinearizeCase(const models::Case& c, double at, OptionStyle style);

}  // namespace drogue::core::app
