#include "geometry/surface_sampling.h"

#include <gtest/gtest.h>

#include "geometry/primitive_shapes.h"

namespace supple {
namespace {

TEST(SurfaceSampling, AreaOfUnitSquareAndSphere) {
  Mesh sq;
  sq.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  sq.faces = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_NEAR(surface_area(sq), 1.0, 1e-12);
  EXPECT_NEAR(surface_area(make_icosphere(5)), 4 * M_PI, 4 * M_PI * 2e-3);
}

TEST(SurfaceSampling, UniformIsAreaProportionalAndDeterministic) {
  // two triangles, areas 1 and 3
  Mesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(10, 0, 0), Vec3(13, 0, 0), Vec3(10, 2, 0)};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  const auto a = sample_uniform(m, 40000, 3), b = sample_uniform(m, 40000, 3);
  EXPECT_EQ(a, b);
  int right = 0;
  for (const Vec3& p : a) right += p.x() >= 10;
  EXPECT_NEAR(right / 40000.0, 0.75, 0.01);
  EXPECT_NE(a, sample_uniform(m, 40000, 4));
}

TEST(SurfaceSampling, PoissonDiskSpreadsPointsApart) {
  const Mesh m = make_icosphere(4);
  const std::size_t n = 2000;
  auto min_dist = [](const std::vector<Vec3>& p) {
    double d = 1e9;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) d = std::min(d, (p[i] - p[j]).norm());
    return d;
  };
  const auto pd = sample_poisson_disk(m, n, 1);
  ASSERT_EQ(pd.size(), n);
  EXPECT_GT(min_dist(pd), 5 * min_dist(sample_uniform(m, n, 1)));
  EXPECT_GT(min_dist(pd), 0.3 * std::sqrt(4 * M_PI / n));
}

}  // namespace
}  // namespace supple
