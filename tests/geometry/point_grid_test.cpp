#include "geometry/point_grid.h"

#include <gtest/gtest.h>

#include "core/random.h"

namespace supple {
namespace {

// Against brute force: random points in clusters (many per cell, cells across the origin and
// negative coordinates), queries near them at radii up to the cell size; enough points that
// the table grows several times.
TEST(PointGrid, AnyWithinMatchesBruteForce) {
  Random rng(21);
  for (const double cell : {0.01, 0.1}) {
    PointGrid grid(cell);
    std::vector<Vec3> points;
    for (int k = 0; k < 6000; ++k) {
      const Vec3 p(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.05, 0.05));
      points.push_back(p);
      grid.insert(p);
    }
    int hits = 0;
    for (int q = 0; q < 3000; ++q) {
      const Vec3 p = points[rng.index(points.size())] + cell * Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
      const double r = rng.uniform(0.1, 1.0) * cell;
      bool brute = false;
      for (const Vec3& x : points) brute = brute || (x - p).squaredNorm() <= r * r;
      EXPECT_EQ(grid.any_within(p, r), brute) << cell << " " << q;
      hits += brute;
    }
    EXPECT_GT(hits, 150);  // both answers occur often
    EXPECT_LT(hits, 2850);
  }
  EXPECT_FALSE(PointGrid(0.1).any_within(Vec3::Zero(), 0.1));
}

}  // namespace
}  // namespace supple
