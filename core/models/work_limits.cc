#include "core/models/work_limits.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/models/error.h"

namespace drogue::core::models {

double OutputIntervalCount(double t0, double t_end, double interval) {
  const double n = std::floor((t_end - t0) / interval + kGridSlack);
  return n < 0 ? 0.0 : n;  // NaN stays NaN, so CheckWorkCount refuses it
}

std::string FormatCount(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

void CheckWorkCount(double count, double limit, const std::string& what,
                    const std::string& inputs, const std::string& option) {
  limit = std::min(limit, kMaxWorkLimit);
  if (count >= 0 && count <= limit) return;  // false for NaN
  throw InputError("the run needs " + FormatCount(count) + " " + what + " (" + inputs +
                   "), more than the limit of " + FormatCount(limit) + ": raise it with " +
                   option);
}

}  // namespace drogue::core::models
