#pragma once
// Test-time views: estimates from the shape's mirror image (canonical frame:
// CanonicalFrame::mirror_reflection, the same frame the mirrored input would get) and from it
// turned about its long axis, brought back and combined joint by joint. Left and right are the
// networks' guess (training compares each shape with its mirrored labelling too), so each
// left/right pair is matched to the first estimate's before combining.
#include <vector>

#include "core/skeleton.h"

namespace supple {

/// Estimates of a joint closer than this (canonical units) agree. With the seven estimates of
/// extraction (turns +-16, skeleton/extract_pipeline.h) on 120 validation-seed shapes per
/// category (`supple eval`, CDJ), 0.035 / 0.05 / 0.07: bodies 2.175 / 2.146 / 2.157, hands
/// 2.422 / 2.404 / 2.384, animals 1.664 / 1.650 / 1.662. The agreeing estimates weighted by
/// their confidences: 2.140, 2.396, 1.647 (within 0.01; the plain mean kept).
constexpr double kViewAgreement = 0.05;

/// Where estimates of a joint tie in agreement, each scores its log confidence minus this times
/// the squared z-scores of the bones it makes in its own estimate (to its parent and its
/// children) against the category's priors (category/bone_lengths.h): a knee parsed onto its
/// ankle loses to the other pass's knee even when more confident. Chosen on 120 validation-seed
/// shapes per category (`supple eval`, all passes), CDJ at 0 / 0.02 / 0.04 / 0.1: quadruped
/// 2.19 / 2.15 / 2.14 / 2.17, body 2.78 / 2.77 / 2.78 / 2.83, hand 3.74 / 3.70 / 3.68 / 3.72
/// (the weight of choose_chains, skeleton/joint_map_skeleton.h).
constexpr double kViewBoneWeight = 0.04;

/// An estimate whose median joint lies farther than this (canonical units) from the first
/// estimate's reads the shape otherwise (head for tail, or one limb for another) and takes no
/// part. Without it a majority of views could outvote the view the turn test chose, joint by
/// joint; on 120 validation-seed shapes per category (`supple eval`, turns +-16) it leaves CDJ
/// as it was at 0.2 (bodies 2.146, hands 2.403, animals 1.650) and costs at 0.1 (2.170, 2.425,
/// 1.650) and 0.05 (2.250, 2.528, 1.649).
constexpr double kViewReading = 0.2;

struct ViewCombineOptions {
  double bone_weight = kViewBoneWeight;
  double agreement = kViewAgreement;
  double reading = kViewReading;
  /// A hand's fingers keep apart (combine_view_estimates). On 120 validation-seed hands (`supple
  /// eval`, all passes), CDJ / IoU without 2.391 / 78.47 %, with 2.385 / 79.43 %; varied hands
  /// (`--varied-share 1`) 2.664 / 76.50 % -> 2.629 / 77.52 %; the 2 real hands unchanged (5.08).
  /// Before it, 11 of 60 of those hands had two fingertips merged onto one finger (under 0.1 palm
  /// lengths apart, over 0.2 in truth), none with a single estimate (`--single-pass`). The
  /// metacarpal bases held kLikeBaseSeparation apart as well gave 2.41 / 79.53 %: they are left
  /// alone (the metacarpal row lays them afterwards, skeleton/metacarpal_row.h).
  bool keep_like_apart = true;
};

/// Per joint, the estimate with the most estimates in agreement (itself included; ties: the
/// higher score, log confidence minus `bone_weight` times its bones' misfit; by confidence alone
/// when 0, for a skeleton without a known category or for names outside its layout), averaged
/// with them, confidences too. For two estimates: their average where they agree, the higher
/// scoring one where not. Estimates are skeletons in one frame (the views' already mapped back);
/// the first names the joints, and of each other estimate's left/right pairs (mirrored_name)
/// the two joints are taken in the order nearer the first's. With `keep_like_apart`, in the
/// layout's alike branches without mirror pairs (a hand's fingers; skeleton/joint_map_skeleton.h
/// choose_chains keeps each estimate's fingers apart, but joint by joint the views can still put
/// two fingers' joints on one finger) the joints past their branch's first are placed most
/// supported first, and one whose best estimate lies within kLikeSeparation of another finger's
/// joint already placed takes its best estimate that does not (none: its best).
/// Estimates with other joints than
/// the first (a branch assembly may give other chain lengths), or farther off than `reading`,
/// take no part. Empty: empty.
Skeleton combine_view_estimates(const std::vector<Skeleton>& estimates, const ViewCombineOptions& options = {});

/// Parents first, every left/right pair (mirrored_name) with distinct parents whose joints lie
/// nearer the other's parent (crossed_matching_is_shorter) swaps positions and confidences, so
/// no two mirror chains cross (a left knee on the right foot's chain). Joint-wise averaging and
/// each joint keeping its more confident estimate can mix the two passes' chains; the networks'
/// maps can too. Names without a mirrored partner are left alone.
void uncross_mirror_pairs(Skeleton& skeleton);

}  // namespace supple
