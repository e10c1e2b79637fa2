#pragma once
// Closed triangle meshes built in code, for tests, benchmarks and as generator parts, and two
// mesh utilities (appending, compaction).
#include "core/mesh.h"

namespace supple {

/// Icosahedron subdivided `level` times and projected to the sphere: 10 * 4^level + 2 vertices.
Mesh make_icosphere(int level, const Vec3& center = Vec3::Zero(), double radius = 1.0);

/// Latitude-longitude sphere with `rings` latitude bands and `segments` longitudes:
/// (rings - 1) * segments + 2 vertices. `bump` (>= 0) modulates the radius by
/// 1 + bump * sin(5 theta) * cos(7 phi) for a non-trivial shape.
Mesh make_uv_sphere(int rings, int segments, double radius = 1.0, double bump = 0.0);

struct CylinderOptions {
  Vec3 base = Vec3(0, 0, -0.5);  ///< centre of the first cap
  Vec3 axis = Vec3(0, 0, 1);     ///< from the first cap's centre to the second's (length = height)
  double radius = 0.25;
  int segments = 64;             ///< around the axis
  int stacks = 16;               ///< along the axis
  bool capped = true;
};
/// A (capped) cylinder; with caps it is closed and consistently oriented.
Mesh make_cylinder(const CylinderOptions& options);

/// Appends b's vertices and faces to a.
void append_mesh(Mesh& a, const Mesh& b);

/// The given faces and only the vertices they use, renumbered in order of first use.
Mesh compact_mesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces);

}  // namespace supple
