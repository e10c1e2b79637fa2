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

/// Per joint in layout order, the typical distance (canonical units) between it and its mirror
/// image where the two share their parent (a body's hips and collars, an animal's upper legs and
/// ears; measured with bone_lengths by the same script on the same shapes); {0, 0} elsewhere.
std::vector<BoneLength> pair_separations(Category category);

/// Per joint in layout order, the least cosine between its bone and its parent's bone over 100
/// training-seed shapes (measured by the same script; quadrupeds of the current training mix,
/// `--varied-share 0.4 --tail-carriage-share 0.3` added): 1 for a chain that never bends there,
/// -1 where any bend occurs or the parent is the root (no parent bone).
std::vector<double> bend_limits(Category category);

/// Where a bent joint's label lies from the centre of its limb's cross-section: toward the outside
/// of the bend by `base + per_radian * bend` (canonical units; bend = the angle between its bone
/// and its child's, radians). Skinned rigs place an elbow toward its point, not mid-arm.
struct BendLead {
  double base = 0;
  double per_radian = 0;
  double at(double bend) const { return base + per_radian * bend; }
};

/// Per joint in layout order, its bend lead: a least-squares line over the 100 training-seed
/// shapes of bone_lengths (quadrupeds: those of bend_limits), measured by scripts/bend_leads.py
/// with the centring of centre_joints_in_limbs (skeleton/limb_centring.h), a left joint pooled
/// with its right image; {0, 0} for the joints that are not centred or have no child. On the
/// bodies: elbows 0.0115 + 0.0021 bend (residual spread 0.0044; the bend explains 4 % of the
/// variance), knees 0.0055 + 0.0038 bend (0.0061; 16 %).
std::vector<BendLead> bend_leads(Category category);

/// The least spread a z-score divides by (canonical units), so a prior of no spread stays finite.
inline constexpr double kBoneSpreadFloor = 1e-3;

/// How many spreads a bone of `length` (canonical units) lies from its prior's median.
inline double bone_z(const BoneLength& prior, double length) {
  return (length - prior.median) / (prior.spread > kBoneSpreadFloor ? prior.spread : kBoneSpreadFloor);
}

}  // namespace supple
