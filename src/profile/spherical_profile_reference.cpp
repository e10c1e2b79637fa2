#include "profile/spherical_profile_reference.h"

#include <tbb/parallel_for.h>

#include "profile/curve_intersection.h"

namespace supple {

namespace {

/// Distance t >= 0 along the unit ray from the origin to the triangle, or -1 (two-sided test).
double ray_triangle(const Vec3& dir, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, pv = dir.cross(e2);
  const double det = e1.dot(pv);
  if (det == 0) return -1;
  const Vec3 tv = -a;
  const double u = tv.dot(pv) / det;
  if (u < 0 || u > 1) return -1;
  const Vec3 qv = tv.cross(e1);
  const double v = dir.dot(qv) / det;
  if (v < 0 || u + v > 1) return -1;
  return e2.dot(qv) / det;
}

template <class Keep>
float ray_pixel(const Mesh& m, double theta, double phi) {
  const Vec3 dir = to_cartesian({1.0, theta, phi});
  Keep best;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto c = m.corners(f);
    const double t = ray_triangle(dir, c[0], c[1], c[2]);
    if (t >= 0) best.offer(t);
  }
  return best.value();
}

template <class Keep>
float longitude_pixel(const Mesh& m, double rho, double phi) {
  const double cs = std::cos(phi), sn = std::sin(phi);
  Keep best;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto c = m.corners(f);
    double sd[3], rr[3], zz[3];
    for (int k = 0; k < 3; ++k) {
      sd[k] = -sn * c[k].x() + cs * c[k].y();
      rr[k] = cs * c[k].x() + sn * c[k].y();
      zz[k] = c[k].z();
    }
    Vec2 pts[2];
    if (detail::cut_triangle(sd, rr, zz, pts) < 2) continue;
    if (!detail::clip_to_right_half(pts[0], pts[1])) continue;
    const Vec2 e = pts[1] - pts[0];
    double u[2];
    const int n = detail::circle_segment(pts[0], e, rho * rho, u);
    for (int k = 0; k < n; ++k) {
      const Vec2 x = pts[0] + u[k] * e;
      best.offer(x.y(), x.x());
    }
  }
  return best.value();
}

template <class Keep>
float latitude_pixel(const Mesh& m, double theta, double rho) {
  const double h = rho * std::cos(theta), radius = rho * std::sin(theta);
  Keep best;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto c = m.corners(f);
    const double sd[3] = {c[0].z() - h, c[1].z() - h, c[2].z() - h};
    const double xs[3] = {c[0].x(), c[1].x(), c[2].x()}, ys[3] = {c[0].y(), c[1].y(), c[2].y()};
    Vec2 pts[2];
    if (detail::cut_triangle(sd, xs, ys, pts) < 2) continue;
    const Vec2 e = pts[1] - pts[0];
    double u[2];
    const int n = detail::circle_segment(pts[0], e, radius * radius, u);
    for (int k = 0; k < n; ++k) {
      const Vec2 x = pts[0] + u[k] * e;
      best.offer(x.x(), x.y());
    }
  }
  return best.value();
}

}  // namespace

void convert_channel_brute_force(const Mesh& m, ProfileChannel channel, int rows, int cols, float* out,
                                 ProfileVariant variant) {
  detail::with_keepers(variant, [&](auto k) {
    using K = decltype(k);
    tbb::parallel_for(0, rows, [&](int i) {
      for (int j = 0; j < cols; ++j) {
        float& v = out[std::size_t(i) * cols + j];
        switch (channel) {
          case ProfileChannel::ray:
            v = ray_pixel<typename K::ray>(m, pixel_center(j, cols, M_PI), pixel_center(i, rows, 2 * M_PI));
            break;
          case ProfileChannel::longitude:
            v = longitude_pixel<typename K::longitude>(m, pixel_center(i, rows, 1.0), pixel_center(j, cols, 2 * M_PI));
            break;
          case ProfileChannel::latitude:
            v = latitude_pixel<typename K::latitude>(m, pixel_center(i, rows, M_PI), pixel_center(j, cols, 1.0));
            break;
        }
      }
    });
  });
}

}  // namespace supple
