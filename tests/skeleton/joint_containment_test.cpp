#include "skeleton/joint_containment.h"

#include <gtest/gtest.h>

#include "geometry/primitive_shapes.h"
#include "profile/spherical_profile.h"

namespace supple {
namespace {

Skeleton skeleton_at(const std::vector<Vec3>& points) {
  Skeleton s;
  for (const Vec3& p : points) s.joints.push_back({"j", -1, p, true, 1});
  return s;
}

TEST(JointContainment, CapsRhoAtTheOuterSurfaceOfItsRay) {
  const ImageStack profile = convert_to_profile(make_uv_sphere(64, 128, 0.5), {128, 128});
  Skeleton s = skeleton_at({Vec3(0.8, 0.1, -0.2), Vec3(0.1, -0.2, 0.25)});
  const Vec3 inner = s.joints[1].pos;
  keep_joints_under_outer_surface(s, profile);
  EXPECT_NEAR(s.joints[0].pos.norm(), 0.5, 2e-3);  // the polygonal sphere is a little inside 0.5
  EXPECT_LT(s.joints[0].pos.normalized().dot(Vec3(0.8, 0.1, -0.2).normalized()), 1 + 1e-12);
  EXPECT_GT(s.joints[0].pos.normalized().dot(Vec3(0.8, 0.1, -0.2).normalized()), 1 - 1e-9);
  EXPECT_LT((s.joints[1].pos - inner).norm(), 1e-12);
}

TEST(JointContainment, AJointWhoseRayMissesMovesToTheNearestHittingDirection) {
  ImageStack profile(3, 64, 64);  // rows phi, cols theta
  const int hit_row = 0, hit_col = 32;
  profile.channel(0)[hit_row * 64 + hit_col] = 0.4f;
  // phi just below 2 pi: the nearest hit is across the seam, at row 0
  Skeleton s = skeleton_at({to_cartesian({0.9, pixel_center(hit_col + 3, 64, M_PI), pixel_center(62, 64, 2 * M_PI)})});
  keep_joints_under_outer_surface(s, profile);
  const Spherical got = to_spherical(s.joints[0].pos);
  EXPECT_NEAR(got.rho, 0.4, 1e-6);
  EXPECT_NEAR(got.theta, pixel_center(hit_col, 64, M_PI), 1e-9);
  EXPECT_NEAR(got.phi, pixel_center(hit_row, 64, 2 * M_PI), 1e-9);
}

TEST(JointContainment, AnEmptyRayImageLeavesJointsAlone) {
  const ImageStack profile(3, 16, 16);
  Skeleton s = skeleton_at({Vec3(0.3, 0.2, 0.1)});
  keep_joints_under_outer_surface(s, profile);
  EXPECT_EQ(s.joints[0].pos, Vec3(0.3, 0.2, 0.1));
}

}  // namespace
}  // namespace supple
