#pragma once
// Mesh -> SUPPLE surface image P_rsc (DESIGN 5, paper 3.2). Input: a mesh in canonical
// coordinates (inside the unit ball; see geometry/canonical_frame.h). Output: ImageStack
// [3, rows, cols] laid out as in profile/profile_grid.h.
//
// Every pixel is one curve (a ray, a semicircle, a circle); its value comes from exact
// curve-triangle intersections. Curves lying in a triangle's plane, and curves that only touch a
// triangle at a single point, do not count (a measure-zero set). Ties break toward the smaller
// coordinate, so the result is the same for any thread count.
#include "core/image_stack.h"
#include "core/mesh.h"
#include "profile/profile_grid.h"

namespace supple {

enum class ProfileMethod {
  scan_conversion,  ///< visit each triangle once, only the pixels whose curves can reach it
  brute_force,      ///< every pixel against every triangle (reference for tests and benchmarks)
};

struct ProfileOptions {
  int rows = 256;  ///< Ha
  int cols = 256;  ///< Wa
  ProfileMethod method = ProfileMethod::scan_conversion;
};

/// All three channels. Multi-threaded with TBB (uses the calling arena's threads).
ImageStack convert_to_profile(const Mesh& canonical, const ProfileOptions& options = {});

/// One channel, written into out (which must be [3, rows, cols]).
void convert_channel(const Mesh& canonical, ProfileChannel channel, const ProfileOptions& options,
                     ImageStack& out);

}  // namespace supple
