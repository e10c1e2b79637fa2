#pragma once
// Geometric predicates for the tests (brute force).
#include <cmath>

#include <Eigen/Geometry>

#include "core/mesh.h"
#include "core/random.h"
#include "geometry/triangle_distance.h"

namespace supple::test {

/// Inside test by ray parity along three skew directions (majority vote), for closed or
/// nearly closed meshes.
inline bool inside_by_ray_parity(const Mesh& m, const Vec3& p) {
  const Vec3 dirs[3] = {Vec3(0.5773, 0.5774, 0.5775).normalized(), Vec3(-0.3, 0.81, 0.5).normalized(),
                        Vec3(0.7, -0.2, -0.68).normalized()};
  int votes = 0;
  for (const Vec3& d : dirs) {
    int hits = 0;
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const auto c = m.corners(f);
      const Vec3 e1 = c[1] - c[0], e2 = c[2] - c[0], pv = d.cross(e2);
      const double det = e1.dot(pv);
      if (std::abs(det) < 1e-15) continue;
      const Vec3 tv = p - c[0];
      const double u = tv.dot(pv) / det;
      if (u < 0 || u > 1) continue;
      const Vec3 qv = tv.cross(e1);
      const double v = d.dot(qv) / det;
      if (v < 0 || u + v > 1) continue;
      if (e2.dot(qv) / det > 0) ++hits;
    }
    votes += hits % 2;
  }
  return votes >= 2;
}

/// A uniformly random rotation (a normalised quaternion of four normal draws).
inline Mat3 random_rotation(Random& rng) {
  const Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  return q.normalized().toRotationMatrix();
}

inline double distance_to_mesh(const Mesh& m, const Vec3& p) { return distance_to_mesh_brute_force(p, m); }

}  // namespace supple::test
