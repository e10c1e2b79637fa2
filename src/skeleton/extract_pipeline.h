#pragma once
// Mesh or point cloud -> skeleton in the input's own coordinates: canonicalize, convert to P_rsc
// (Ha = Wa = 2 Hb), pool to the heatmap size, sample the canonical surface for inside tests
// (geometry/winding_number.h; meshes only), estimate the skeleton (by default seven times: from
// the shape and from it turned head for tail, keeping the more confident, then from that view's
// mirror image and from both turned about the long axis, combined joint by joint:
// skeleton/view_combination.h; the views of each round on threads of their own), lay a hand's
// metacarpal bases in the row its wrist and knuckles give (skeleton/metacarpal_row.h), keep its
// joints under the outer surface where they lie outside it (skeleton/joint_containment.h;
// meshes only), uncross its mirror chains (skeleton/view_combination.h), centre limb joints in
// their cross-sections (skeleton/limb_centring.h; meshes only), lay chain ends the maps collapsed
// along the surface (skeleton/collapsed_tips.h), move the joints the maps place steadily off
// back, along their bones or apart (skeleton/bone_offsets.h), move the joints the labels fix
// between their neighbours toward their place there (skeleton/chain_fractions.h), place a body's
// feet and hands by how far the surface reaches beyond them and an animal's ear tips on the ray
// to the ear's tip (skeleton/collapsed_tips.h), place a body's wrists and hands (a hand's last
// finger joints) again from closer views about them (skeleton/zoom_refinement.h; meshes only, with
// a zoom model), name left and right
// by the character's own sides (skeleton/anatomical_sides.h), map back. Times each stage.
#include <functional>
#include <string>
#include <vector>

#include "category/category_layout.h"
#include "core/mesh.h"
#include "core/point_cloud.h"
#include "core/skeleton.h"
#include "geometry/canonical_frame.h"
#include "geometry/winding_number.h"
#include "profile/spherical_profile.h"
#include "skeleton/view_combination.h"
#include "skeleton/skeleton_assembly.h"
#include "skeleton/zoom_refinement.h"

namespace supple {

struct ExtractResult {
  Skeleton skeleton;        ///< input coordinates
  Skeleton canonical;       ///< the same skeleton in the canonical frame
  CanonicalFrame frame;     ///< the mesh's canonical frame
  ImageStack profile;       ///< the networks' input: pooled P_rsc (or P_xyz), [3, Hb, Wb]
  ProfileVariant images = ProfileVariant::standard;  ///< what `profile` holds
  AssemblyTrace trace;      ///< LocNet maps, joint counts, branch of each joint
  double convert_ms = 0;    ///< canonicalization and conversion
  double embed_ms = 0;      ///< networks and assembly
  /// The view `profile` and `trace` were made in: canonical coordinates of the frame -> the
  /// view's (identity, or CanonicalFrame::half_turn when the turned shape won the turn test).
  Mat3 view = Mat3::Identity();
  /// The turn test chose the half-turned shape.
  bool turned() const { return view != Mat3::Identity(); }
};

/// Any method that turns the pooled profile [3, Hb, Wb] into a canonical skeleton and fills the
/// trace: the recurrent assembly (skeleton/skeleton_assembly.h) or the one-pass joint maps
/// (skeleton/joint_map_skeleton.h). `shape`: the canonical surface when the input is a mesh
/// (for inside tests), null for a splatted point cloud.
using SkeletonEstimator = std::function<Skeleton(const ImageStack& profile, const SurfaceWinding* shape, AssemblyTrace* trace)>;

struct ExtractOptions {
  /// Estimate a second time from the shape's mirror image (CanonicalFrame::mirror_reflection)
  /// and combine the two (skeleton/view_combination.h): one more conversion and estimate.
  bool mirror_pass = true;
  /// Estimate also from the chosen view turned about the shape's long axis by each of these
  /// angles (degrees; CanonicalFrame::long_axis_turn), and from its mirror image turned the same
  /// when mirror_pass, all combined with the first estimate (combine_view_estimates); each angle
  /// costs one or two more conversions and estimates (on two cores, one or two more in sequence
  /// where they run in pairs). On 120 validation-seed shapes per category (`supple eval`, CDJ /
  /// IoU %), none / +-8 / +-16 / +-20 / +-25: bodies with hair and clothes 2.365 / 54.2, 2.203 /
  /// 56.3, 2.146 / 58.3, 2.152 / 58.0, 2.182 / 57.4; hands 2.642 / 75.4, 2.438 / 78.0, 2.404 /
  /// 78.5; animals 1.729 / 78.6, 1.638 / 80.9, 1.651 / 81.0. Four angles (+-8 and +-16): bodies
  /// 2.131 / 58.4. Turns about an axis across the long one (+-8): bodies 2.159 to 2.207. The
  /// turn test's other estimate among them too (no more conversions): bodies 2.160, hands 2.432,
  /// animals 1.612 (+-16): not kept.
  std::vector<double> long_axis_turns = {16, -16};
  /// Where the views' estimates of a joint tie in agreement, the weight of how its bones fit the
  /// priors against its confidence (combine_view_estimates; 0: the more confident). The one-pass
  /// joint maps take kViewBoneWeight; the recurrent assembly 0 (30 validation-seed bodies, `supple eval
  /// --method branches`: CDJ 11.86 at 0, 12.24 at kViewBoneWeight).
  double view_bone_weight = kViewBoneWeight;
  /// Estimate also from the shape half-turned (CanonicalFrame::half_turn: the first and third
  /// principal axes' signs flipped, which the third-moment rule can get wrong when a shape is
  /// nearly balanced along them) and go on with the estimate of the higher mean joint
  /// confidence; the mirror pass then mirrors that view. One more conversion and estimate.
  /// On 120 generated shapes per category of the validation seed (`supple eval`, mirror pass),
  /// CDJ without / with: body (training mix) 2.847 / 2.790, hand 3.538 / 3.507, quadruped
  /// (training mix) 2.260 / 2.261.
  bool turn_test = true;
  /// Lay collapsed chain ends along the surface (skeleton/collapsed_tips.h), for the categories
  /// stretches_collapsed_tips names.
  bool stretch_tips = true;
  /// Move a quadruped's last tail joint out to the centre of the tail's round end, one tip
  /// radius inside it (skeleton/collapsed_tips.h, reach_tail_end), before the limb centring.
  bool tail_ends = true;
  /// Move the joints of limbs (skeleton/limb_centring.h, axial_joints) to the centres of their
  /// cross-sections; meshes only (a splatted cloud has no surface to cut). On 120 validation-seed
  /// shapes per category (`supple eval`), CDJ without / with: hands 3.072 / 3.002, bodies (hair
  /// 0.3, clothed 0.3) 2.736 / 2.701, chibi bodies 2.194 / 2.158, animals (bushy tails 0.2,
  /// stocky 0.2) 1.946 / 1.838; IoU bodies 45.8 / 46.9 %, animals 74.9 / 75.8 %.
  bool centre_limbs = true;
  /// Lay a hand's metacarpal bases as the row its wrist and knuckles give
  /// (skeleton/metacarpal_row.h). On 120 validation-seed hands (`supple eval`), CDJ without /
  /// with: plain 3.395 / 3.005, varied (--varied-share 1) 3.607 / 3.267; IoU 53.1 / 57.1 % and
  /// 51.6 / 55.3 %.
  bool metacarpal_row = true;
  /// Meshes of bodies: when the surface is its own mirror image (geometry/mirror_plane.h; a
  /// character in its bind pose), make the skeleton symmetric about that plane
  /// (skeleton/mirror_symmetry.h). On 120 validation-seed bodies generated mirror-symmetric
  /// (`supple generate --count 120 --seed 5652812 --symmetric-share 1`, with hair 0.3 and
  /// clothes 0.3 / chibi, 30 % of them blocky, 30 % long-limbed, hair 0.3; `supple eval`), CDJ
  /// without / with 1.397 / 1.307 and 2.071 / 2.021, IoU 64.5 / 65.6 % and 38.9 / 40.3 %; the
  /// posed validation bodies (none symmetric) unchanged. Animals are left out: no generated
  /// set is symmetric to choose it on.
  bool mirror_symmetry = true;
  /// Move the joints the joint maps place steadily off, along their bones or apart from their
  /// mirror partners, by the offsets measured for the shipped models (skeleton/bone_offsets.h),
  /// last before the sides are named. On 120 validation-seed shapes (`supple eval`), CDJ / IoU %
  /// without / with the ear bases and head along: animals 1.27 / 83.30 and 1.26 / 84.21, the
  /// training mix 1.80 / 80.89 and 1.79 / 81.55; the five real animals 5.97 / 17.5 and 5.92 /
  /// 17.8. The parts apart (an animal's ears, a body's feet and wrists): skeleton/bone_offsets.h.
  bool bone_offsets = true;
  /// Then move the joints whose place between their parent and child the labels fix tightly
  /// toward it (skeleton/chain_fractions.h): a body's wrists, collars and spine2, an animal's
  /// ears' middle joints. On 120 validation-seed shapes (`supple eval`, CDJ / IoU % without /
  /// with): bodies with hair and clothes 2.04 / 59.92 and 2.01 / 60.83, arms hanging 2.40 /
  /// 53.53 and 2.39 / 55.10; animals 1.26 / 84.21 and 1.25 / 84.34; the five real humans 3.64 /
  /// 34.98 and 3.64 / 38.89.
  bool chain_fractions = true;
  /// Then place the leaves whose labels lie at a fixed fraction of their bone's reach on the
  /// surface there (skeleton/collapsed_tips.h, place_leaves_by_reach): a body's feet and hands.
  bool leaf_reach = true;
  /// Then place the chain ends whose labels lie at a fixed fraction of the way from their
  /// chain's base to the tip the surface tapers to (skeleton/collapsed_tips.h,
  /// place_at_tip_reach): an animal's ear tips, with the ears' middle joints kept at their place
  /// between.
  bool tip_reach = true;
  /// Then place a body's wrists and hands (a hand's last finger joints) again from closer views
  /// of the surface about them (skeleton/zoom_refinement.h; zoom_refine.joints); meshes only,
  /// and only with a model (an empty `zoom.maps`: none).
  ZoomModel zoom;
  ZoomRefineOptions zoom_refine;
  /// How the mesh is converted: the variant the networks were trained on (point clouds are
  /// splatted into standard images only).
  ProfileVariant profile = ProfileVariant::standard;
};

ExtractResult extract_skeleton(const Mesh& mesh, const SkeletonEstimator& estimate, const ExtractOptions& options = {});

/// How a point cloud becomes a SUPPLE image.
enum class PointMethod {
  splat,          ///< points straight into the profiles (profile/point_splat.h)
  ball_pivoting,  ///< a surface first (geometry/point_surface.h), then the exact conversion
};
/// "splat" | "ball-pivoting"; throws InvalidArgument naming the accepted values.
PointMethod parse_point_method(const std::string& name);

/// The same for a point cloud (input coordinates); convert_ms includes the reconstruction.
ExtractResult extract_skeleton(const PointCloud& cloud, PointMethod method, const SkeletonEstimator& estimate,
                               const ExtractOptions& options = {});

}  // namespace supple
