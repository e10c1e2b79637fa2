#pragma once
// SUPPLE -> points (paper Fig. 1 d): every non-empty pixel is one surface point.
#include <vector>

#include "core/image_stack.h"
#include "core/mesh.h"
#include "profile/profile_grid.h"

namespace supple {

/// Canonical-frame points of one channel of a [3, rows, cols] SUPPLE image, in row-major pixel order.
std::vector<Vec3> profile_points(const ImageStack& profile, ProfileChannel channel);

/// Points of all three channels, channel 0 first.
std::vector<Vec3> profile_points(const ImageStack& profile);

}  // namespace supple
