#include "profile/point_splat.h"

#include <gtest/gtest.h>

#include "geometry/primitive_shapes.h"
#include "geometry/surface_sampling.h"
#include "profile/spherical_profile.h"

namespace supple {
namespace {

TEST(PointSplat, DenseSphereSamplesMatchTheExactConversion) {
  // a centred sphere of radius 0.6: P_r = 0.6 everywhere; P_s = 1/2 where the semicircle of
  // radius rho meets it (rho = 0.6 only); the splat must agree where both have values
  const Mesh sphere = make_uv_sphere(64, 128, 0.6);
  const std::vector<Vec3> pts = sample_uniform(sphere, 200000, 3);
  SplatOptions o;
  o.rows = o.cols = 64;
  const ImageStack splat = splat_points(pts, o);
  ProfileOptions po;
  po.rows = po.cols = 64;
  const ImageStack exact = convert_to_profile(sphere, po);
  int compared = 0, covered = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const float s = splat.at(0, i, j), e = exact.at(0, i, j);
      covered += s > 0;
      if (s > 0 && e > 0) {
        EXPECT_NEAR(s, e, 0.01) << i << " " << j;
        ++compared;
      }
    }
  EXPECT_EQ(covered, 64 * 64);  // dense samples cover every ray
  EXPECT_GT(compared, 64 * 60);
  // the longitude channel has values only in the row of rho = 0.6, near theta = pi/2
  for (int r = 0; r < 64; ++r) {
    const double rho = (r + 0.5) / 64;
    for (int c = 0; c < 64; ++c) {
      const float v = splat.at(1, r, c);
      if (std::abs(rho - 0.6) > 2.5 / 64) {
        EXPECT_EQ(v, 0.0f) << r;
      } else if (v > 0 && std::abs(rho - 0.6) < 0.5 / 64) {
        EXPECT_NEAR(v, 0.5, 0.05);
      }
    }
  }
}

TEST(PointSplat, FootprintWrapsAroundPhiAndSkipsOutsidePoints) {
  SplatOptions o;
  o.rows = o.cols = 32;
  o.radius = 2;
  const Vec3 p(0.5 * std::cos(0.01), 0.5 * std::sin(0.01), 0.0);  // phi just above 0
  const ImageStack im = splat_points({p, Vec3(2, 0, 0), Vec3::Zero()}, o);
  // ray channel rows are phi: the footprint reaches the last rows too
  EXPECT_GT(im.at(0, 31, 15), 0.0f);
  EXPECT_GT(im.at(0, 0, 15), 0.0f);
  float total = 0;
  for (float v : im.data) total += v > 0;
  EXPECT_LE(total, 3 * 13);  // one disc of 13 pixels per channel: the outside points added nothing
}

}  // namespace
}  // namespace supple
