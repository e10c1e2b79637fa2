#pragma once
// A mirror-symmetric shape (geometry/mirror_plane.h) gets a mirror-symmetric skeleton. The
// networks see the two sides of a symmetric character in different places of the spherical
// images, so one arm may come out well and its partner folded or short; the shape itself says
// they are one another's mirror image. Any frame (the plane's and the skeleton's).
//   midline joints (names without left or right): moved onto the plane;
//   each limb pair (a left/right pair of joints whose parent is on the midline, with the chains
//   below them, partners by mirrored_name): when every joint of one chain lies within `agree`
//   of its partner's mirror image, both become the mean of the two (each the other's mirror
//   image; confidence the mean); otherwise the chain of the lower summed confidence becomes
//   the mirror image of the other (its confidences copied). A sided joint without its partner
//   stays where it is.
#include "core/skeleton.h"
#include "geometry/mirror_plane.h"

namespace supple {

struct MirrorSymmetryOptions {
  /// Canonical units (1 = the bounding radius): chains whose joints all lie this close to their
  /// partners' mirror images are averaged, others replaced by the more confident one's image.
  /// Chosen on the two symmetric validation sets of ExtractOptions::mirror_symmetry, CDJ at
  /// 0 (always replaced) / 0.05 / 0.1: 1.342 / 1.307 / 1.312 and 2.047 / 2.021 / 2.039.
  double agree = 0.05;
};

/// Symmetrizes `skeleton` about `plane` as above. Returns how many limb pairs had a chain
/// replaced by its partner's mirror image.
int symmetrize_skeleton(Skeleton& skeleton, const MirrorPlane& plane, const MirrorSymmetryOptions& options = {});

}  // namespace supple
