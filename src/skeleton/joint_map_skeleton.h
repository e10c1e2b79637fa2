#pragma once
// Skeleton inference in one pass (the paper's P_rsc-e2e variant): a network gives one heatmap
// per joint of the category layout, in layout order; each is parsed (Eqn. 8) and the layout
// supplies names and parents. Canonical frame, [3 J, Hb, Wb] maps.
#include <vector>

#include "category/bone_lengths.h"
#include "category/category_layout.h"
#include "core/image_stack.h"
#include "core/skeleton.h"
#include "geometry/winding_number.h"
#include "heatmap/joint_heatmap.h"
#include "skeleton/skeleton_assembly.h"

namespace supple {

/// Mirror joints closer than this (canonical units, 1 = the bounding radius) are taken to be one
/// blob parsed twice.
constexpr double kMirrorSeparation = 0.05;

/// A re-parse weaker than this fraction of the kept joint's confidence found no second blob.
constexpr double kLoneBlob = 0.5;

/// Like joints closer than this (canonical units) are taken to be one blob parsed twice
/// (choose_chains): the k-th joints of two fingers lie farther apart in 99 % of generated hands
/// (0.107 at the 1st percentile, 120 hands of the validation seed).
constexpr double kLikeSeparation = 0.1;
/// The same for the first joints of like branches, which sit close together at their junction:
/// a hand's metacarpal bases (index0-pinky0) lie farther apart in 99 % of generated hands
/// (0.049 at the 1st percentile, 120 hands of the validation seed; the knuckles 0.102).
constexpr double kLikeBaseSeparation = 0.04;

/// A joint parsed closer than this (canonical units) to a sibling (a joint of the same parent)
/// is taken to be on the sibling's blob (separate_mirror_pairs). Chosen on 120 validation-seed
/// bodies (`supple eval`, all passes; with hair and clothes / chibi), CDJ and IoU without the
/// sibling rule 2.701, 46.9 % / 2.158, 41.6 %; at 0.01 / 0.02 / 0.035: 2.685, 48.4 % / 2.168,
/// 41.8 %; 2.684, 48.7 % / 2.173, 41.6 %; 2.682, 48.6 % / 2.175, 41.7 %. Hands (no pairs) and
/// animals (CDJ 1.838, IoU 75.8 % with and without) unchanged.
constexpr double kSiblingCollision = 0.02;

/// A pair sharing its parent closer than this fraction of its typical separation
/// (pair_separations) is taken to be parsed onto one blob between its joints. Chosen on 120
/// validation-seed shapes (`supple eval`, all passes, with the sibling rule; bodies with hair and
/// clothes / chibi bodies / animals), CDJ without 2.684 / 2.173 / 1.838 (IoU bodies 48.7 %);
/// at 0.3 / 0.5 / 0.7: 2.648 / 2.170 / 1.838 (50.2 %), 2.652 / 2.172 / 1.843 (50.3 %), 2.669 /
/// 2.185 / 1.918 (49.9 %). Hands have no such pairs.
constexpr double kMergedPair = 0.3;

/// Training compares each shape with its mirrored labelling too (a canonical frame cannot tell
/// left from right), so a left and a right joint's maps may both hold both sides' blobs and
/// parse to the same one. For each mirror pair (layout's mirror_joints) parsed closer than
/// kMirrorSeparation, the less confident joint is parsed again outside that blob
/// (parse_joint_outside). A pair whose maps hold one blob only (no re-parse of at least
/// kLoneBlob) gets the more confident joint and its mirror image through the plane halfway
/// between the pair's parents, normal to their offset (for a pair sharing its parent, hips and
/// collars: through the parent, normal to the offset of the pair's children), each on the side
/// of its parent (child). A pair sharing its parent of which one joint lies within
/// kSiblingCollision of a sibling and the other does not (a collar on the neck: so in 72 of
/// 120 validation-seed bodies before this rule, in 1 after) has that joint parsed again outside
/// the sibling's blob, kept when at least kLoneBlob of the other's confidence and
/// kMirrorSeparation from it, else set to the other's mirror image as above. Last, a pair
/// sharing its parent closer than kMergedPair of its typical separation (pair_separations: the
/// collars, 0.05 apart, lie within two heatmap pixels, and maps holding both show one blob
/// between them) is spread about its middle to that separation, normal to the plane above.
/// `parsed`: one per joint; `frame`: the maps' (joint_heatmap.h).
void separate_mirror_pairs(const ImageStack& maps, const CategoryLayout& layout, std::vector<ParsedJoint>& parsed,
                           HeatmapFrame frame = HeatmapFrame::spherical);

/// Joints past a branch's first keep this far (canonical units) from the bones past the first
/// that the other branches of its group took, in the groups that hold mirror pairs
/// (choose_chains): one arm's chain does not run along the other arm. On 100 training-seed shapes
/// no such joint comes within 0.126 of the other arm, 0.086 of the other leg, 0.041 of an
/// animal's other legs (1st percentile over the pairs of legs) or 0.070 of its other ear. Chosen on
/// 120 validation-seed shapes (`supple eval`, all passes), CDJ at 0 / 0.03 / 0.05 / 0.08: bodies
/// with hair and clothes 2.412 / 2.376 / 2.374 / -, animals 1.779 / 1.777 / 1.778 / 1.797; chibi,
/// long-limbed, blocky and symmetric bodies within 0.003 of 0 throughout.
constexpr double kPartnerBoneSeparation = 0.03;

/// Weight of the bone-length prior against the candidates' log confidences in choose_chains.
/// Chosen on 120 generated shapes per category of the validation seed (`supple eval`, mirror
/// pass): CDJ body 2.84 / 2.77 / 2.72 / 2.82, hand 3.83 / 3.76 / 3.71 / 3.72 at 0.01 / 0.02 /
/// 0.04 / 0.08; quadruped 2.40 / 2.35 / 2.37 at 0.02 / 0.04 / 0.08.
constexpr double kBonePriorWeight = 0.04;

/// Every branch chooses its joints from its maps' candidates, alike branches together: each group
/// of the layout's alike_branches (the fingers, kLikeSeparation apart and their first joints
/// kLikeBaseSeparation; the quadruped's four legs, which hold mirror pairs, kMirrorSeparation
/// apart: a front and a hind paw may stand close), each other mirror pair (the body's legs and
/// arms, the ears; kMirrorSeparation apart), every other branch alone; groups in layout order, so a
/// junction is chosen before the chains hanging from it. Chosen on 120 validation-seed animals
/// (`supple eval`, mirror pass): the legs as one group, CDJ 2.348 -> 2.339 (2.375 kLikeSeparation
/// apart); as proportions beyond the breeds (`--varied-share 1`) 3.091 -> 3.076. A branch's chain
/// of candidates (one per joint) maximizes the sum of log confidences minus kBonePriorWeight times
/// the squared z-scores of its bone lengths against `priors` (category/bone_lengths.h; the first
/// bone from the junction's parse), by dynamic programming; branches choose in turn, none taking a
/// candidate that close to an earlier one's, and of every order the best total wins. With `shape`
/// (the canonical surface), a bone also loses kOutsideWeight times the share of its points at 1/4,
/// 1/2 and 3/4 that lie outside (|winding number| < kOutsideWinding and farther than kOutsideMargin
/// from the surface samples): a leg's chain does not jump through the air to another leg's paw.
/// With `bends` (one per joint: category/bone_lengths.h bend_limits), a joint also loses
/// kBendWeight times how far the cosine between its bone and its parent's falls below its limit:
/// a tail's outer joints do not fold back onto its middle, nor a hand onto its forearm. A joint
/// without an admissible candidate keeps its parse. Returns the total of the groups' best scores.
/// No-op (0) when `priors` is empty.
double choose_chains(const CategoryLayout& layout, const std::vector<BoneLength>& priors,
                     const std::vector<std::vector<ParsedJoint>>& candidates, std::vector<ParsedJoint>& parsed,
                     const SurfaceWinding* shape = nullptr, const std::vector<double>& bends = {});

/// Weight of a bend beyond the training shapes' in choose_chains, against the candidates' log
/// confidences. Chosen on 120 validation-seed shapes (`supple eval`, all passes), CDJ / IoU % at
/// 0 / 0.5 / 1 / 2 / 4: animals 1.841, 75.8 / 1.789, 77.4 / 1.779, 77.2 / 1.781, 77.3 / 1.820,
/// 76.4; bodies with hair and clothes 2.419, 53.6 / - / 2.412, 54.2 / 2.423, 54.1; long-limbed
/// bodies 1.655, 45.7 / - / 1.525, 50.3 / 1.528, 50.4; hands 2.757, 74.5 / - / 2.720, 74.7 /
/// 2.717, 74.9; varied hands 2.967, 72.4 / - / 2.869, 73.3 / 2.922, 73.0. At 1 (against 0) also
/// chibi bodies 1.930 -> 1.871, blocky 2.154 -> 2.086, symmetric 1.154 -> 1.127. The bend at a
/// branch's junction (its first bone against the junction's own) counts too: animals (the
/// step-15000 model) 1.763 -> 1.759, chibi bodies 1.871 -> 1.869, the other sets unchanged.
constexpr double kBendWeight = 1.0;

/// Weight of a bone lying wholly outside the shape in choose_chains, against the candidates'
/// log confidences. Chosen on 120 generated shapes per category of the validation seed
/// (`supple eval`, mirror pass; a point outside when |winding| < 0.5, no margin), CDJ at 0 / 1
/// / 2 / 4: quadruped 2.327 / 2.239 / 2.228 / 2.233 (8: 2.244), body 3.010 / 2.877 / 2.883 /
/// 2.917, hand (the step-11500 model) 3.707 / 3.578 / 3.561 / 3.590.
constexpr double kOutsideWeight = 2.0;

/// A point counts as outside below this |winding number| (1 inside a closed surface, 0 outside)
/// and farther than kOutsideMargin (canonical units) from every surface sample: open surfaces
/// (a partial scan is about 1/2 inside) and coarse ones (a mesh decimated to 3 % of its faces,
/// whose true bones graze out of its thinned limbs) keep their bones. Chosen with the weight
/// at 2 on the validation shapes above (quadruped, body, hand; the hand model of step 15000)
/// and on 40 bodies of run seed 2024 decimated to 3 %, with 20 % holes, and partially scanned
/// (20K points, ball pivoting), CDJ: 0.5, 0: 2.228, 2.883, 3.522; 3.59, 4.95, 6.94. 0.3, 0:
/// 2.229, 2.856, 3.557; 3.47, 4.83, 6.56. 0.3, 0.02: 2.260, 2.847, 3.538; 3.22, 4.88, 6.44.
/// 0.5, 0.03: 2.276, 2.897, 3.588; 3.13, 4.83. No inside test: 2.327, 3.010, -; 3.32, 4.66, 6.51.
constexpr double kOutsideWinding = 0.3;
constexpr double kOutsideMargin = 0.02;

/// How far (pixels) refine_joint may move a chosen joint. Chosen on 120 validation-seed shapes
/// per category (`supple eval`, mirror pass), CDJ without refinement / 0.75 / 1.5 / 3: hands
/// 3.123 / 3.091 / 3.072 / 3.063, bodies with hair and clothes 2.763 / 2.742 / 2.736 / 2.729,
/// chibi bodies 2.235 / 2.203 / 2.194 / 2.214, animals 2.003 / 1.967 / 1.946 / 1.939.
constexpr double kRefineReach = 1.5;

struct JointMapOptions {
  HeatmapFrame frame = HeatmapFrame::spherical;  ///< the maps' (joint_heatmap.h)
  const SurfaceWinding* shape = nullptr;         ///< canonical surface for choose_chains (none: no inside test)
};

/// choose_chains, the root first checked: a root parsed within kSiblingCollision of a joint
/// other than its children (a pelvis onto spine2's blob: in 14 of 120 validation-seed bodies)
/// is chosen again among its candidates (its re-parse outside that joint's blob,
/// parse_joint_outside kMirrorSeparation around it, and its `candidates` as far off) of at
/// least kLoneBlob of its first confidence, by its log confidence plus choose_chains' total
/// given it; with none, it stays. Chosen on 120 validation-seed shapes (`supple eval`, all
/// passes; bodies with hair and clothes / chibi / hands / animals): CDJ without 2.648 / 2.170 /
/// 3.002 / 1.838 (IoU bodies 50.2 %); the re-parse alone 2.642 (50.6 %); chosen this way 2.624
/// / 2.172 / 3.002 / 1.841 (50.9 %); counting spine1 and the hips as collisions too 2.689.
/// `parsed`: one per joint, each its own maps' parse; `priors`, `bends`, `candidates` as choose_chains'.
void choose_root_and_chains(const ImageStack& maps, const CategoryLayout& layout, const std::vector<BoneLength>& priors,
                            const std::vector<double>& bends, const std::vector<std::vector<ParsedJoint>>& candidates,
                            std::vector<ParsedJoint>& parsed, const JointMapOptions& options = {});

/// Joints in canonical Cartesian coordinates with the layout's names and parents, mirror pairs
/// separated (separate_mirror_pairs); confidence =
/// the parsed peak value (clamped to [0, 1]). Order: parse, choose_root_and_chains (with the
/// category's bone_lengths and options.shape), refine_joint on each joint's maps (kRefineReach),
/// separate_mirror_pairs, uncross_mirror_pairs (skeleton/view_combination.h:
/// no limb crosses the body). `trace` (optional) receives per-branch maps (the
/// pixel-wise maximum of the root's and the branch joints' maps), the layout's joint counts and
/// each joint's branch. Throws InvalidArgument unless maps has 3 J channels.
Skeleton skeleton_from_joint_maps(const ImageStack& maps, const CategoryLayout& layout, AssemblyTrace* trace = nullptr,
                                  const JointMapOptions& options = {});

}  // namespace supple
