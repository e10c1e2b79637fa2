#include "profile/coverage.h"

#include "geometry/point_grid.h"
#include "geometry/surface_sampling.h"

namespace supple {

double coverage_ratio(const Mesh& canonical, const std::vector<Vec3>& recovered, const CoverageOptions& o) {
  if (recovered.empty()) return 0;
  PointGrid grid(o.radius);
  for (const Vec3& p : recovered) grid.insert(p);
  const std::vector<Vec3> samples = sample_poisson_disk(canonical, recovered.size(), o.seed);
  std::size_t covered = 0;
  for (const Vec3& s : samples) covered += grid.any_within(s, o.radius);
  return double(covered) / double(samples.size());
}

}  // namespace supple
