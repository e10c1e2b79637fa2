#pragma once
// Inside or outside a surface that need not be closed or consistently built (triangle soups,
// scans with holes): the generalized winding number (Jacobson et al. 2013) approximated by
// area-weighted oriented surface samples (dipoles, as in Barill et al. 2018's far field).
// Frame and units: those of the mesh.
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace supple {

struct WindingOptions {
  std::size_t samples = 4096;  ///< surface samples (dipoles), area-uniform
  std::uint64_t seed = 0x77696e64;
};

class SurfaceWinding {
 public:
  /// Samples the mesh; throws InvalidArgument for a mesh with zero or non-finite area.
  explicit SurfaceWinding(const Mesh& mesh, const WindingOptions& options = {});

  /// Winding number at p: about 1 inside a closed outward-facing surface, 0 outside, -1 inside
  /// an inward-facing one; in between near holes. Within half a sample spacing of a sample the
  /// kernel is flattened (no blow-up on the surface).
  double operator()(const Vec3& p) const { return query(p).winding; }

  struct Query {
    double winding = 0;
    double nearest = 0;  ///< distance from p to the nearest sample (about its distance to the surface)
  };
  /// The winding number and the nearest sample's distance in one pass.
  Query query(const Vec3& p) const;

 private:
  std::vector<float> x_, y_, z_;     // sample positions
  std::vector<float> nx_, ny_, nz_;  // unit normal times the sample's share of the area / (4 pi)
  float min_r2_ = 0;                 // squared flattening radius
};

}  // namespace supple
