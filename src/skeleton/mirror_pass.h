#pragma once
// Test-time mirroring: a second estimate from the shape's mirror image (canonical frame:
// CanonicalFrame::mirror_reflection, the same frame the mirrored input would get), brought back
// and averaged with the first. Left and right are the networks' guess (training compares each
// shape with its mirrored labelling too), so each left/right pair is matched before averaging.
#include "core/skeleton.h"

namespace supple {

/// Estimates of a joint farther apart than this (canonical units) disagree: the one that scores
/// higher is kept instead of their average.
constexpr double kMirrorPassAgreement = 0.05;

/// Where the passes disagree, each estimate of a joint scores its log confidence minus this
/// times the squared z-scores of the bones it makes in its own pass (to its parent and its
/// children) against the category's priors (category/bone_lengths.h): a knee parsed onto its
/// ankle loses to the other pass's knee even when more confident. Chosen on 120 validation-seed
/// shapes per category (`supple eval`, all passes), CDJ at 0 / 0.02 / 0.04 / 0.1: quadruped
/// 2.19 / 2.15 / 2.14 / 2.17, body 2.78 / 2.77 / 2.78 / 2.83, hand 3.74 / 3.70 / 3.68 / 3.72
/// (the weight of choose_chains, skeleton/joint_map_skeleton.h).
constexpr double kMirrorPassBoneWeight = 0.04;

/// The joint-wise average of `first` and `second` (the mirror pass, its joints already mapped
/// back into the first's frame), confidences averaged; where they disagree, the higher scoring
/// estimate (`bone_weight`, kMirrorPassBoneWeight by default; by confidence alone when 0, for a
/// skeleton without a known category or for names outside its layout). For each left/right
/// pair (mirrored_name) the second's two joints are taken in the order nearer the first's.
/// `first` unchanged when the two differ in joint count or names (a branch assembly may give
/// other chain lengths).
Skeleton average_with_mirror_pass(const Skeleton& first, const Skeleton& second,
                                  double bone_weight = kMirrorPassBoneWeight);

/// Parents first, every left/right pair (mirrored_name) with distinct parents whose joints lie
/// nearer the other's parent (crossed_matching_is_shorter) swaps positions and confidences, so
/// no two mirror chains cross (a left knee on the right foot's chain). Joint-wise averaging and
/// each joint keeping its more confident estimate can mix the two passes' chains; the networks'
/// maps can too. Names without a mirrored partner are left alone.
void uncross_mirror_pairs(Skeleton& skeleton);

}  // namespace supple
