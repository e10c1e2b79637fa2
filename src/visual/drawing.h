#pragma once
// Small raster primitives shared by the pictures: branch colours, discs and lines clipped to
// the picture. Pixel coordinates: x to the right, y down, pixel (x, y) centred at (x, y).
#include <array>
#include <cstdint>

#include "core/rgb_image.h"

namespace supple {

using Rgb = std::array<std::uint8_t, 3>;

/// A distinct colour per branch index (cycling after 7); index < 0 gives the root's grey-green.
Rgb branch_color(int branch);

/// Filled disc of integer radius r (0: one pixel) centred at the rounded (x, y).
void draw_disc(RgbImage& image, double x, double y, int r, const Rgb& color);

/// Line from (x0, y0) to (x1, y1), `r` pixels thick on each side.
void draw_line(RgbImage& image, double x0, double y0, double x1, double y1, const Rgb& color, int r = 0);

}  // namespace supple
