#pragma once
// Joints of an articulated shape lie inside it, so none can be further from the centre than the
// outermost surface along its own ray, the value of P_r (profile/profile_grid.h) there. This
// pulls estimated joints back under that bound. Canonical frame.
//
// An open surface breaks the bound: a ray that leaves through an opening (a hand cut at the
// wrist, a partial scan) has its outermost hit where it entered, short of the joints beyond. On
// 120 validation-seed hands the wrist, which sits in the cut, was pulled into the palm in 40 %
// of them (by half the bounding radius), so a joint that the surface's winding number puts
// inside stays where it is. Chosen on 120 validation-seed shapes per category (`supple eval`;
// hands / bodies / quadrupeds): CDJ without the inside test 3.68 / 2.78 / 2.14; inside from
// |winding| 0.5: 3.57 / - / -; 0.4: 3.51; 0.3: 3.16 / 2.77 / 2.12; 0.2: 3.12 / 2.77 / 2.12;
// 0.1: 3.12 / 2.77 / 2.12; no bound at all: 3.18 / 2.78 / 2.12.
#include "core/image_stack.h"
#include "core/skeleton.h"
#include "geometry/winding_number.h"

namespace supple {

struct ContainmentOptions {
  /// The canonical surface (null: none, every joint is bounded).
  const SurfaceWinding* shape = nullptr;
  /// `shape` is the surface seen through this map: a joint at p is looked up at shape_map * p.
  Mat3 shape_map = Mat3::Identity();
  /// A joint whose |winding number| is at least this is inside and stays.
  double inside_winding = 0.2;
};

/// For every joint not inside `options.shape`: rho is capped at P_r of the pixel its ray falls
/// in (the full-resolution profile [3, Ha, Wa]); a joint whose ray misses the shape (P_r = 0
/// there) moves to the nearest direction in the ray image that hits it (phi wraps), with rho
/// capped the same way. A shape with an empty ray image leaves the joints as they are.
void keep_joints_under_outer_surface(Skeleton& canonical, const ImageStack& profile, const ContainmentOptions& options = {});

}  // namespace supple
