#include "core/models/environment.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/models/error.h"
#include "core/models/units.h"

namespace drogue::core::models {
namespace environment_internal {

void ThrowOutsideTable(const std::string& what, double altitude, double lowest, double highest) {
  std::ostringstream message;
  message.precision(10);
  message << what << ": geometric altitude " << altitude << " m ("
          << altitude / units::kMetrePerFoot << " ft) is outside the table [" << lowest << " m, "
          << highest << " m]";
  throw RunError(message.str());
}

std::size_t FindSegment(const std::vector<double>& nodes, double z, const std::string& what) {
  if (std::isnan(z) || z < nodes.front() || z > nodes.back()) {
    ThrowOutsideTable(what, z, nodes.front(), nodes.back());
  }
  // The last node ≤ z, kept inside [0, n − 2] (z = the last node is the last segment's end).
  const auto upper = std::upper_bound(nodes.begin(), nodes.end(), z);
  const auto i = static_cast<std::size_t>(upper - nodes.begin());
  return std::min(i == 0 ? 0 : i - 1, nodes.size() - 2);
}

}  // namespace environment_internal

Environment MakeEnvironment(const Case& c) { return Environment{c.atmosphere, c.wind}; }

}  // namespace drogue::core::models
