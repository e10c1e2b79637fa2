#pragma once
// Closest points and distances between points and triangles (any frame, same units as the input).
#include "core/mesh.h"

namespace supple {

/// Parameter t in [0, 1] of the point a + t (b - a) closest to p on the segment ab (0 when a == b).
double closest_segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b);

/// Closest point to p on the segment ab.
inline Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  return a + closest_segment_parameter(p, a, b) * (b - a);
}

/// Closest point to p on the (possibly degenerate) triangle (a, b, c).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Smallest distance from p to any face of the mesh, by brute force over all faces. Throws
/// InvalidArgument on a mesh without faces.
double distance_to_mesh_brute_force(const Vec3& p, const Mesh& mesh);

}  // namespace supple
