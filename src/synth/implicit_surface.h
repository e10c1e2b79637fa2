#pragma once
// Smooth unions of tapered capsules and ellipsoids, meshed by marching cubes (OpenVDB's
// volumeToMesh). Units: those of the primitives; the mesh is closed and consistently oriented.
#include <vector>

#include "core/mesh.h"

namespace supple {

/// A capsule from a to b whose radius goes linearly from ra to rb, or (when `ellipsoid`) the
/// ellipsoid centred at a with semi-axes radii along the columns of `axes`.
struct ImplicitPrimitive {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double ra = 0.1, rb = 0.1;
  bool ellipsoid = false;
  Mat3 axes = Mat3::Identity();  ///< ellipsoid: columns are the semi-axes (lengths = radii)
};

struct ImplicitSurfaceOptions {
  double voxel = 0.01;        ///< marching-cubes cell size
  double blend = 0.03;        ///< smooth-union radius (same units)
};

/// Signed distance-like field of the smooth union at p (negative inside).
double implicit_field(const std::vector<ImplicitPrimitive>& prims, double blend, const Vec3& p);

/// Triangle mesh of the zero set. Throws InvalidArgument for empty input or bad options.
Mesh mesh_implicit_surface(const std::vector<ImplicitPrimitive>& prims, const ImplicitSurfaceOptions& options);

}  // namespace supple
