#include "visual/colormap.h"

#include <algorithm>
#include <cmath>

namespace supple {

std::array<std::uint8_t, 3> jet_color(double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto ramp = [&](double centre) { return std::clamp(1.5 - std::abs(4.0 * t - centre), 0.0, 1.0); };
  return {std::uint8_t(std::lround(255 * ramp(3.0))), std::uint8_t(std::lround(255 * ramp(2.0))),
          std::uint8_t(std::lround(255 * ramp(1.0)))};
}

}  // namespace supple
