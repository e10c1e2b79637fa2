#pragma once
// Joints of a limb lie on its axis. The heatmaps place a joint along its bone well but across it
// only to a fraction of a pixel, and one pixel in phi spans more than a thin limb's radius far
// from the centre. The surface shows where the axis is: this moves a joint, across its bone
// only, to the centre of the limb's cross-section there (the plane through the joint normal to
// its bones). Frame and units: those of the skeleton and the mesh (the canonical frame in
// extraction, 1 = the bounding radius).
#include <string>
#include <vector>

#include "category/category_layout.h"
#include "core/mesh.h"
#include "core/skeleton.h"

namespace supple {

/// Chosen on 120 validation-seed shapes per category (`supple eval`, CDJ hands / bodies with hair
/// and clothes / chibi bodies / animals; 3.072 / 2.736 / 2.194 / 1.946 without): reach 0.03 /
/// 0.04 / 0.05 / 0.1: 3.009 / 3.001 / 2.995 / 2.986, 2.699 / 2.702 / 2.704 / 2.713, 2.157 / 2.158
/// / 2.166 / 2.224, 1.833 / 1.837 / 1.846 / 1.884; one round (reach 0.05) 2.999 / 2.697 / 2.192
/// / 1.857; hits within 0.15 (reach 0.05) 2.992 / 2.702 / 2.188 / 1.843.
struct LimbCentringOptions {
  /// Rays cast from the joint in its cross-section plane, evenly spaced (even: opposite pairs).
  int rays = 16;
  /// A ray counts only when it meets the surface within this distance; the joint moves only
  /// when at least `min_pairs` opposite pairs do.
  double max_hit = 0.25;
  int min_pairs = 6;
  /// Rounds of re-centring (each from the point the last one reached).
  int rounds = 3;
  /// A joint that would move further than this in all stays where it is.
  double reach = 0.04;
};

/// One step toward the centre of the cross-section of `mesh` by the plane through `p` normal to
/// `axis` (any length but 0), seen from p: rays in the plane meet the surface at t(u) and
/// t(-u), and the step is the least-squares c with (c - p).u = (t(u) - t(-u)) / 2 over the
/// pairs that hit within `options.max_hit`. For a circle that is its centre; for any centrally
/// symmetric section (an ellipse, a regular polygon) the centre is where the step is zero, so
/// rounds of it converge there. Returns p when fewer than `options.min_pairs` pairs hit.
Vec3 cross_section_centre(const Mesh& mesh, const Vec3& p, const Vec3& axis, const LimbCentringOptions& options = {});

/// The joints of a category's layout that lie on their limb's axis, or off it by a measured
/// bend lead. Centring every joint with one child below a parent with one child (the same
/// 120-shape sets, reach 0.05; mean error per joint): the knees, ankles, wrists and hands of
/// bodies, the legs' joints below the upper one and the tail past its base of animals, and the
/// fingers' joints past the knuckle came closer, while the spine (it lies toward the back, not in
/// the middle of the trunk), the head, the shoulders (their section cuts the chest), the elbows
/// and feet of bodies (within their IoU thresholds 47.5 -> 37.5 % and 35 -> 12 %), the ears of
/// animals (flat) and the thumb's second joint (its section cuts the palm) went further off.
/// Added to the chosen ones (CDJ with the chosen alone: hands 3.002, bodies 2.701, chibi 2.158,
/// animals 1.838): the body's neck 2.691 (chibi 2.158), elbows 2.731, head 2.722; the thumb's
/// second joint 3.020, the knuckles 3.024; the animals' neck and head 1.833, the tail's base
/// 1.842: none kept (the neck's gain is noise beside the others'). The elbows came in later with
/// their bend lead: an elbow's label lies toward its point, 0.014 from the centre at a bend of
/// 60 degrees (bend_leads); later models, `supple eval` on bodies with hair and clothes: not
/// centred 2.146, centred without the lead 2.178, with it 2.120.
std::vector<std::string> axial_joints(Category category);

/// Each joint of `skeleton` named in axial_joints of its category (none for an empty or other
/// category) moves to the centre of its limb's cross-section, the plane normal to the mean
/// direction of its bones (from its parent, and to its child when it has one), iterated
/// `options.rounds` times and kept only within `options.reach`; then, where it has one child,
/// on from the centre toward the outside of its bend by its lead (bend_leads of
/// category/bone_lengths.h; none for the generic names of adaptive chains). The leads on 120
/// validation-seed shapes per set (`supple eval`, CDJ without -> with): bodies with hair and
/// clothes 2.120 -> 2.088 (the elbows' lead in both), chibi 1.744 -> 1.734, symmetric 1.102 ->
/// 1.092, long-limbed 1.393 -> 1.390; hands 2.403 -> 2.391, varied hands 2.675 -> 2.664; animals
/// 1.650 -> 1.644, with carried tails 1.861 -> 1.851, varied 2.135 -> 2.132. Tried and not kept
/// (bodies with hair and clothes, 2.088 with the leads): a lead across the bend as well (the
/// labels' mean offset along the axis cross the outward direction, mirrored for right joints:
/// knees -0.0053, feet 0.0144 toward the big toe, the rest under 0.0035) 2.099; the feet centred
/// too, with leads from their parents' bend, 2.153 (2.142 without the one across). Returns how
/// many joints moved.
/// One pass over the faces finds those near each joint: on a generated body of 856,194 vertices
/// (`supple generate --augment subdivide=3`) extraction's embed time 76 ms without, 124 ms with.
int centre_joints_in_limbs(Skeleton& skeleton, const Mesh& mesh, const LimbCentringOptions& options = {});

}  // namespace supple
