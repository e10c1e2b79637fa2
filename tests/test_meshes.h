#pragma once
// Meshes built in code for the tests.
#include "core/mesh.h"
#include "core/random.h"
#include "geometry/primitive_shapes.h"

namespace supple::test {

/// `count` random triangles with corners uniform in the ball of radius `radius`: large ones
/// cross the phi seam and surround the z axis. Adds triangles with a corner exactly on the z axis
/// (touching the poles) and one lying around the axis.
inline Mesh random_triangle_soup(int count, std::uint64_t seed, double radius = 0.9) {
  Random rng(seed);
  Mesh m;
  auto in_ball = [&] {
    for (;;) {
      Vec3 p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      if (p.norm() <= 1) return Vec3(radius * p);
    }
  };
  for (int t = 0; t < count; ++t) {
    const int o = int(m.vertices.size());
    for (int k = 0; k < 3; ++k) m.vertices.push_back(in_ball());
    m.faces.push_back({o, o + 1, o + 2});
  }
  const int o = int(m.vertices.size());
  m.vertices.push_back(Vec3(0, 0, 0.7));  // on the axis, north
  m.vertices.push_back(Vec3(0.3, 0.1, 0.5));
  m.vertices.push_back(Vec3(-0.2, 0.25, 0.6));
  m.vertices.push_back(Vec3(0, 0, -0.6));  // on the axis, south
  m.vertices.push_back(Vec3(0.2, -0.3, -0.4));
  m.vertices.push_back(Vec3(0.3, 0.2, 0.3));   // with the next two: surrounds the axis
  m.vertices.push_back(Vec3(-0.35, 0.1, 0.35));
  m.vertices.push_back(Vec3(0.05, -0.4, 0.25));
  m.faces.push_back({o, o + 1, o + 2});
  m.faces.push_back({o + 3, o + 4, o + 1});
  m.faces.push_back({o + 5, o + 6, o + 7});
  return m;
}

/// A blob with distinct principal variances and non-zero third moments along every axis (a
/// canonical frame with no ties in its axes or their signs).
inline Mesh skewed_blob() {
  Mesh m = make_uv_sphere(24, 48, 1.0, 0.1);
  for (Vec3& v : m.vertices) {
    v = Vec3(2.0 * v.x(), 1.0 * v.y(), 0.5 * v.z());
    if (v.x() > 0) v.x() *= 1.4;   // skew along x
    if (v.y() > 0) v.y() *= 1.25;  // skew along y
    if (v.z() > 0) v.z() *= 1.3;   // skew along z
  }
  return m;
}

}  // namespace supple::test
