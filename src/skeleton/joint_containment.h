#pragma once
// Joints of an articulated shape lie inside it, so none can be further from the centre than the
// outermost surface along its own ray, the value of P_r (profile/profile_grid.h) there. This
// pulls estimated joints back under that bound. Canonical frame.
#include "core/image_stack.h"
#include "core/skeleton.h"

namespace supple {

/// For every joint: rho is capped at P_r of the pixel its ray falls in (the full-resolution
/// profile [3, Ha, Wa]); a joint whose ray misses the shape (P_r = 0 there) moves to the nearest
/// direction in the ray image that hits it (phi wraps), with rho capped the same way. A shape
/// with an empty ray image leaves the joints as they are.
void keep_joints_under_outer_surface(Skeleton& canonical, const ImageStack& profile);

}  // namespace supple
