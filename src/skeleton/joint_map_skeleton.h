#pragma once
// Skeleton inference in one pass (the paper's P_rsc-e2e variant): a network gives one heatmap
// per joint of the category layout, in layout order; each is parsed (Eqn. 8) and the layout
// supplies names and parents. Canonical frame, [3 J, Hb, Wb] maps.
#include "category/category_layout.h"
#include "core/image_stack.h"
#include "core/skeleton.h"
#include "skeleton/skeleton_assembly.h"

namespace supple {

/// Joints in canonical Cartesian coordinates with the layout's names and parents; confidence =
/// the parsed peak value (clamped to [0, 1]). `trace` (optional) receives per-branch maps (the
/// pixel-wise maximum of the root's and the branch joints' maps), the layout's joint counts and
/// each joint's branch. Throws InvalidArgument unless maps has 3 J channels.
Skeleton skeleton_from_joint_maps(const ImageStack& maps, const CategoryLayout& layout, AssemblyTrace* trace = nullptr);

}  // namespace supple
