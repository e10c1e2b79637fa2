#include "geometry/winding_number.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/random.h"

namespace supple {

SurfaceWinding::SurfaceWinding(const Mesh& mesh, const WindingOptions& o) {
  SUPPLE_CHECK(o.samples > 0, "SurfaceWinding: need at least one sample");
  std::vector<double> cumulative(mesh.num_faces());
  double total = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto c = mesh.corners(f);
    cumulative[f] = (total += 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm());
  }
  if (!(total > 0) || !std::isfinite(total))
    throw InvalidArgument("cannot take the winding number of a mesh with zero or non-finite surface area");
  const double weight = total / double(o.samples) / (4 * M_PI);
  Random rng(o.seed);
  for (std::size_t i = 0; i < o.samples; ++i) {
    const double u = rng.uniform() * total;
    const std::size_t f =
        std::min(std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()), mesh.num_faces() - 1);
    const auto c = mesh.corners(f);
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    const Vec3 p = (1 - r1) * c[0] + r1 * (1 - r2) * c[1] + r1 * r2 * c[2];
    const Vec3 n = (c[1] - c[0]).cross(c[2] - c[0]).normalized() * weight;
    x_.push_back(float(p.x())), y_.push_back(float(p.y())), z_.push_back(float(p.z()));
    nx_.push_back(float(n.x())), ny_.push_back(float(n.y())), nz_.push_back(float(n.z()));
  }
  const double spacing = std::sqrt(total / double(o.samples));
  min_r2_ = float(0.25 * spacing * spacing);
}

SurfaceWinding::Query SurfaceWinding::query(const Vec3& p) const {
  const float px = float(p.x()), py = float(p.y()), pz = float(p.z());
  float w = 0, nearest2 = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const float dx = x_[i] - px, dy = y_[i] - py, dz = z_[i] - pz;
    const float d2 = dx * dx + dy * dy + dz * dz;
    nearest2 = std::min(nearest2, d2);
    const float r2 = std::max(d2, min_r2_);
    w += (dx * nx_[i] + dy * ny_[i] + dz * nz_[i]) / (r2 * std::sqrt(r2));
  }
  return {w, std::sqrt(double(nearest2))};
}

}  // namespace supple
