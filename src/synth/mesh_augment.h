#pragma once
// Surface augmentations of generated shapes (paper Fig. 7 f-i), each an option with a strength.
// They never move the skeleton except by the rigid transform, which moves both.
#include <cstdint>
#include <string>

#include "core/mesh.h"
#include "core/skeleton.h"

namespace supple {

struct AugmentOptions {
  int subdivide = 0;             ///< Loop subdivision steps (faces x 4 each)
  double decimate = 0;           ///< vertex-clustering cell size as a fraction of the bounding-box diagonal (0: off)
  double normal_offset = 0;      ///< largest random offset along vertex normals, fraction of the diagonal
  double delete_vertices = 0;    ///< fraction of vertices removed with their faces
  double holes = 0;              ///< fraction of the faces removed, in connected patches
  int extra_components = 0;      ///< small disconnected blobs added near the surface
  bool partial_scan = false;     ///< keep only what a depth camera from a random direction sees
  bool rigid = false;            ///< random rotation, translation and scale (mesh and skeleton)
};

/// Parses "subdivide=1,holes=0.1,partial_scan,..." (names as in AugmentOptions; flags without a
/// value are switched on). Throws InvalidArgument naming the bad entry.
AugmentOptions parse_augment_options(const std::string& text);

/// Applies the augmentations in a fixed order (subdivide, decimate, offsets, deletions, holes,
/// extra components, partial scan, rigid), deterministic by seed.
void augment_shape(Mesh& mesh, Skeleton& skeleton, const AugmentOptions& options, std::uint64_t seed);

// === The single steps (also used on their own)

/// One step of Loop subdivision (smooth on closed manifold parts; boundary edges use the
/// boundary rule; non-manifold edges are split at their midpoint).
Mesh loop_subdivide(const Mesh& mesh);

/// Vertex-clustering decimation on a grid of the given cell size; degenerate faces dropped.
Mesh decimate_by_clustering(const Mesh& mesh, double cell);

/// Area-weighted vertex normals (zero for isolated vertices).
std::vector<Vec3> vertex_normals(const Mesh& mesh);

}  // namespace supple
