#pragma once
// Point cloud -> SUPPLE image without a surface: each point (canonical coordinates, inside the
// unit ball) lands in one pixel per channel and keeps that channel's rule there (ray: the
// largest rho; longitude: theta / pi nearest 1/2; latitude: phi / 2pi nearest 1/2), spread over
// a small disc of pixels so that a cloud sparser than the grid still covers it.
// Output [3, rows, cols], layout of profile/profile_grid.h, empty pixels 0.
#include <vector>

#include "core/image_stack.h"
#include "core/mesh.h"

namespace supple {

struct SplatOptions {
  int rows = 256, cols = 256;
  int radius = 1;  ///< footprint radius in pixels (0: the point's own pixel only)
};

ImageStack splat_points(const std::vector<Vec3>& canonical_points, const SplatOptions& options = {});

}  // namespace supple
