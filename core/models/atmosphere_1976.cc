#include "core/models/atmosphere_1976.h"

#include <cmath>
#include <sstream>

#include "core/models/error.h"
#include "core/models/units.h"

namespace drogue::core::models::atmosphere_1976 {

const std::array<Layer, kLayerCount>& Layers() {
  static const std::array<Layer, kLayerCount> layers = [] {
    std::array<Layer, kLayerCount> out{};
    double t = kSeaLevelTemperature, p = kSeaLevelPressure;
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = Layer{kBaseAltitude[i], t, p, kGradient[i]};
      if (i + 1 == out.size()) break;
      const double dh = kBaseAltitude[i + 1] - kBaseAltitude[i];
      const double t_top = t + kGradient[i] * dh;
      p = kGradient[i] == 0.0 ? p * std::exp(-kHydrostatic * dh / t)
                              : p * std::pow(t_top / t, -kHydrostatic / kGradient[i]);
      t = t_top;
    }
    return out;
  }();
  return layers;
}

void CheckAltitude(double altitude) {
  if (std::isnan(altitude) || altitude < kMinAltitude || altitude > kMaxAltitude) {
    std::ostringstream message;
    message.precision(10);
    message << "US Standard Atmosphere 1976: geometric altitude " << altitude << " m ("
            << altitude / units::kMetrePerFoot << " ft) is outside its range [" << kMinAltitude
            << " m, " << kMaxAltitude << " m]";
    throw RunError(message.str());
  }
}

int FindLayer(double geopotential_altitude) {
  int i = 0;
  while (i + 1 < kLayerCount &&
         geopotential_altitude >= kBaseAltitude[static_cast<std::size_t>(i + 1)]) {
    ++i;
  }
  return i;
}

}  // namespace drogue::core::models::atmosphere_1976
