#include "profile/spherical_profile.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>
#include <cmath>

#include "core/errors.h"
#include "geometry/triangle_distance.h"
#include "profile/cartesian_profile.h"
#include "profile/curve_intersection.h"
#include "profile/spherical_profile_reference.h"

namespace supple {

namespace {


constexpr double kPi = M_PI;
constexpr double kTwoPi = 2 * M_PI;
// Culling margin in radians; larger than the error of the approximations below (< 1e-4).
constexpr double kPad = 2e-3;
constexpr std::size_t kGrain = 2048;  // triangles per task

/// atan2 to within 1e-5 rad, for culling only.
[[gnu::always_inline]] inline double approx_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = std::max(ax, ay);
  if (mx == 0) return 0;
  const double a = std::min(ax, ay) / mx, s = a * a;
  double r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}

/// The rows of a latitude image whose circles' heights rho cos(theta_i) can fall in a range
/// [zlo, zhi] rho, by table: heights in [-1, 1] are cut into bins, and each bin stores the
/// first row below its upper edge and the last row at or above its lower edge, so a lookup
/// gives a superset of the rows (exact rows to within one bin, 2 / kBins in cos theta).
class LatitudeRows {
 public:
  explicit LatitudeRows(const std::vector<double>& cos_theta) : first_(kBins), last_(kBins) {
    for (int b = 0; b < kBins; ++b) {
      const double lo = -1 + 2.0 * b / kBins - 1e-9, hi = -1 + 2.0 * (b + 1) / kBins + 1e-9;
      // cos theta decreases with the row: rows at or above a height are a prefix
      const auto above = [&](double h) {
        return int(std::partition_point(cos_theta.begin(), cos_theta.end(), [h](double c) { return c >= h; }) -
                   cos_theta.begin());
      };
      first_[b] = above(hi);
      last_[b] = above(lo) - 1;
    }
  }
  /// Rows [i0, i1] (empty when i0 > i1) for heights zlo <= zhi, both over rho.
  void range(double zlo, double zhi, int& i0, int& i1) const {
    i0 = first_[bin(zhi)];
    i1 = last_[bin(zlo)];
  }

 private:
  static constexpr int kBins = 4096;
  static int bin(double z) { return std::clamp(int((z + 1) * (kBins / 2)), 0, kBins - 1); }
  std::vector<int> first_, last_;
};

/// Indices i of pixel centres (i + 0.5) / per_unit inside [lo, hi] (lo, hi in coordinate units).
inline void centre_range(double lo, double hi, double per_unit, int& i0, int& i1) {
  i0 = int(std::ceil(lo * per_unit - 0.5));
  i1 = int(std::floor(hi * per_unit - 0.5));
}

/// Azimuths whose half-planes can cut the triangle, from its corners' azimuths.
struct AzimuthRange {
  bool full = true;
  double lo = 0, hi = kTwoPi;
};

inline AzimuthRange azimuth_range(double p0, double p1, double p2, bool on_axis) {
  AzimuthRange r;
  if (on_axis) return r;
  // sorted by a three-element network (std::sort's call costs more than the comparisons)
  double a[3] = {std::min(p0, p1), std::max(p0, p1), p2};
  if (a[2] < a[1]) std::swap(a[1], a[2]);
  if (a[1] < a[0]) std::swap(a[0], a[1]);
  const double gaps[3] = {a[1] - a[0], a[2] - a[1], a[0] + kTwoPi - a[2]};
  const int g = int(std::max_element(gaps, gaps + 3) - gaps);
  // Every gap below pi: the triangle's projection surrounds the z axis; all half-planes cut it.
  if (gaps[g] < kPi + kPad) return r;
  r.full = false;
  if (g == 2) r.lo = a[0], r.hi = a[2];
  else if (g == 0) r.lo = a[1], r.hi = a[0] + kTwoPi;
  else r.lo = a[2], r.hi = a[1] + kTwoPi;
  r.lo -= kPad;
  r.hi += kPad;
  return r;
}

/// The azimuth samples k of n (centres at (k + 0.5) 2 pi / n) in a range, as indices i0..i1
/// taken modulo n: the range starts within a pad below 0 and spans less than a turn, so one
/// wrap at most and no division per sample.
class AzimuthSamples {
 public:
  AzimuthSamples(const AzimuthRange& range, int n) : n_(n) {
    if (range.full) {
      i1_ = n - 1;
      return;
    }
    centre_range(range.lo, range.hi, n / kTwoPi, i0_, i1_);
    if (i1_ - i0_ + 1 >= n) i0_ = 0, i1_ = n - 1;
  }
  bool empty() const { return i1_ < i0_; }
  /// Calls f(k) for every sample.
  template <class F>
  void for_each(F&& f) const {
    for (int i = i0_; i <= i1_; ++i) f(i < 0 ? i + n_ : i >= n_ ? i - n_ : i);
  }

 private:
  int n_, i0_ = 0, i1_ = -1;
};

struct AzimuthTables {
  std::vector<double> c, s;
  explicit AzimuthTables(int n) : c(n), s(n) {
    for (int k = 0; k < n; ++k) {
      const double phi = pixel_center(k, n, kTwoPi);
      c[k] = std::cos(phi);
      s[k] = std::sin(phi);
    }
  }
};

/// Per-vertex azimuths for culling; vertices on (or extremely near) the z axis are flagged.
struct VertexAzimuths {
  std::vector<double> phi;
  std::vector<char> on_axis;
  explicit VertexAzimuths(const Mesh& m) : phi(m.num_vertices()), on_axis(m.num_vertices()) {
    for (std::size_t v = 0; v < m.num_vertices(); ++v) {
      const Vec3& p = m.vertices[v];
      double a = approx_atan2(p.y(), p.x());
      if (a < 0) a += kTwoPi;
      phi[v] = a;
      on_axis[v] = p.x() * p.x() + p.y() * p.y() < 1e-18;
    }
  }
  AzimuthRange of(const Triangle& t) const {
    return azimuth_range(phi[t[0]], phi[t[1]], phi[t[2]], on_axis[t[0]] || on_axis[t[1]] || on_axis[t[2]]);
  }
};

/// The part of triangle `c` in the half-plane of azimuth (cos, sin): a segment in (r, z), r >= 0.
[[gnu::always_inline]] inline bool halfplane_segment(const std::array<Vec3, 3>& c, double cs, double sn, Vec2& p, Vec2& q) {
  double sd[3], rr[3], zz[3];
  for (int k = 0; k < 3; ++k) {
    sd[k] = -sn * c[k].x() + cs * c[k].y();
    rr[k] = cs * c[k].x() + sn * c[k].y();
    zz[k] = c[k].z();
  }
  if ((sd[0] > 0 && sd[1] > 0 && sd[2] > 0) || (sd[0] < 0 && sd[1] < 0 && sd[2] < 0)) return false;
  Vec2 pts[2];
  if (detail::cut_triangle(sd, rr, zz, pts) < 2) return false;
  p = pts[0];
  q = pts[1];
  return detail::clip_to_right_half(p, q);
}

/// Runs body(face, local_accumulator) over all faces in parallel and merges the per-thread
/// accumulators with `merge` (an order-independent reduction).
template <class Acc, class Body, class Merge>
std::vector<Acc> reduce_over_faces(const Mesh& mesh, std::size_t pixels, Body&& body, Merge&& merge) {
  tbb::enumerable_thread_specific<std::vector<Acc>> locals([&] { return std::vector<Acc>(pixels); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.num_faces(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::vector<Acc>& acc = locals.local();
                      for (std::size_t f = r.begin(); f != r.end(); ++f) body(f, acc);
                    });
  if (locals.empty()) return std::vector<Acc>(pixels);
  // into the first thread's accumulator: no fresh (page-faulting) image for one thread
  auto first = locals.begin();
  std::vector<Acc> out = std::move(*first);
  for (auto l = std::next(first); l != locals.end(); ++l)
    for (std::size_t i = 0; i < pixels; ++i) merge(out[i], (*l)[i]);
  return out;
}

/// What one azimuth half-plane keeps per pixel: the ray channel's hit along the ray of each
/// polar angle, and the longitude channel's intersection on the semicircle of each radius (the
/// keepers of profile/curve_intersection.h). Both channels cut triangles with the same
/// half-planes, so one pass serves both.
template <class Ray, class Lon>
struct AzimuthalBest {
  Ray ray;
  Lon lon;
};

/// P_r into ray_out ([rows = azimuths, cols = polar angles]) and/or P_s into lon_out ([rows =
/// radii, cols = azimuths]); either may be null. Both at once needs rows == cols (one azimuth
/// per row of P_r and per column of P_s). Accumulators are laid out by azimuth: [azimuth][polar
/// angle or radius].
template <class Ray, class Lon>
void azimuthal_channels(const Mesh& mesh, int rows, int cols, float* ray_out, float* lon_out) {
  using Best = AzimuthalBest<Ray, Lon>;
  SUPPLE_CHECK(!(ray_out && lon_out) || rows == cols, "azimuthal_channels: P_r and P_s together need a square image");
  const int azimuths = ray_out ? rows : cols, along = ray_out ? cols : rows;
  const AzimuthTables az(azimuths);
  std::vector<double> st(cols), ct(cols);
  for (int j = 0; j < cols; ++j) st[j] = std::sin(pixel_center(j, cols, kPi)), ct[j] = std::cos(pixel_center(j, cols, kPi));
  const VertexAzimuths va(mesh);
  const double per_theta = cols / kPi;
  auto best = reduce_over_faces<Best>(
      mesh, std::size_t(azimuths) * along,
      [&](std::size_t f, std::vector<Best>& acc) {
        // many small faces lie between two azimuth samples: nothing to cut
        const AzimuthSamples samples(va.of(mesh.faces[f]), azimuths);
        if (samples.empty()) return;
        const auto c = mesh.corners(f);
        // no point of the triangle lies farther from the origin than its farthest corner (the
        // rounding of the hit's t is far below the 1e-9 margin)
        const double tmax = std::sqrt(std::max({c[0].squaredNorm(), c[1].squaredNorm(), c[2].squaredNorm()})) + 1e-9;
        samples.for_each([&](int k) {
          Vec2 p, q;
          if (!halfplane_segment(c, az.c[k], az.s[k], p, q)) return;
          Best* line = acc.data() + std::size_t(k) * along;
          const Vec2 e = q - p;
          if (ray_out) {
            const double ap = approx_atan2(p.x(), p.y()), aq = approx_atan2(q.x(), q.y());
            int j0, j1;
            centre_range(std::min(ap, aq) - kPad, std::max(ap, aq) + kPad, per_theta, j0, j1);
            j0 = std::max(j0, 0);
            j1 = std::min(j1, cols - 1);
            const double pe = p.x() * e.y() - p.y() * e.x();
            for (int j = j0; j <= j1; ++j) {
              Ray& kept = line[j].ray;
              if (!kept.may_improve(tmax)) continue;
              // ray direction in (r, z): (sin theta, cos theta); solve t * dir = p + u * e
              // (u in [0, 1] and t >= 0 tested on the numerators, one division for a hit)
              double denom = st[j] * e.y() - ct[j] * e.x(), un = p.x() * ct[j] - p.y() * st[j], tn = pe;
              if (denom == 0) continue;
              if (denom < 0) denom = -denom, un = -un, tn = -tn;
              if (un >= 0 && un <= denom && tn >= 0) kept.offer(tn / denom);
            }
          }
          if (lon_out) {
            const double len2 = e.squaredNorm();
            if (!(len2 > 0)) return;
            const double t = std::clamp(-p.dot(e) / len2, 0.0, 1.0);
            const double dmin = (p + t * e).norm(), dmax = std::sqrt(std::max(p.squaredNorm(), q.squaredNorm()));
            int i0, i1;
            centre_range(dmin, dmax, rows, i0, i1);
            i0 = std::max(i0, 0);
            i1 = std::min(i1, rows - 1);
            // the smallest |z| on the segment: nothing in a pixel that keeps a smaller one can win
            const double zmin = p.y() * q.y() <= 0 ? 0.0 : std::min(std::abs(p.y()), std::abs(q.y()));
            for (int i = i0; i <= i1; ++i) {
              Lon& kept = line[i].lon;
              if (!kept.may_improve(zmin)) continue;
              const double rho = pixel_center(i, rows, 1.0);
              double u[2];
              const int n = detail::circle_segment(p, e, rho * rho, u);
              for (int m = 0; m < n; ++m) {
                const Vec2 x = p + u[m] * e;
                kept.offer(x.y(), x.x());
              }
            }
          }
        });
      },
      [](Best& a, const Best& b) {
        a.ray.merge(b.ray);
        a.lon.merge(b.lon);
      });
  for (int k = 0; k < azimuths; ++k)
    for (int m = 0; m < along; ++m) {
      const Best& b = best[std::size_t(k) * along + m];
      if (ray_out) ray_out[std::size_t(k) * cols + m] = b.ray.value();
      if (lon_out) lon_out[std::size_t(m) * cols + k] = b.lon.value();
    }
}

/// A triangle sorted by height, for cutting it with horizontal planes z = h quickly: the cut
/// runs from the long edge (lo, hi) to the lower (lo, mid) or upper (mid, hi) edge.
struct HeightSortedTriangle {
  Vec3 lo, mid, hi;
  double inv_long, inv_low, inv_up;  // 1 / height of the long, lower and upper edge (0 if flat)
  explicit HeightSortedTriangle(const std::array<Vec3, 3>& c) {
    int a = 0, b = 1, d = 2;
    if (c[a].z() > c[b].z()) std::swap(a, b);
    if (c[b].z() > c[d].z()) std::swap(b, d);
    if (c[a].z() > c[b].z()) std::swap(a, b);
    lo = c[a], mid = c[b], hi = c[d];
    const auto inv = [](double h) { return h > 0 ? 1.0 / h : 0.0; };
    inv_long = inv(hi.z() - lo.z());
    inv_low = inv(mid.z() - lo.z());
    inv_up = inv(hi.z() - mid.z());
  }
  /// The cut segment in (x, y) at height h; false when the plane misses the triangle, only
  /// touches a corner, or contains the triangle.
  bool cut(double h, Vec2& p, Vec2& q) const {
    if (h < lo.z() || h > hi.z() || inv_long == 0) return false;
    const double t = (h - lo.z()) * inv_long;
    p = Vec2(lo.x() + t * (hi.x() - lo.x()), lo.y() + t * (hi.y() - lo.y()));
    if (h < mid.z()) {
      const double s = (h - lo.z()) * inv_low;
      q = Vec2(lo.x() + s * (mid.x() - lo.x()), lo.y() + s * (mid.y() - lo.y()));
    } else {
      const double s = (h - mid.z()) * inv_up;
      q = Vec2(mid.x() + s * (hi.x() - mid.x()), mid.y() + s * (hi.y() - mid.y()));
    }
    return true;
  }
};

template <class Lat>
void latitude_channel(const Mesh& mesh, int rows, int cols, float* out) {
  std::vector<double> st(rows), ct(rows);
  for (int i = 0; i < rows; ++i) st[i] = std::sin(pixel_center(i, rows, kPi)), ct[i] = std::cos(pixel_center(i, rows, kPi));
  std::vector<double> inv_rho(cols);
  for (int j = 0; j < cols; ++j) inv_rho[j] = 1.0 / pixel_center(j, cols, 1.0);
  const LatitudeRows latitude_rows(ct);
  auto best = reduce_over_faces<Lat>(
      mesh, std::size_t(rows) * cols,
      [&](std::size_t f, std::vector<Lat>& acc) {
        const auto c = mesh.corners(f);
        const HeightSortedTriangle tri(c);
        const double dmin = closest_point_on_triangle(Vec3::Zero(), c[0], c[1], c[2]).norm();
        const double dmax = std::sqrt(std::max({c[0].squaredNorm(), c[1].squaredNorm(), c[2].squaredNorm()}));
        int j0, j1;
        centre_range(dmin, dmax, cols, j0, j1);
        j0 = std::max(j0, 0);
        j1 = std::min(j1, cols - 1);
        const double xmin = std::min({c[0].x(), c[1].x(), c[2].x()});
        for (int j = j0; j <= j1; ++j) {
          const double rho = pixel_center(j, cols, 1.0);
          const double zlo = tri.lo.z() * inv_rho[j], zhi = tri.hi.z() * inv_rho[j];
          if (zlo > 1 || zhi < -1) continue;
          int i0, i1;
          latitude_rows.range(zlo, zhi, i0, i1);
          Lat* column = acc.data() + std::size_t(j) * rows;  // laid out by column: the rows are adjacent
          for (int i = i0; i <= i1; ++i) {
            // every point of the triangle, and of its cut, has x >= the smallest corner's or the
            // cut's smaller end's (to rounding, far below the margin): nothing here can beat a
            // kept x below them
            Lat& kept = column[i];
            if (!kept.may_improve(xmin)) continue;
            const double radius = rho * st[i];
            Vec2 p, q;
            if (!tri.cut(rho * ct[i], p, q)) continue;
            if (!kept.may_improve(std::min(p.x(), q.x()))) continue;
            const Vec2 e = q - p;
            double u[2];
            const int n = detail::circle_segment(p, e, radius * radius, u);
            for (int k = 0; k < n; ++k) {
              const Vec2 x = p + u[k] * e;
              kept.offer(x.x(), x.y());
            }
          }
        }
      },
      [](Lat& a, const Lat& b) { a.merge(b); });
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) out[std::size_t(i) * cols + j] = best[std::size_t(j) * rows + i].value();
}

/// P_r and/or P_s (either output may be null) with the variant's keepers.
void azimuthal_channels(const Mesh& mesh, const ProfileOptions& o, float* ray_out, float* lon_out) {
  detail::with_keepers(o.variant, [&](auto k) {
    using K = decltype(k);
    azimuthal_channels<typename K::ray, typename K::longitude>(mesh, o.rows, o.cols, ray_out, lon_out);
  });
}

void latitude_channel(const Mesh& mesh, const ProfileOptions& o, float* out) {
  detail::with_keepers(o.variant, [&](auto k) {
    latitude_channel<typename decltype(k)::latitude>(mesh, o.rows, o.cols, out);
  });
}

/// Every variant with its name, in declaration order.
constexpr std::pair<ProfileVariant, const char*> kVariantNames[] = {{ProfileVariant::standard, "standard"},
                                                                     {ProfileVariant::innermost_ray, "innermost-ray"},
                                                                     {ProfileVariant::mean_longitude, "mean-longitude"},
                                                                     {ProfileVariant::mean_latitude, "mean-latitude"},
                                                                     {ProfileVariant::cartesian, "cartesian"}};

}  // namespace

ProfileVariant parse_profile_variant(const std::string& name) {
  std::string accepted;
  for (const auto& [v, n] : kVariantNames) {
    if (name == n) return v;
    accepted += (accepted.empty() ? "" : ", ") + std::string(n);
  }
  throw InvalidArgument("unknown profile variant '" + name + "' (expected one of " + accepted + ")");
}

const char* profile_variant_name(ProfileVariant v) {
  for (const auto& [variant, n] : kVariantNames)
    if (variant == v) return n;
  return "standard";
}

void convert_channel(const Mesh& canonical, ProfileChannel channel, const ProfileOptions& options, ImageStack& out) {
  SUPPLE_CHECK(options.rows > 0 && options.cols > 0, "convert_channel: image size must be positive");
  SUPPLE_CHECK(out.channels == 3 && out.rows == options.rows && out.cols == options.cols,
               "convert_channel: output must be [3, rows, cols]");
  for (const Triangle& t : canonical.faces)
    for (int v : t)
      SUPPLE_CHECK(v >= 0 && std::size_t(v) < canonical.num_vertices(), "convert_channel: face index out of range");
  float* dst = out.channel(int(channel));
  if (options.method == ProfileMethod::brute_force) {
    convert_channel_brute_force(canonical, channel, options.rows, options.cols, dst, options.variant);
    return;
  }
  switch (channel) {
    case ProfileChannel::ray: azimuthal_channels(canonical, options, dst, nullptr); break;
    case ProfileChannel::longitude: azimuthal_channels(canonical, options, nullptr, dst); break;
    case ProfileChannel::latitude: latitude_channel(canonical, options, dst); break;
  }
}

ImageStack convert_to_profile(const Mesh& canonical, const ProfileOptions& options) {
  if (options.variant == ProfileVariant::cartesian) return convert_to_cartesian(canonical, {options.rows, options.cols});
  ImageStack out(3, options.rows, options.cols);
  if (options.method == ProfileMethod::scan_conversion && options.rows == options.cols) {
    // P_r and P_s in one pass over the azimuth half-planes, then P_c
    convert_channel(canonical, ProfileChannel::latitude, options, out);
    azimuthal_channels(canonical, options, out.channel(int(ProfileChannel::ray)),
                       out.channel(int(ProfileChannel::longitude)));
    return out;
  }
  for (ProfileChannel c : {ProfileChannel::ray, ProfileChannel::longitude, ProfileChannel::latitude})
    convert_channel(canonical, c, options, out);
  return out;
}

}  // namespace supple
