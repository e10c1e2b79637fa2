#pragma once
// Colour maps for pictures of images.
#include <array>
#include <cstdint>

namespace supple {

/// MATLAB-style JET colour of t in [0, 1] (clamped): dark blue -> cyan -> yellow -> dark red.
std::array<std::uint8_t, 3> jet_color(double t);

}  // namespace supple
