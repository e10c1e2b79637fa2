#include "geometry/triangle_distance.h"

#include <limits>

#include "core/errors.h"

namespace supple {

// Ericson, Real-Time Collision Detection, 5.1.5: Voronoi regions of the triangle.
double closest_segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  return len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double den = d1 - d3;
    return den > 0 ? Vec3(a + (d1 / den) * ab) : a;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double den = d2 - d6;
    return den > 0 ? Vec3(a + (d2 / den) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0 ? Vec3(b + ((d4 - d3) / den) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // degenerate triangle: closest of its three edges
    Vec3 best = a;
    double bd = (p - a).squaredNorm();
    const Vec3 e[3][2] = {{a, b}, {b, c}, {c, a}};
    for (const auto& s : e) {
      const Vec3 q = closest_point_on_segment(p, s[0], s[1]);
      if ((p - q).squaredNorm() < bd) bd = (p - q).squaredNorm(), best = q;
    }
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  return a + ab * v + ac * w;
}

double distance_to_mesh_brute_force(const Vec3& p, const Mesh& mesh) {
  SUPPLE_CHECK(!mesh.faces.empty(), "distance_to_mesh_brute_force: mesh has no faces");
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto c = mesh.corners(f);
    best = std::min(best, (p - closest_point_on_triangle(p, c[0], c[1], c[2])).squaredNorm());
  }
  return std::sqrt(best);
}

}  // namespace supple
