#include "geometry/point_surface.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "geometry/primitive_shapes.h"
#include "geometry/surface_sampling.h"

namespace supple {
namespace {

TEST(PointSurface, BallPivotingRebuildsASphereFromItsSamples) {
  const Mesh sphere = make_uv_sphere(32, 64, 1.0);
  PointCloud cloud;
  cloud.points = sample_uniform(sphere, 5000, 7);
  const Mesh m = reconstruct_ball_pivoting(cloud);
  EXPECT_GT(m.num_faces(), 5000u);  // about two triangles per point on a closed surface
  for (const Vec3& v : m.vertices) EXPECT_NEAR(v.norm(), 1.0, 0.01);
  double area = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto c = m.corners(f);
    area += 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
  }
  EXPECT_GT(area, 0.9 * 4 * M_PI);  // nearly all of the sphere is covered
  EXPECT_LT(area, 1.01 * 4 * M_PI);
}

TEST(PointSurface, SpacingOfAGridAndBadInput) {
  std::vector<Vec3> grid;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) grid.push_back(Vec3(0.1 * i, 0.1 * j, 0));
  EXPECT_NEAR(mean_point_spacing(grid), 0.1, 1e-9);
  EXPECT_THROW(reconstruct_ball_pivoting(PointCloud{{Vec3::Zero(), Vec3::UnitX()}, {}}), InvalidArgument);
}

}  // namespace
}  // namespace supple
