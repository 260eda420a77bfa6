#include "core/models/atmosphere.h"

#include <cmath>
#include <sstream>

#include "core/models/error.h"

namespace drogue::core::models::atmosphere_1962 {

void CheckAltitude(double altitude) {
  if (std::isnan(altitude) || altitude < kMinAltitude || altitude > kMaxAltitude) {
    std::ostringstream message;
    message.precision(10);
    message << "US Standard Atmosphere 1962: geometric altitude " << altitude << " m ("
            << altitude / units::kMetrePerFoot << " ft) is outside the tables' range ["
            << kMinAltitude << " m, " << kMaxAltitude << " m]";
    throw RunError(message.str());
  }
}

int FindLayer(double geopotential_altitude) {
  // DENS: DO 1 I = 2, 22 / IF (H - HB(I)) 2, 1, 1 / 1 CONTINUE / I = 23 / 2 I = I - 1.
  int i = 1;
  while (i < kLayerCount && geopotential_altitude >= kLayers[static_cast<std::size_t>(i)].base_altitude) {
    ++i;
  }
  return i - 1;
}

}  // namespace drogue::core::models::atmosphere_1962
