#pragma once
// Skeleton accuracy metrics (DESIGN 10, paper 5.3). Positions are in the canonical unit ball of
// the input mesh (map both skeletons with the same CanonicalFrame first); distances in those
// units. Plain data in, numbers out.
#include <vector>

#include "core/mesh.h"
#include "core/skeleton.h"

namespace supple {

/// Symmetric Chamfer distance between joint sets, mean of both directions, x 100.
/// Weights (empty: all 1) make it CDJ-d: each direction is a weighted mean.
double chamfer_joint_distance(const std::vector<Vec3>& predicted, const std::vector<Vec3>& truth,
                              const std::vector<double>& predicted_weights = {},
                              const std::vector<double>& truth_weights = {});

/// CDJ-d weights of a skeleton split into branches: the j-th joint of a branch of J_b joints
/// weighs j / J_b (j from 1), a junction 1 / J_b, the root 1 / max J_b. `branches` lists each
/// branch's joint indices proximal to distal; joints in no branch other than the root weigh 1.
std::vector<double> cdj_distal_weights(int num_joints, int root, const std::vector<std::vector<int>>& branches);

/// CDJ-d weights of any tree: it is cut into chains from each branching joint (or the root) to
/// the next branching joint or leaf; a chain's k-th joint of n weighs k / n, the root 1 / (the
/// longest chain). For the category layouts this matches their branch split.
std::vector<double> tree_distal_weights(const Skeleton& skeleton);

/// The joints with weighted = true, parents re-linked to the nearest weighted ancestor.
Skeleton weighted_joints(const Skeleton& skeleton);

/// Minimum-cost perfect matching of the smaller set into the larger one (Hungarian algorithm,
/// O(n^3)); returns for each row the matched column, or -1. cost is rows x cols, row-major.
std::vector<int> hungarian_assignment(const std::vector<double>& cost, int rows, int cols);

/// IoU of joint sets: Hungarian matching by distance; a matched pair intersects when closer than
/// the true joint's threshold (its distance to the surface); IoU = |I| / (|P| + |G| - |I|).
double joint_iou(const std::vector<Vec3>& predicted, const std::vector<Vec3>& truth,
                 const std::vector<double>& truth_thresholds);

/// Zhang-Shasha tree edit distance with unit insert and delete costs and free relabelling
/// (joints carry no comparable labels). Children are ordered by decreasing subtree size, then
/// by joint index, so the distance does not depend on how joints are numbered within a level.
int tree_edit_distance(const Skeleton& a, const Skeleton& b);

}  // namespace supple
