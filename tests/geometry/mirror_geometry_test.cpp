#include "geometry/mirror_geometry.h"

#include <gtest/gtest.h>

namespace supple {
namespace {

TEST(MirrorGeometry, ReflectionAcrossAnOffsetPlane) {
  const Vec3 origin(0.2, -0.1, 0.3), n = Vec3(1, 2, -2).normalized();
  const Vec3 x(0.5, 0.4, -0.7);
  const Vec3 r = reflect_across_plane(x, origin, n);
  // the midpoint lies on the plane, the offset is along the normal, and twice is the identity
  EXPECT_NEAR((0.5 * (x + r) - origin).dot(n), 0.0, 1e-15);
  EXPECT_NEAR((r - x).cross(n).norm(), 0.0, 1e-15);
  EXPECT_NEAR((reflect_across_plane(r, origin, n) - x).norm(), 0.0, 1e-15);
  // a point on the plane stays
  const Vec3 on = origin + Vec3(2, -1, 0).normalized().cross(n);
  EXPECT_NEAR((reflect_across_plane(on, origin, n) - on).norm(), 0.0, 1e-15);
}

TEST(MirrorGeometry, CrossedMatchingAgainstBothSums) {
  const Vec3 a(-1, 0, 0), b(1, 0, 0);
  EXPECT_FALSE(crossed_matching_is_shorter(a, b, Vec3(-0.9, 0.1, 0), Vec3(0.8, 0, 0)));
  EXPECT_TRUE(crossed_matching_is_shorter(a, b, Vec3(0.8, 0, 0), Vec3(-0.9, 0.1, 0)));
  // a tie keeps the direct matching
  EXPECT_FALSE(crossed_matching_is_shorter(a, b, Vec3(0, 1, 0), Vec3(0, -1, 0)));
}

}  // namespace
}  // namespace supple
