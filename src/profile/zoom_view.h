#pragma once
// A closer look at part of a shape: the canonical surface within a ball about a point, scaled to
// the unit ball, and its SUPPLE image (DESIGN 5) at a finer scale than the whole shape's. One
// pixel of a 128-pixel map of the whole shape spans 1/128 of the bounding radius in rho and
// 2 pi rho / 128 across, which is wider than a wrist far from the centre; a view of radius 0.25
// about the wrist spans 0.25/64 in rho at 64 pixels, and its angles matter only as far as the
// joint lies from the view's centre. Frames: canonical (1 = the bounding radius) and the view's
// (canonical - centre) / radius; no rotation between them.
#include "core/image_stack.h"
#include "core/mesh.h"

namespace supple {

struct ZoomOptions {
  double radius = 0.25;   ///< the view's ball, canonical units
  int profile_size = 128; ///< rows = cols of the view's profile before pooling
  int heatmap_size = 64;  ///< rows = cols of its maps (the profile pooled to this)
};

struct ZoomView {
  Vec3 centre = Vec3::Zero();  ///< canonical
  double radius = 1;           ///< canonical units
  /// The faces of the canonical mesh whose three corners lie within `radius` of the centre, in
  /// the view's frame (inside the unit ball); vertices no kept face uses are dropped.
  Mesh mesh;
  Vec3 to_view(const Vec3& canonical) const { return (canonical - centre) / radius; }
  Vec3 to_canonical(const Vec3& view) const { return centre + radius * view; }
};

/// The view of `canonical` about `centre`; radius must be positive (InvalidArgument).
ZoomView zoom_view(const Mesh& canonical, const Vec3& centre, double radius);

/// The view's SUPPLE image at options.profile_size, average-pooled to options.heatmap_size:
/// [3, heatmap_size, heatmap_size]. profile_size must be a multiple of heatmap_size.
ImageStack zoom_profile(const ZoomView& view, const ZoomOptions& options);

}  // namespace supple
