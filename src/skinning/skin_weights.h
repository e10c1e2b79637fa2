#pragma once
// Automatic skin weights by geodesic voxel binding: the mesh is voxelized (surface voxels plus
// everything a flood fill from outside cannot reach), each joint's bone is seeded into the
// solid, and distances from it are propagated through the solid (26-neighbour Dijkstra), so a
// vertex on the torso is far from the arm resting against it. Robust to holes (the fill leaks
// in and the shell alone carries the distances), several components and non-manifold edges;
// vertices the solid does not connect to any bone fall back to Euclidean bone distance.
// Joint j's bone runs from j to each of its children; a leaf's from j along its parent's
// direction for half the parent bone. Joints marked `weighted = false` (helpers, IK targets) get
// no influence. Positions in any one frame (mesh and skeleton alike).
#include <array>
#include <vector>

#include "core/mesh.h"
#include "core/skeleton.h"

namespace supple {

struct SkinOptions {
  int resolution = 96;       ///< voxels along the longest side of the mesh's bounding box
  int max_influences = 4;    ///< per vertex, at most 4
  double falloff = 4;        ///< weight ∝ (d + voxel)^-falloff of the geodesic distance d
};

/// Per vertex: up to 4 joint indices with weights >= 0 summing to 1 (unused slots: joint 0, weight 0),
/// the largest first.
struct SkinWeights {
  std::vector<std::array<int, 4>> joints;
  std::vector<std::array<float, 4>> weights;
};

/// Throws InvalidArgument for an empty skeleton or bad options.
SkinWeights compute_skin_weights(const Mesh& mesh, const Skeleton& skeleton, const SkinOptions& options = {});

}  // namespace supple
