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
