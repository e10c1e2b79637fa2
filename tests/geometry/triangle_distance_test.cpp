#include "geometry/triangle_distance.h"

#include <gtest/gtest.h>

#include "core/random.h"

namespace supple {
namespace {

TEST(TriangleDistance, ClosestPointMatchesDenseBarycentricSearch) {
  Random rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 c[3], p(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    for (Vec3& v : c) v = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double d = (p - closest_point_on_triangle(p, c[0], c[1], c[2])).norm();
    double brute = 1e9;
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 q = c[0] + (c[1] - c[0]) * (double(i) / n) + (c[2] - c[0]) * (double(j) / n);
        brute = std::min(brute, (p - q).norm());
      }
    EXPECT_LE(d, brute + 1e-12);
    EXPECT_NEAR(d, brute, 2e-2);
  }
}

// Closed form on the segment from (0,0,0) to (2,0,0): inside, beyond either end, and a segment
// of zero length.
TEST(TriangleDistance, ClosestPointOnSegment) {
  const Vec3 a(0, 0, 0), b(2, 0, 0);
  EXPECT_DOUBLE_EQ(closest_segment_parameter(Vec3(0.5, 3, -1), a, b), 0.25);
  EXPECT_DOUBLE_EQ(closest_segment_parameter(Vec3(-4, 1, 0), a, b), 0.0);
  EXPECT_DOUBLE_EQ(closest_segment_parameter(Vec3(9, 0, 1), a, b), 1.0);
  EXPECT_EQ(closest_point_on_segment(Vec3(1.5, -2, 7), a, b), Vec3(1.5, 0, 0));
  EXPECT_EQ(closest_point_on_segment(Vec3(1, 1, 1), b, b), b);
}

TEST(TriangleDistance, DegenerateTriangles) {
  const Vec3 p(0, 1, 0);
  EXPECT_NEAR((closest_point_on_triangle(p, Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)) - Vec3(0, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((closest_point_on_triangle(p, Vec3(2, 0, 0), Vec3(2, 0, 0), Vec3(2, 0, 0)) - Vec3(2, 0, 0)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace supple
