#include "geometry/winding_number.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "geometry/surface_sampling.h"

namespace supple {

SurfaceWinding::SurfaceWinding(const Mesh& mesh, const WindingOptions& o) {
  SUPPLE_CHECK(o.samples > 0, "SurfaceWinding: need at least one sample");
  const std::vector<FaceSample> samples = sample_uniform_with_faces(mesh, o.samples, o.seed);  // throws without area
  const double area = surface_area(mesh);
  const double weight = area / double(o.samples) / (4 * M_PI);
  for (const FaceSample& s : samples) {
    const auto c = mesh.corners(s.face);
    const Vec3 n = (c[1] - c[0]).cross(c[2] - c[0]).normalized() * weight;
    x_.push_back(float(s.point.x())), y_.push_back(float(s.point.y())), z_.push_back(float(s.point.z()));
    nx_.push_back(float(n.x())), ny_.push_back(float(n.y())), nz_.push_back(float(n.z()));
  }
  const double spacing = std::sqrt(area / double(o.samples));
  min_r2_ = float(0.25 * spacing * spacing);
}

SurfaceWinding::Query SurfaceWinding::query(const Vec3& p) const {
  // kLanes independent partial sums and minima, combined in a fixed order at the end: they fit
  // vector registers (one sum would be a serial chain), and the result does not depend on the
  // machine or the thread count. The file builds with -fno-math-errno (CMakeLists.txt), so the
  // square roots vectorize too (r2 > 0 here).
  constexpr std::size_t kLanes = 16;
  const float px = float(p.x()), py = float(p.y()), pz = float(p.z());
  float w[kLanes] = {}, nearest2[kLanes];
  std::fill(nearest2, nearest2 + kLanes, std::numeric_limits<float>::max());
  const float *x = x_.data(), *y = y_.data(), *z = z_.data(), *nx = nx_.data(), *ny = ny_.data(), *nz = nz_.data();
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < n; i += kLanes) {
    const std::size_t m = std::min(kLanes, n - i);
    for (std::size_t l = 0; l < m; ++l) {
      const float dx = x[i + l] - px, dy = y[i + l] - py, dz = z[i + l] - pz;
      const float d2 = dx * dx + dy * dy + dz * dz;
      nearest2[l] = std::min(nearest2[l], d2);
      const float r2 = std::max(d2, min_r2_);
      w[l] += (dx * nx[i + l] + dy * ny[i + l] + dz * nz[i + l]) / (r2 * std::sqrt(r2));
    }
  }
  float sum = 0, least = std::numeric_limits<float>::max();
  for (std::size_t l = 0; l < kLanes; ++l) sum += w[l], least = std::min(least, nearest2[l]);
  return {sum, std::sqrt(double(least))};
}

}  // namespace supple
