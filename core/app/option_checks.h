#pragma once
/// @file
/// The checks of the run options that both front ends take (the `drogue` command line's
/// validators, tools/drogue/option_checks.h, and the Python module's arguments): one copy of
/// each range and choice, and one way to name an option in a message, so that `drogue run
/// --rtol -1` and `drogue.run(case, rtol=-1)` are refused alike.

#include <string>
#include <string_view>
#include <vector>

namespace drogue::core::app {

/// How a message names an option: the command line's `--apparent-mass-rates`, or Python's
/// keyword `apparent_mass_rates`.
enum class OptionStyle { kCommandLine, kPython };

/// `key` (snake_case, Python's spelling) as `style` writes it.
std::string OptionLabel(std::string_view key, OptionStyle style);

/// The ranges, each with the words its messages use.
bool IsFiniteNumber(double x);       ///< "a finite number"
bool IsPositiveFinite(double x);     ///< "a positive finite number"
bool IsNonNegativeFinite(double x);  ///< "a non-negative finite number"
bool IsWorkLimit(double x);          ///< in [1, kMaxWorkLimit] (core/models/work_limits.h)
/// "a number in [1, 1e+15]": the description of IsWorkLimit.
std::string WorkLimitDescription();

/// Throws InputError "LABEL = VALUE: must be a positive finite number" unless
/// IsPositiveFinite(value).
void RequirePositiveFinite(double value, std::string_view key, OptionStyle style);
/// As RequirePositiveFinite, for IsWorkLimit.
void RequireWorkLimit(double value, std::string_view key, OptionStyle style);
/// Throws InputError "LABEL 'VALUE': expected A or B" unless `value` is one of `choices`.
void RequireChoice(const std::string& value, const std::vector<std::string>& choices,
                   std::string_view key, OptionStyle style);

/// The choices of the named options (the command line's IsMember lists).
const std::vector<std::string>& ModelChoices();                ///< legacy, quaternion
const std::vector<std::string>& IntegratorChoices();           ///< rk4, dopri5
const std::vector<std::string>& MassRatesChoices();            ///< legacy, kirchhoff
const std::vector<std::string>& EulerChoices();                ///< continuous, principal
const std::vector<std::string>& DeceleratorDampingChoices();   ///< roll-invariant, listing

}  // namespace drogue::core::app
