#pragma once
// Brute-force SUPPLE conversion: every pixel's curve against every triangle, no culling.
// O(pixels x triangles); the reference the scan conversion is tested and benchmarked against.
// The ray channel uses an independent Moller-Trumbore ray-triangle test.
#include "core/mesh.h"
#include "profile/profile_grid.h"
#include "profile/spherical_profile.h"

namespace supple {

/// Writes channel `channel` ([rows, cols]) of the canonical mesh into out.
/// `variant` as in spherical_profile.h (ProfileVariant).
void convert_channel_brute_force(const Mesh& canonical, ProfileChannel channel, int rows, int cols, float* out,
                                 ProfileVariant variant = ProfileVariant::standard);

}  // namespace supple
