#pragma once
// Left/right structure of a skeleton, by joint name (category/category_layout.h,
// mirrored_name): which joint mirrors which, and where the paired limbs begin.
#include <utility>
#include <vector>

#include "core/skeleton.h"

namespace supple {

struct LimbPairs {
  /// Per joint: the index of the joint named as its mirror image; -1 for a midline joint (a
  /// name that is its own mirror image) and for a sided joint whose partner is missing.
  std::vector<int> partner;
  /// Per joint: its name is its own mirror image.
  std::vector<char> midline;
  /// The limb pairs (left first joint, right first joint): a joint named left and its partner,
  /// both children of one midline joint; in index order of the left joint.
  std::vector<std::pair<int, int>> roots;
};

LimbPairs find_limb_pairs(const Skeleton& skeleton);

}  // namespace supple
