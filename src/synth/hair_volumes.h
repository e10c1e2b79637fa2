#pragma once
// Hair as the separate, overlapping shells of game characters and scans: a cap over the top and
// back of the head, and for some heads long hair down the back, a ponytail or two buns. Each
// shell is a closed ellipsoid (a subdivided icosahedron), placed in the head's frame.
#include "core/mesh.h"
#include "core/random.h"

namespace supple {

/// Where the head is: any length unit (the hair comes out in the same one).
struct HeadFrame {
  Vec3 centre = Vec3::Zero();     ///< centre of the head's bounding box in the frame below
  Vec3 up = Vec3::UnitY();        ///< unit, chin to crown
  Vec3 forward = Vec3::UnitZ();   ///< unit, orthogonal to up, towards the face
  Vec3 down = -Vec3::UnitY();     ///< unit, the direction long hair falls (gravity)
  Vec3 half = Vec3::Ones();       ///< the box's half-extents along (up x forward, up, forward)
  double fall_room = 4;           ///< the most long hair may hang below the centre (to the hips)
};

/// The hair shells of one head, drawn from `rng`: a cap a little wider and deeper than the head,
/// lifted and pushed back so that its front stays behind the face (at most 0.92 half-depths
/// forward of the centre), and with probabilities 0.3 / 0.25 / 0.15 long hair (a slab 1-2.5 head
/// heights long, within the fall room), a ponytail or two buns. Faces wind outward.
Mesh hair_volumes(const HeadFrame& head, Random& rng);

}  // namespace supple
