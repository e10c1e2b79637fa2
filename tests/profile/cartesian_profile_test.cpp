#include "profile/cartesian_profile.h"

#include <gtest/gtest.h>

#include "geometry/primitive_shapes.h"

namespace supple {
namespace {

TEST(CartesianProfile, SphereDepthMatchesClosedForm) {
  const Vec3 c(0.1, -0.2, 0.05);
  const double R = 0.5;
  const Mesh m = make_icosphere(5, c, R);
  CartesianOptions o;
  o.rows = o.cols = 64;
  const ImageStack d = convert_to_cartesian(m, o);
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    double worst = 0;
    int inside = 0;
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) {
        const double u = -1 + 2 * (i + 0.5) / 64 - c[a], v = -1 + 2 * (j + 0.5) / 64 - c[b];
        const double r2 = u * u + v * v;
        if (r2 > 0.95 * R * R) {
          if (r2 > 1.05 * R * R) {
            EXPECT_EQ(d.at(k, i, j), 0.f);
          }
          continue;
        }
        const double w = c[k] + std::sqrt(R * R - r2);
        worst = std::max(worst, std::abs(d.at(k, i, j) - (1 + w) / 2));
        ++inside;
      }
    EXPECT_LT(worst, 1e-3) << "channel " << k;
    EXPECT_GT(inside, 500);
  }
}

TEST(CartesianProfile, PointsRoundTripToTheSurface) {
  const Mesh m = make_icosphere(4, Vec3::Zero(), 0.6);
  const ImageStack d = convert_to_cartesian(m, {});
  for (int k = 0; k < 3; ++k)
    for (const Vec3& p : cartesian_points(d, k)) EXPECT_NEAR(p.norm(), 0.6, 4e-3);
}

}  // namespace
}  // namespace supple
