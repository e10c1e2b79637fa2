#pragma once
// Exact curve-triangle intersection primitives shared by the scan-conversion and the
// brute-force conversions (internal to the profile module).
#include <cmath>
#include <limits>

#include "core/mesh.h"

namespace supple::detail {

/// Where the plane {signed distance = 0} meets a triangle. sd[k]: signed distance of corner k;
/// (a[k], b[k]): its two in-plane coordinates. Writes the cut points and returns how many:
/// 0 (no contact, or the triangle lies in the plane), 1 (touches at a corner) or 2 (a segment).
inline int cut_triangle(const double sd[3], const double a[3], const double b[3], Vec2 out[2]) {
  int n = 0, zeros = 0;
  for (int k = 0; k < 3; ++k)
    if (sd[k] == 0) ++zeros;
  if (zeros == 3) return 0;
  for (int k = 0; k < 3; ++k)
    if (sd[k] == 0) out[n++] = Vec2(a[k], b[k]);
  for (int k = 0; k < 3 && n < 2; ++k) {
    const int l = (k + 1) % 3;
    if ((sd[k] < 0 && sd[l] > 0) || (sd[k] > 0 && sd[l] < 0)) {
      const double t = sd[k] / (sd[k] - sd[l]);
      out[n++] = Vec2(a[k] + t * (a[l] - a[k]), b[k] + t * (b[l] - b[k]));
    }
  }
  return n;
}

/// Keeps the part of segment pq with x >= 0. Returns false when nothing is left.
inline bool clip_to_right_half(Vec2& p, Vec2& q) {
  if (p.x() < 0 && q.x() < 0) return false;
  if (p.x() < 0 || q.x() < 0) {
    const double t = p.x() / (p.x() - q.x());
    const Vec2 m(0.0, p.y() + t * (q.y() - p.y()));
    (p.x() < 0 ? p : q) = m;
  }
  return true;
}

/// Parameters u in [0, 1] where |p + u e| = r (r2 = r^2). Returns how many (0..2).
inline int circle_segment(const Vec2& p, const Vec2& e, double r2, double u[2]) {
  const double a = e.squaredNorm();
  if (!(a > 0)) return 0;
  const double b = p.dot(e), c = p.squaredNorm() - r2;
  const double disc = b * b - a * c;
  if (disc < 0) return 0;
  const double sq = std::sqrt(disc);
  const double q = -(b + (b >= 0 ? sq : -sq));  // stable: roots q / a and c / q
  double r[2] = {q / a, q != 0 ? c / q : q / a};
  int n = 0;
  for (int k = 0; k < (disc > 0 ? 2 : 1); ++k)
    if (r[k] >= 0 && r[k] <= 1) u[n++] = r[k];
  return n;
}

/// Longitude pixel: keeps the intersection (r, z) nearest theta = pi/2 (smallest |z| at fixed
/// rho); ties toward the smaller theta (larger z), then smaller r, a total order.
struct LongitudeBest {
  double z = std::numeric_limits<double>::infinity(), r = 0;
  void offer(double cz, double cr) {
    const double a = std::abs(cz), b = std::abs(z);
    if (a < b || (a == b && (cz > z || (cz == z && cr < r)))) z = cz, r = cr;
  }
  void merge(const LongitudeBest& o) { offer(o.z, o.r); }
  bool empty() const { return std::isinf(z); }
};

/// Latitude pixel: keeps the intersection (x, y) nearest phi = pi (smallest x at fixed radius);
/// ties toward the smaller phi (larger y), a total order.
struct LatitudeBest {
  double x = std::numeric_limits<double>::infinity(), y = 0;
  void offer(double cx, double cy) {
    if (cx < x || (cx == x && cy > y)) x = cx, y = cy;
  }
  void merge(const LatitudeBest& o) { offer(o.x, o.y); }
  bool empty() const { return std::isinf(x); }
};

/// Final pixel values from the kept intersections.
inline float longitude_value(const LongitudeBest& b) {
  return b.empty() ? 0.f : float(std::atan2(b.r, b.z) / M_PI);
}
inline float latitude_value(const LatitudeBest& b) {
  if (b.empty()) return 0.f;
  double phi = std::atan2(b.y, b.x);
  if (phi < 0) phi += 2 * M_PI;
  if (phi >= 2 * M_PI) phi -= 2 * M_PI;
  return float(phi / (2 * M_PI));
}

}  // namespace supple::detail
