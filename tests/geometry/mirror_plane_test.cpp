#include "geometry/mirror_plane.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/random.h"
#include "geometry/primitive_shapes.h"
#include "../test_geometry.h"

namespace supple {
namespace {

/// A ball with a knob on top and two ears at (+-0.5, 0, 1.1): its only mirror plane is x = 0.
/// `ear_lift` raises the +x ear, breaking the symmetry (each ear 6.7 % of the area).
Mesh eared_ball(double ear_lift) {
  Mesh m = make_icosphere(3);
  append_mesh(m, make_icosphere(2, Vec3(0, 1.2, 0), 0.4));
  append_mesh(m, make_icosphere(2, Vec3(0.5, ear_lift, 1.1), 0.3));
  append_mesh(m, make_icosphere(2, Vec3(-0.5, 0, 1.1), 0.3));
  return m;
}

void move(Mesh& m, const Mat3& R, const Vec3& t) {
  for (Vec3& v : m.vertices) v = R * v + t;
}

TEST(MirrorPlane, FindsTheOnlyMirrorPlaneOfAMovedShape) {
  Random rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Mat3 R = test::random_rotation(rng);
    const Vec3 t(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    Mesh m = eared_ball(0);
    move(m, R, t);
    const MirrorFit fit = fit_mirror_plane(m);
    EXPECT_LT(fit.ratio, 1.2) << trial;
    EXPECT_LT(fit.outlier_share, 0.01) << trial;
    EXPECT_GT(std::abs(fit.plane.normal.dot(R * Vec3::UnitX())), std::cos(1.0 * M_PI / 180)) << trial;
    EXPECT_LT(std::abs((t - fit.plane.origin).dot(fit.plane.normal)), 0.01) << trial;  // the plane passes through t
    // the ears are one another's mirror image
    EXPECT_LT((fit.plane.reflect(R * Vec3(0.5, 0, 1.1) + t) - (R * Vec3(-0.5, 0, 1.1) + t)).norm(), 0.02) << trial;
    EXPECT_TRUE(symmetry_plane(m).has_value());
  }
}

TEST(MirrorPlane, RejectsAShapeWhoseMirrorImageDiffers) {
  Mesh m = eared_ball(0.3);
  EXPECT_GT(fit_mirror_plane(m).outlier_share, 0.04);
  EXPECT_FALSE(symmetry_plane(m).has_value());
}

TEST(MirrorPlane, IsDeterministicAndProjectsOntoThePlane) {
  const Mesh m = eared_ball(0);
  const MirrorFit a = fit_mirror_plane(m), b = fit_mirror_plane(m);
  EXPECT_EQ(a.plane.normal, b.plane.normal);
  EXPECT_EQ(a.plane.origin, b.plane.origin);
  EXPECT_EQ(a.ratio, b.ratio);
  const Vec3 x(0.3, -0.7, 2.0);
  EXPECT_NEAR((a.plane.project(x) - a.plane.origin).dot(a.plane.normal), 0, 1e-12);
  EXPECT_NEAR((a.plane.reflect(a.plane.reflect(x)) - x).norm(), 0, 1e-12);
  EXPECT_NEAR((a.plane.reflect(x) + x - 2 * a.plane.project(x)).norm(), 0, 1e-12);
}

TEST(MirrorPlane, RejectsAMeshWithoutArea) {
  Mesh m;
  m.vertices = {Vec3::Zero(), Vec3::UnitX(), 2 * Vec3::UnitX()};
  m.faces = {{0, 1, 2}};
  EXPECT_THROW(fit_mirror_plane(m), InvalidArgument);
}

}  // namespace
}  // namespace supple
