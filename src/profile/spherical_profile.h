#pragma once
// Mesh -> SUPPLE surface image P_rsc (DESIGN 5, paper 3.2). Input: a mesh in canonical
// coordinates (inside the unit ball; see geometry/canonical_frame.h). Output: ImageStack
// [3, rows, cols] laid out as in profile/profile_grid.h.
//
// Every pixel is one curve (a ray, a semicircle, a circle); its value comes from exact
// curve-triangle intersections. Curves lying in a triangle's plane, and curves that only touch a
// triangle at a single point, do not count (a measure-zero set). Ties break toward the smaller
// coordinate, so the result is the same for any thread count.
#include <string>

#include "core/image_stack.h"
#include "core/mesh.h"
#include "profile/profile_grid.h"

namespace supple {

enum class ProfileMethod {
  scan_conversion,  ///< visit each triangle once, only the pixels whose curves can reach it
  brute_force,      ///< every pixel against every triangle (reference for tests and benchmarks)
};

/// What the input images record (paper 5.4, Tables 4 and 5): the SUPPLE definition, SUPPLE
/// with one channel changed, or the Cartesian baseline instead of SUPPLE (ablations). Every
/// other channel stays as defined.
enum class ProfileVariant {
  standard,        ///< P_r outermost rho, P_s theta nearest pi/2, P_c phi nearest pi
  innermost_ray,   ///< P'_r: rho of the innermost hit on the ray
  mean_longitude,  ///< P'_s: mean theta / pi of all intersections on the semicircle
  mean_latitude,   ///< P'_c: mean phi / (2 pi) of all intersections on the circle
  cartesian,       ///< P_xyz: the three depth images of profile/cartesian_profile.h, no SUPPLE
};
/// "standard" | "innermost-ray" | "mean-longitude" | "mean-latitude" | "cartesian"; throws
/// InvalidArgument naming the accepted values.
ProfileVariant parse_profile_variant(const std::string& name);
const char* profile_variant_name(ProfileVariant v);

struct ProfileOptions {
  int rows = 256;  ///< Ha
  int cols = 256;  ///< Wa
  ProfileMethod method = ProfileMethod::scan_conversion;
  ProfileVariant variant = ProfileVariant::standard;
};

/// All three channels. Multi-threaded with TBB (uses the calling arena's threads). With
/// ProfileVariant::cartesian: convert_to_cartesian's depth images (scan conversion) instead.
ImageStack convert_to_profile(const Mesh& canonical, const ProfileOptions& options = {});

/// One channel, written into out (which must be [3, rows, cols]). Throws InvalidArgument for
/// ProfileVariant::cartesian (its channels are not SUPPLE channels).
void convert_channel(const Mesh& canonical, ProfileChannel channel, const ProfileOptions& options,
                     ImageStack& out);

}  // namespace supple
