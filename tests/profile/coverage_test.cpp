#include "profile/coverage.h"

#include <gtest/gtest.h>

#include "geometry/primitive_shapes.h"
#include "geometry/surface_sampling.h"

namespace supple {
namespace {

TEST(Coverage, DenseSurfacePointsCoverAndDistantPointsDoNot) {
  const Mesh m = make_icosphere(4, Vec3::Zero(), 0.5);
  CoverageOptions o;
  o.radius = 0.02;
  // 20k points spaced ~6e-3 apart: every sample has one within 0.02
  EXPECT_GT(coverage_ratio(m, sample_uniform(m, 20000, 9), o), 0.99);
  // the same number of points, all on one small cap: little is covered
  std::vector<Vec3> cap;
  for (const Vec3& p : sample_uniform(m, 20000, 9))
    if (p.z() > 0.45) cap.push_back(p);
  const double r = coverage_ratio(m, cap, o);
  EXPECT_LT(r, 0.15);
  // points pushed off the surface by 2 radii cover nothing
  std::vector<Vec3> off;
  for (const Vec3& p : sample_uniform(m, 5000, 9)) off.push_back(p * (1 + 2 * o.radius / 0.5));
  EXPECT_EQ(coverage_ratio(m, off, o), 0.0);
  EXPECT_EQ(coverage_ratio(m, {}, o), 0.0);
}

}  // namespace
}  // namespace supple
