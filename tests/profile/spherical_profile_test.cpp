#include "profile/spherical_profile.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "../test_meshes.h"
#include "core/errors.h"
#include "geometry/primitive_shapes.h"
#include "profile/cartesian_profile.h"

namespace supple {
namespace {

constexpr ProfileChannel kChannels[3] = {ProfileChannel::ray, ProfileChannel::longitude, ProfileChannel::latitude};

ImageStack convert(const Mesh& m, int rows, int cols, ProfileMethod method,
                   ProfileVariant variant = ProfileVariant::standard) {
  ProfileOptions o;
  o.rows = rows;
  o.cols = cols;
  o.method = method;
  o.variant = variant;
  return convert_to_profile(m, o);
}

constexpr ProfileVariant kVariants[4] = {ProfileVariant::standard, ProfileVariant::innermost_ray,
                                         ProfileVariant::mean_longitude, ProfileVariant::mean_latitude};

/// Number of pixels where the two images differ by more than tol or in emptiness.
int mismatches(const ImageStack& a, const ImageStack& b, int c, double tol) {
  int n = 0;
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < a.cols; ++j) {
      const float x = a.at(c, i, j), y = b.at(c, i, j);
      if ((x == 0) != (y == 0) || std::abs(x - y) > tol) ++n;
    }
  return n;
}

struct SizeCase {
  int rows, cols;
};

class FastEqualsReference : public ::testing::TestWithParam<SizeCase> {};

TEST_P(FastEqualsReference, RandomTriangleSoups) {
  const auto [rows, cols] = GetParam();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Mesh m = test::random_triangle_soup(60, seed);
    const ImageStack fast = convert(m, rows, cols, ProfileMethod::scan_conversion);
    const ImageStack ref = convert(m, rows, cols, ProfileMethod::brute_force);
    EXPECT_EQ(mismatches(fast, ref, 0, 1e-6), 0) << "ray, seed " << seed;
    EXPECT_EQ(mismatches(fast, ref, 1, 0.0), 0) << "longitude, seed " << seed;
    EXPECT_EQ(mismatches(fast, ref, 2, 0.0), 0) << "latitude, seed " << seed;
  }
}

TEST_P(FastEqualsReference, ClosedBumpySphereAroundTheAxis) {
  const auto [rows, cols] = GetParam();
  Mesh m = make_uv_sphere(12, 17, 0.5, 0.2);  // poles on the z axis, faces around it
  for (Vec3& v : m.vertices) v += Vec3(0.05, -0.03, 0.1);
  const ImageStack fast = convert(m, rows, cols, ProfileMethod::scan_conversion);
  const ImageStack ref = convert(m, rows, cols, ProfileMethod::brute_force);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(mismatches(fast, ref, c, c == 0 ? 1e-6 : 0.0), 0) << "channel " << c;
}

// convert_to_profile cuts P_r and P_s with the same half-planes in one pass (square images);
// each channel alone gives the same bits.
TEST(SphericalProfile, SharedPassEqualsChannelsOneByOne) {
  const Mesh m = test::random_triangle_soup(200, 7);
  ProfileOptions o;
  o.rows = o.cols = 48;
  const ImageStack all = convert_to_profile(m, o);
  ImageStack one(3, 48, 48);
  for (ProfileChannel c : kChannels) convert_channel(m, c, o, one);
  EXPECT_EQ(all.data, one.data);
}

INSTANTIATE_TEST_SUITE_P(Sizes, FastEqualsReference,
                         ::testing::Values(SizeCase{16, 16}, SizeCase{33, 33}, SizeCase{64, 64}, SizeCase{40, 24}));

TEST(SphericalProfile, EmptyMeshRegionsStayZero) {
  // A small sphere far from the origin occupies only a few rays; the rest stay exactly 0.
  const Mesh m = make_icosphere(2, Vec3(0.5, 0.0, 0.0), 0.1);
  const ImageStack p = convert(m, 64, 64, ProfileMethod::scan_conversion);
  int empty = 0, full = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const double phi = (i + 0.5) / 64 * 2 * M_PI, theta = (j + 0.5) / 64 * M_PI;
      const Vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      const double cosang = d.dot(Vec3(1, 0, 0));
      if (cosang < 0.9) {  // clearly outside the sphere's cone (half-angle asin(0.2) ~ 11.5 deg)
        EXPECT_EQ(p.at(0, i, j), 0.f);
        ++empty;
      } else if (cosang > 0.995) {
        EXPECT_GT(p.at(0, i, j), 0.f);
        ++full;
      }
    }
  EXPECT_GT(empty, 3000);
  EXPECT_GT(full, 3);
}

/// Closed forms for the sphere |p - c| = R (off-centre, containing the origin).
struct SphereForms {
  Vec3 c;
  double R;
  double ray(double theta, double phi) const {
    const Vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    const double b = d.dot(c);
    return b + std::sqrt(b * b - c.squaredNorm() + R * R);
  }
  // Intersections of the semicircle (rho, *, phi) or circle (rho, theta, *) solve
  // a sin(x) + b cos(x) = k; returns the solutions in [lo, hi].
  static std::vector<double> solve(double a, double b, double k, double lo, double hi) {
    const double A = std::hypot(a, b), alpha = std::atan2(a, b);
    std::vector<double> out;
    if (std::abs(k) > A) return out;
    for (double s : {1.0, -1.0})
      for (int w = -2; w <= 2; ++w) {
        const double x = alpha + s * std::acos(k / A) + 2 * M_PI * w;
        if (x >= lo && x <= hi) out.push_back(x);
      }
    return out;
  }
  // theta / pi of the semicircle point nearest pi/2, or -1 when none; `margin` reports how far
  // the configuration is from tangency (|k| / A).
  double longitude(double rho, double phi, double& margin) const {
    const double a = c.x() * std::cos(phi) + c.y() * std::sin(phi), b = c.z();
    const double k = (rho * rho + c.squaredNorm() - R * R) / (2 * rho);
    margin = std::abs(k) / std::hypot(a, b);
    const auto s = solve(a, b, k, 0, M_PI);
    if (s.empty()) return -1;
    double best = s[0];
    for (double t : s)
      if (std::abs(t - M_PI / 2) < std::abs(best - M_PI / 2)) best = t;
    return best / M_PI;
  }
  double latitude(double rho, double theta, double& margin) const {
    // p = rho (sin t cos f, sin t sin f, cos t): c.p = rho sin t (cx cos f + cy sin f) + rho cos t cz
    const double k = ((rho * rho + c.squaredNorm() - R * R) / (2 * rho) - std::cos(theta) * c.z()) / std::sin(theta);
    margin = std::abs(k) / std::hypot(c.x(), c.y());
    const auto s = solve(c.y(), c.x(), k, 0, 2 * M_PI);  // cy sin f + cx cos f = k
    if (s.empty()) return -1;
    double best = s[0];
    for (double f : s)
      if (std::abs(f - M_PI) < std::abs(best - M_PI)) best = f;
    return best / (2 * M_PI);
  }
};

TEST(SphericalProfile, OffCentreSphereMatchesClosedForms) {
  const SphereForms s{Vec3(0.12, -0.07, 0.15), 0.6};
  const Mesh m = make_icosphere(6, s.c, s.R);  // chord error ~ R * 1e-4
  const int n = 96;
  const ImageStack p = convert(m, n, n, ProfileMethod::scan_conversion);
  double worst[3] = {0, 0, 0};
  int checked[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double phi_i = (i + 0.5) / n * 2 * M_PI, theta_j = (j + 0.5) / n * M_PI;
      worst[0] = std::max(worst[0], std::abs(p.at(0, i, j) - s.ray(theta_j, phi_i)));
      ++checked[0];
      double margin;
      const double rho_i = (i + 0.5) / n, phi_j = (j + 0.5) / n * 2 * M_PI;
      const double lon = s.longitude(rho_i, phi_j, margin);
      if (margin < 0.97 && std::abs(rho_i - (s.R - s.c.norm())) > 0.01) {
        // away from tangency, the emptiness and the angle must match
        if (lon < 0) EXPECT_EQ(p.at(1, i, j), 0.f) << i << "," << j;
        else worst[1] = std::max(worst[1], std::abs(p.at(1, i, j) - lon)), ++checked[1];
      }
      const double theta_i = (i + 0.5) / n * M_PI, rho_j = (j + 0.5) / n;
      const double lat = s.latitude(rho_j, theta_i, margin);
      // near the poles the circles are tiny and phi is ill-conditioned: not compared
      if (margin < 0.97 && std::sin(theta_i) > 0.1) {
        if (lat < 0) EXPECT_EQ(p.at(2, i, j), 0.f) << i << "," << j;
        else worst[2] = std::max(worst[2], std::abs(p.at(2, i, j) - lat)), ++checked[2];
      }
    }
  EXPECT_LT(worst[0], 2e-4);
  EXPECT_LT(worst[1], 2e-3);
  EXPECT_LT(worst[2], 2e-3);
  EXPECT_GT(checked[1], 1500);
  EXPECT_GT(checked[2], 1500);
}

TEST(SphericalProfile, OffsetCylinderMatchesClosedForms) {
  // Cylinder along x, radius R, axis at height z0, x in [-L, L], capped: the ray channel meets
  // the side at t with (t dy)^2 + (t dz - z0)^2 = R^2, the caps at |t dx| = L.
  const double R = 0.3, z0 = 0.08, L = 0.6;
  CylinderOptions co;
  co.base = Vec3(-L, 0, z0);
  co.axis = Vec3(2 * L, 0, 0);
  co.radius = R;
  co.segments = 512;
  co.stacks = 4;
  const Mesh m = make_cylinder(co);
  const int n = 64;
  const ImageStack p = convert(m, n, n, ProfileMethod::scan_conversion);
  double worst_ray = 0, worst_lon = 0;
  int lon_checked = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double phi = (i + 0.5) / n * 2 * M_PI, theta = (j + 0.5) / n * M_PI;
      const Vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      // side: (t dy)^2 + (t dz - z0)^2 = R^2, largest root
      const double a = d.y() * d.y() + d.z() * d.z(), b = -2 * z0 * d.z(), c = z0 * z0 - R * R;
      double t = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
      if (std::abs(t * d.x()) > L) t = L / std::abs(d.x());
      worst_ray = std::max(worst_ray, std::abs(p.at(0, i, j) - t));
      // longitude: z^2 cos^2(phi) - 2 z0 z + (rho^2 sin^2(phi) + z0^2 - R^2) = 0, |x| <= L
      const double rho = (i + 0.5) / n, ph = (j + 0.5) / n * 2 * M_PI;
      const double qa = std::cos(ph) * std::cos(ph), qb = -2 * z0, qc = rho * rho * std::sin(ph) * std::sin(ph) + z0 * z0 - R * R;
      const double disc = qb * qb - 4 * qa * qc;
      if (disc < 0.02 || qa < 0.05) continue;  // near tangency or near-parallel: not compared
      double best = -1, best_z = 1e9;
      bool near_edge = false;
      for (double s : {1.0, -1.0}) {
        const double z = (-qb + s * std::sqrt(disc)) / (2 * qa);
        const double r2 = rho * rho - z * z;
        if (r2 < 0) continue;
        const double x = std::sqrt(r2) * std::cos(ph);
        if (std::abs(std::abs(x) - L) < 0.02 || std::abs(r2) < 1e-3) near_edge = true;
        if (std::abs(x) > L) continue;
        if (std::abs(std::abs(z) - std::abs(best_z)) < 1e-3) near_edge = true;  // a near tie: rounding decides
        if (std::abs(z) < std::abs(best_z)) best_z = z, best = std::atan2(std::sqrt(r2), z) / M_PI;
      }
      // caps: x = L sign(cos phi), so r = L / |cos phi|, z = +-sqrt(rho^2 - r^2), inside the disk
      {
        const double r = L / std::abs(std::cos(ph)), y = r * std::sin(ph);
        for (double s : {1.0, -1.0}) {
          if (rho * rho < r * r) break;
          const double z = s * std::sqrt(rho * rho - r * r);
          const double d2 = y * y + (z - z0) * (z - z0);
          if (std::abs(std::sqrt(d2) - R) < 0.02 || rho * rho - r * r < 1e-3) near_edge = true;
          if (d2 > R * R) continue;
          if (std::abs(std::abs(z) - std::abs(best_z)) < 1e-3) near_edge = true;
          if (std::abs(z) < std::abs(best_z)) best_z = z, best = std::atan2(r, z) / M_PI;
        }
      }
      if (near_edge || best < 0) continue;
      worst_lon = std::max(worst_lon, std::abs(p.at(1, i, j) - best));
      ++lon_checked;
    }
  EXPECT_LT(worst_ray, 2e-3);
  EXPECT_LT(worst_lon, 3e-3);
  EXPECT_GT(lon_checked, 300);
}

TEST(SphericalProfile, SameResultForAnyThreadCount) {
  const Mesh m = make_uv_sphere(40, 80, 0.7, 0.2);
  for (ProfileVariant v : kVariants) {
    ImageStack one, two;
    tbb::task_arena(1).execute([&] { one = convert(m, 64, 64, ProfileMethod::scan_conversion, v); });
    tbb::task_arena(2).execute([&] { two = convert(m, 64, 64, ProfileMethod::scan_conversion, v); });
    EXPECT_EQ(one.data, two.data) << profile_variant_name(v);
  }
}

// The ablation variants (paper Table 5 rows 1-3): scan conversion == brute force, square (one
// shared pass for P_r and P_s) and not.
TEST(ProfileVariants, FastEqualsReference) {
  Mesh sphere = make_uv_sphere(12, 17, 0.5, 0.2);
  for (Vec3& v : sphere.vertices) v += Vec3(0.05, -0.03, 0.1);
  const Mesh soup = test::random_triangle_soup(60, 5);
  const Mesh* meshes[] = {&sphere, &soup};
  for (ProfileVariant v : kVariants)
    for (const Mesh* m : meshes)
      for (const SizeCase size : {SizeCase{32, 32}, SizeCase{40, 24}}) {
        const ImageStack fast = convert(*m, size.rows, size.cols, ProfileMethod::scan_conversion, v);
        const ImageStack ref = convert(*m, size.rows, size.cols, ProfileMethod::brute_force, v);
        for (int c = 0; c < 3; ++c)
          EXPECT_EQ(mismatches(fast, ref, c, 1e-6), 0) << profile_variant_name(v) << ", channel " << c;
      }
}

TEST(ProfileVariants, InnermostRayOfTwoConcentricSpheres) {
  Mesh m = make_icosphere(5, Vec3::Zero(), 0.8);  // chord error ~ 1e-4 R
  append_mesh(m, make_icosphere(5, Vec3::Zero(), 0.4));
  const ImageStack outer = convert(m, 32, 32, ProfileMethod::scan_conversion);
  const ImageStack inner = convert(m, 32, 32, ProfileMethod::scan_conversion, ProfileVariant::innermost_ray);
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      EXPECT_NEAR(outer.at(0, i, j), 0.8, 1e-3);
      EXPECT_NEAR(inner.at(0, i, j), 0.4, 1e-3);
    }
  // the other channels are the standard ones
  for (int c = 1; c < 3; ++c) EXPECT_EQ(mismatches(outer, inner, c, 0.0), 0);
}

// An icosphere is symmetric under y -> -y and z -> -z; centred on the x axis, every latitude
// circle meets it at phi and 2 pi - phi, every longitude semicircle at theta and pi - theta:
// the means are exactly pi and pi/2, where the nearest-to-the-middle values are not.
TEST(ProfileVariants, MeansOfASymmetricSphereAreTheMiddle) {
  const Mesh m = make_icosphere(4, Vec3(0.3, 0, 0), 0.5);
  const int n = 48;
  const ImageStack standard = convert(m, n, n, ProfileMethod::scan_conversion);
  const ImageStack lon = convert(m, n, n, ProfileMethod::scan_conversion, ProfileVariant::mean_longitude);
  const ImageStack lat = convert(m, n, n, ProfileMethod::scan_conversion, ProfileVariant::mean_latitude);
  EXPECT_EQ(mismatches(standard, lon, 0, 0.0), 0);
  EXPECT_EQ(mismatches(standard, lat, 1, 0.0), 0);
  int checked[2] = {0, 0}, differ[2] = {0, 0};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 2; ++k) {
        const int c = k + 1;
        const float mean = (k == 0 ? lon : lat).at(c, i, j), kept = standard.at(c, i, j);
        EXPECT_EQ(mean == 0, kept == 0) << c << ": " << i << "," << j;
        if (mean == 0) continue;
        EXPECT_NEAR(mean, 0.5, 1e-5) << c << ": " << i << "," << j;
        ++checked[k];
        if (std::abs(kept - 0.5) > 0.05) ++differ[k];
      }
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(checked[k], 300);
    EXPECT_GT(differ[k], 100);
  }
}

TEST(ProfileVariants, NamesRoundTripAndUnknownNamesAreRefused) {
  for (ProfileVariant v : kVariants) EXPECT_EQ(parse_profile_variant(profile_variant_name(v)), v);
  EXPECT_THROW(parse_profile_variant("outermost"), InvalidArgument);
}

// The Cartesian baseline (paper Table 4) goes through the same entry point as the SUPPLE variants.
TEST(ProfileVariants, CartesianGivesTheDepthImagesAndNoSuppleChannel) {
  const Mesh m = make_icosphere(3, Vec3(0.2, -0.1, 0.05), 0.6);
  ProfileOptions o;
  o.rows = 32, o.cols = 24;
  o.variant = ProfileVariant::cartesian;
  const ImageStack images = convert_to_profile(m, o);
  EXPECT_EQ(images.data, convert_to_cartesian(m, {32, 24}).data);
  EXPECT_GT(std::count_if(images.data.begin(), images.data.end(), [](float v) { return v > 0; }), 3 * 200);
  ImageStack out(3, 32, 24);
  EXPECT_THROW(convert_channel(m, ProfileChannel::ray, o, out), InvalidArgument);
  EXPECT_EQ(parse_profile_variant("cartesian"), ProfileVariant::cartesian);
}

TEST(SphericalProfile, RejectsBadOptionsAndIndices) {
  Mesh m = make_icosphere(1);
  ProfileOptions o;
  o.rows = 0;
  EXPECT_THROW(convert_to_profile(m, o), InvalidArgument);
  m.faces.push_back({0, 1, 999});
  EXPECT_THROW(convert_to_profile(m), InvalidArgument);
}

}  // namespace
}  // namespace supple
