#pragma once
// Exact curve-triangle intersection primitives shared by the scan-conversion and the
// brute-force conversions (internal to the profile module).
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/errors.h"
#include "core/mesh.h"
#include "profile/spherical_profile.h"

namespace supple::detail {

/// Where the plane {signed distance = 0} meets a triangle. sd[k]: signed distance of corner k;
/// (a[k], b[k]): its two in-plane coordinates. Writes the cut points and returns how many:
/// 0 (no contact, or the triangle lies in the plane), 1 (touches at a corner) or 2 (a segment).
[[gnu::always_inline]] inline int cut_triangle(const double sd[3], const double a[3], const double b[3], Vec2 out[2]) {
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
[[gnu::always_inline]] inline bool clip_to_right_half(Vec2& p, Vec2& q) {
  if (p.x() < 0 && q.x() < 0) return false;
  if (p.x() < 0 || q.x() < 0) {
    const double t = p.x() / (p.x() - q.x());
    const Vec2 m(0.0, p.y() + t * (q.y() - p.y()));
    (p.x() < 0 ? p : q) = m;
  }
  return true;
}

/// Parameters u in [0, 1] where |p + u e| = r (r2 = r^2). Returns how many (0..2).
[[gnu::always_inline]] inline int circle_segment(const Vec2& p, const Vec2& e, double r2, double u[2]) {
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

// What a pixel keeps of the intersections its curve meets, one type per channel and variant
// (spherical_profile.h, ProfileVariant). Each has offer (one intersection), merge (another
// thread's keeper; order-independent, so any thread count gives the same image), value (the
// pixel's float, 0 when empty) and may_improve(bound): false only when no intersection whose
// channel-specific bound is `bound` can change what is kept (the scan conversion skips it).

/// Margin of the skip tests, canonical units: a bound must be worse than the kept value by
/// more than this (the rounding of the bounds is below 1e-15).
constexpr double kSkipMargin = 1e-12;

/// Ray pixel: the farthest hit t from the origin (the outermost surface; P_r). Bound: the
/// triangle's largest distance from the origin.
struct RayOutermost {
  double t = 0;
  bool may_improve(double tmax) const { return tmax > t; }
  void offer(double ct) {
    if (ct > t) t = ct;
  }
  void merge(const RayOutermost& o) { offer(o.t); }
  float value() const { return float(t); }
};

/// Ray pixel, variant P'_r: the nearest hit t > 0 (the innermost surface). No bound is used.
struct RayInnermost {
  double t = std::numeric_limits<double>::infinity();
  bool may_improve(double) const { return true; }
  void offer(double ct) {
    if (ct > 0 && ct < t) t = ct;
  }
  void merge(const RayInnermost& o) { offer(o.t); }
  float value() const { return std::isinf(t) ? 0.f : float(t); }
};

/// Longitude pixel: keeps the intersection (r, z) nearest theta = pi/2 (smallest |z| at fixed
/// rho); ties toward the smaller theta (larger z), then smaller r, a total order (P_s). Bound:
/// the smallest |z| on the cut segment.
struct LongitudeBest {
  double z = std::numeric_limits<double>::infinity(), r = 0;
  bool may_improve(double zmin) const { return !(zmin > std::abs(z) + kSkipMargin); }
  void offer(double cz, double cr) {
    const double a = std::abs(cz), b = std::abs(z);
    if (a < b || (a == b && (cz > z || (cz == z && cr < r)))) z = cz, r = cr;
  }
  void merge(const LongitudeBest& o) { offer(o.z, o.r); }
  bool empty() const { return std::isinf(z); }
  float value() const { return empty() ? 0.f : float(std::atan2(r, z) / M_PI); }
};

/// A mean of values in [0, 1] summed in fixed point (2^-40), so the sum does not depend on the
/// order of the terms.
struct FixedPointMean {
  static constexpr double kScale = 1099511627776.0;  // 2^40
  std::int64_t sum = 0;
  std::int64_t count = 0;
  void add(double v) { sum += std::int64_t(std::llround(v * kScale)), ++count; }
  void merge(const FixedPointMean& o) { sum += o.sum, count += o.count; }
  float value() const { return count == 0 ? 0.f : float(double(sum) / kScale / double(count)); }
};

/// Longitude pixel, variant P'_s: the mean theta / pi of every intersection on the semicircle.
struct LongitudeMean {
  FixedPointMean mean;
  bool may_improve(double) const { return true; }
  void offer(double cz, double cr) { mean.add(std::atan2(cr, cz) / M_PI); }
  void merge(const LongitudeMean& o) { mean.merge(o.mean); }
  float value() const { return mean.value(); }
};

/// phi / (2 pi) of the point (x, y) in [0, 1).
inline double azimuth_fraction(double x, double y) {
  double phi = std::atan2(y, x);
  if (phi < 0) phi += 2 * M_PI;
  if (phi >= 2 * M_PI) phi -= 2 * M_PI;
  return phi / (2 * M_PI);
}

/// Latitude pixel: keeps the intersection (x, y) nearest phi = pi (smallest x at fixed radius);
/// ties toward the smaller phi (larger y), a total order (P_c). Bound: the smallest x of the
/// triangle or of its cut.
struct LatitudeBest {
  double x = std::numeric_limits<double>::infinity(), y = 0;
  bool may_improve(double xmin) const { return !(xmin > x + kSkipMargin); }
  void offer(double cx, double cy) {
    if (cx < x || (cx == x && cy > y)) x = cx, y = cy;
  }
  void merge(const LatitudeBest& o) { offer(o.x, o.y); }
  bool empty() const { return std::isinf(x); }
  float value() const { return empty() ? 0.f : float(azimuth_fraction(x, y)); }
};

/// Latitude pixel, variant P'_c: the mean phi / (2 pi) of every intersection on the circle.
struct LatitudeMean {
  FixedPointMean mean;
  bool may_improve(double) const { return true; }
  void offer(double cx, double cy) { mean.add(azimuth_fraction(cx, cy)); }
  void merge(const LatitudeMean& o) { mean.merge(o.mean); }
  float value() const { return mean.value(); }
};

/// The keepers of the three channels under one SUPPLE variant.
template <class Ray, class Longitude, class Latitude>
struct Keepers {
  using ray = Ray;
  using longitude = Longitude;
  using latitude = Latitude;
};

/// Calls f(Keepers<...>{}) with the keepers of the variant: the one place a variant's meaning
/// is written, for the scan conversion and the brute force alike.
template <class F>
void with_keepers(ProfileVariant variant, F&& f) {
  switch (variant) {
    case ProfileVariant::innermost_ray: return f(Keepers<RayInnermost, LongitudeBest, LatitudeBest>{});
    case ProfileVariant::mean_longitude: return f(Keepers<RayOutermost, LongitudeMean, LatitudeBest>{});
    case ProfileVariant::mean_latitude: return f(Keepers<RayOutermost, LongitudeBest, LatitudeMean>{});
    case ProfileVariant::standard: break;
    case ProfileVariant::cartesian: throw InvalidArgument("the cartesian variant has no SUPPLE channels");
  }
  f(Keepers<RayOutermost, LongitudeBest, LatitudeBest>{});
}

}  // namespace supple::detail
