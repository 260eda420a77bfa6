#include "core/app/option_checks.h"

#include <algorithm>
#include <cmath>

#include "core/io/case_fields.h"
#include "core/models/error.h"
#include "core/models/work_limits.h"

using drogue::core::models::FormatCount;
using drogue::core::models::InputError;
using drogue::core::models::kMaxWorkLimit;

namespace drogue::core::app {

std::string OptionLabel(std::string_view key, OptionStyle style) {
  std::string label(key);
  if (style == OptionStyle::kPython) return label;
  std::replace(label.begin(), label.end(), '_', '-');
  return "--" + label;
}

bool IsFiniteNumber(double x) { return std::isfinite(x); }
bool IsPositiveFinite(double x) { return std::isfinite(x) && x > 0; }
bool IsNonNegativeFinite(double x) { return std::isfinite(x) && x >= 0; }
bool IsWorkLimit(double x) { return x >= 1 && x <= kMaxWorkLimit; }

std::string WorkLimitDescription() {
  return "a number in [1, " + FormatCount(kMaxWorkLimit) + "]";
}

void RequirePositiveFinite(double value, std::string_view key, OptionStyle style) {
  if (IsPositiveFinite(value)) return;
  throw InputError(OptionLabel(key, style) + " = " + io::FormatNumber(value) +
                   ": must be a positive finite number");
}

void RequireWorkLimit(double value, std::string_view key, OptionStyle style) {
  if (IsWorkLimit(value)) return;
  throw InputError(OptionLabel(key, style) + " = " + io::FormatNumber(value) + ": must be " +
                   WorkLimitDescription());
}

void RequireChoice(const std::string& value, const std::vector<std::string>& choices,
                   std::string_view key, OptionStyle style) {
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return;
  std::string expected;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    expected += (i == 0 ? "" : (i + 1 == choices.size() ? " or " : ", ")) + choices[i];
  }
  throw InputError(OptionLabel(key, style) + " '" + value + "': expected " + expected);
}

const std::vector<std::string>& ModelChoices() {
  static const std::vector<std::string> v{"legacy", "quaternion"};
  return v;
}
const std::vector<std::string>& IntegratorChoices() {
  static const std::vector<std::string> v{"rk4", "dopri5"};
  return v;
}
const std::vector<std::string>& MassRatesChoices() {
  static const std::vector<std::string> v{"legacy", "kirchhoff"};
  return v;
}
const std::vector<std::string>& EulerChoices() {
  static const std::vector<std::string> v{"continuous", "principal"};
  return v;
}
const std::vector<std::string>& DeceleratorDampingChoices() {
  static const std::vector<std::string> v{"roll-invariant", "listing"};
  return v;
}

}  // namespace drogue::core::app
