#pragma once
// Test-time mirroring: a second estimate from the shape's mirror image (canonical frame:
// CanonicalFrame::mirror_reflection, the same frame the mirrored input would get), brought back
// and averaged with the first. Left and right are the networks' guess (training compares each
// shape with its mirrored labelling too), so each left/right pair is matched before averaging.
#include "core/skeleton.h"

namespace supple {

/// Estimates of a joint farther apart than this (canonical units) disagree: the more confident
/// is kept instead of their average.
constexpr double kMirrorPassAgreement = 0.05;

/// The joint-wise average of `first` and `second` (the mirror pass, its joints already mapped
/// back into the first's frame), confidences averaged. For each left/right pair (mirrored_name)
/// the second's two joints are taken in the order nearer the first's. `first` unchanged when
/// the two differ in joint count or names (a branch assembly may give other chain lengths).
Skeleton average_with_mirror_pass(const Skeleton& first, const Skeleton& second);

/// Parents first, every left/right pair (mirrored_name) with distinct parents whose joints lie
/// nearer the other's parent (crossed_matching_is_shorter) swaps positions and confidences, so
/// no two mirror chains cross (a left knee on the right foot's chain). Joint-wise averaging and
/// each joint keeping its more confident estimate can mix the two passes' chains; the networks'
/// maps can too. Names without a mirrored partner are left alone.
void uncross_mirror_pairs(Skeleton& skeleton);

}  // namespace supple
