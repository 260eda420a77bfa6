#include "core/app/linearize_request.h"

#include "core/io/case_fields.h"
#include "core/models/error.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::quaternion::Linearization;
using drogue::core::quaternion::LinearizeAt;

namespace drogue::core::app {

Linearization LinearizeCase(const Case& c, double at, OptionStyle style) {
  const std::string label = OptionLabel("at", style) + " " + io::FormatNumber(at);
  if (!IsFiniteNumber(at)) throw InputError(label + ": must be a finite number");
  // The range [T0, TTT] is LinearizeAt's own check (its message says "--at" from both).
  return LinearizeAt(c, at);
}

}  // namespace drogue::core::app
