#pragma once
// Random points on a mesh surface, deterministic by seed. Frame: that of the mesh.
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace supple {

/// Total surface area of the mesh (degenerate faces contribute 0).
double surface_area(const Mesh& mesh);

/// `count` points uniformly distributed by area. Throws InvalidArgument if the area is zero.
std::vector<Vec3> sample_uniform(const Mesh& mesh, std::size_t count, std::uint64_t seed);

/// A surface point and the face it lies on.
struct FaceSample {
  Vec3 point;
  std::size_t face = 0;
};

/// The same points as sample_uniform (same seed, same stream), each with its face.
std::vector<FaceSample> sample_uniform_with_faces(const Mesh& mesh, std::size_t count, std::uint64_t seed);

/// `count` points with a Poisson-disk (blue-noise) distribution: dart throwing over a dense
/// uniform candidate set with the largest disk radius that still yields `count` points.
std::vector<Vec3> sample_poisson_disk(const Mesh& mesh, std::size_t count, std::uint64_t seed);

}  // namespace supple
