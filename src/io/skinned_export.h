#pragma once
// Rigged-asset exports of a mesh with its skeleton and skin weights (input coordinates, the
// mesh's own units):
//   GLB  (glTF 2.0 binary): the mesh as one skinned primitive (POSITION, JOINTS_0, WEIGHTS_0),
//        one node per joint named as the joint, local translations, inverse bind matrices;
//   BVH: the joint hierarchy with offsets and one rest frame (all rotations zero);
//   RigNet text: `joints`, `root`, `hier` lines and, with weights, one `skin` line per vertex.
#include <string>

#include "core/mesh.h"
#include "core/skeleton.h"
#include "skinning/skin_weights.h"

namespace supple {

/// GLB file bytes. Throws InvalidArgument when the weights do not match the mesh, the skeleton
/// is empty or not one tree, or names repeat. Joints may come in any order.
std::string encode_skinned_glb(const Mesh& mesh, const Skeleton& skeleton, const SkinWeights& weights);

/// BVH file bytes: root with 6 channels, other joints with 3 (Z, X, Y rotations); each leaf
/// ends in an End Site a quarter of its parent bone further along. Same checks as the GLB.
std::string encode_bvh(const Skeleton& skeleton);

/// RigNet rig text; `weights` may be null (no `skin` lines).
std::string encode_rignet_rig(const Skeleton& skeleton, const SkinWeights* weights = nullptr);

}  // namespace supple
