#include "skeleton/joint_containment.h"

#include <gtest/gtest.h>

#include <cmath>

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

/// A tube along +z from z = 0.2 to 0.8 (radius 0.15), closed at the bottom and open at the top:
/// the ray from the origin up its axis enters through the bottom cap and leaves through the
/// opening, so its outermost hit is the cap at 0.2.
Mesh tube_open_at_the_top() {
  CylinderOptions o;
  o.base = Vec3(0, 0, 0.2);
  o.axis = Vec3(0, 0, 0.6);
  o.radius = 0.15;
  const Mesh closed = make_cylinder(o);
  std::vector<Triangle> kept;
  for (const Triangle& t : closed.faces)
    if (!(closed.vertices[t[0]].z() > 0.8 - 1e-9 && closed.vertices[t[1]].z() > 0.8 - 1e-9 &&
          closed.vertices[t[2]].z() > 0.8 - 1e-9))
      kept.push_back(t);
  return compact_mesh(closed.vertices, kept);
}

TEST(JointContainment, AJointInsideAnOpenSurfaceStaysWhereItsRayLeavesThroughTheOpening) {
  const Mesh tube = tube_open_at_the_top();
  const ImageStack profile = convert_to_profile(tube, {128, 128});
  const SurfaceWinding winding(tube);
  const Vec3 in_the_opening(0, 0, 0.75), beyond(0, 0, 1.0);
  ASSERT_GT(std::abs(winding(in_the_opening)), 0.5);  // closer to the walls than to the opening
  ASSERT_LT(std::abs(winding(beyond)), 0.2);

  Skeleton bounded = skeleton_at({in_the_opening, beyond});
  keep_joints_under_outer_surface(bounded, profile);  // no surface: both capped at the bottom cap
  EXPECT_NEAR(bounded.joints[0].pos.z(), 0.2, 0.01);
  EXPECT_NEAR(bounded.joints[1].pos.z(), 0.2, 0.01);

  Skeleton tested = skeleton_at({in_the_opening, beyond});
  ContainmentOptions with_surface;
  with_surface.shape = &winding;
  keep_joints_under_outer_surface(tested, profile, with_surface);
  EXPECT_EQ(tested.joints[0].pos, in_the_opening);
  EXPECT_NEAR(tested.joints[1].pos.z(), 0.2, 0.01);  // outside: bounded as before
}

TEST(JointContainment, TheSurfaceIsLookedUpThroughItsViewsMap) {
  const Mesh tube = tube_open_at_the_top();
  Mesh turned = tube;  // the tube seen through the half turn about y: x and z negated
  const Mat3 half_turn = Vec3(-1, 1, -1).asDiagonal();
  for (Vec3& v : turned.vertices) v = half_turn * v;
  const SurfaceWinding winding_of_turned(turned);
  const ImageStack profile = convert_to_profile(tube, {128, 128});
  Skeleton s = skeleton_at({Vec3(0, 0, 0.75)});
  ContainmentOptions o;
  o.shape = &winding_of_turned;
  o.shape_map = half_turn;
  keep_joints_under_outer_surface(s, profile, o);
  EXPECT_EQ(s.joints[0].pos, Vec3(0, 0, 0.75));
}

TEST(JointContainment, AnEmptyRayImageLeavesJointsAlone) {
  const ImageStack profile(3, 16, 16);
  Skeleton s = skeleton_at({Vec3(0.3, 0.2, 0.1)});
  keep_joints_under_outer_surface(s, profile);
  EXPECT_EQ(s.joints[0].pos, Vec3(0.3, 0.2, 0.1));
}

}  // namespace
}  // namespace supple
