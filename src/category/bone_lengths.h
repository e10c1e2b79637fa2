#pragma once
// Bone-length priors: per joint of a category layout, the typical distance to its parent in
// canonical units (1 = the shape's bounding radius), as the training generator draws them.
// Measured by scripts/bone_lengths.py on 100 shapes of the training seed
// (`supple generate --category body --count 100 --seed 1 --chibi-share 0.25 --hair-share 0.3
// --clothed-share 0.3`; quadrupeds `--bushy-tail-share 0.3 --stocky-share 0.3`; hands with
// the defaults), a left joint pooled with its right image.
#include <vector>

#include "category/category_layout.h"

namespace supple {

struct BoneLength {
  double median = 0;  ///< canonical units
  double spread = 0;  ///< standard deviation, canonical units
};

/// One per joint in layout order (the root's is {0, 0}).
std::vector<BoneLength> bone_lengths(Category category);

}  // namespace supple
