#include "geometry/surface_sampling.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/random.h"
#include "geometry/point_grid.h"

namespace supple {

namespace {

double face_area(const Mesh& mesh, std::size_t f) {
  const auto c = mesh.corners(f);
  return 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
}

}  // namespace

double surface_area(const Mesh& mesh) {
  double a = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) a += face_area(mesh, f);
  return a;
}

std::vector<FaceSample> sample_uniform_with_faces(const Mesh& mesh, std::size_t count, std::uint64_t seed) {
  std::vector<double> cumulative(mesh.num_faces());
  double total = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) cumulative[f] = (total += face_area(mesh, f));
  if (!(total > 0) || !std::isfinite(total))
    throw InvalidArgument("cannot sample a mesh with zero or non-finite surface area");
  Random rng(seed);
  std::vector<FaceSample> samples;
  samples.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double u = rng.uniform() * total;
    std::size_t f = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    f = std::min(f, mesh.num_faces() - 1);
    const auto c = mesh.corners(f);
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    samples.push_back({(1 - r1) * c[0] + r1 * (1 - r2) * c[1] + r1 * r2 * c[2], f});
  }
  return samples;
}

std::vector<Vec3> sample_uniform(const Mesh& mesh, std::size_t count, std::uint64_t seed) {
  std::vector<Vec3> points;
  points.reserve(count);
  for (const FaceSample& s : sample_uniform_with_faces(mesh, count, seed)) points.push_back(s.point);
  return points;
}

std::vector<Vec3> sample_poisson_disk(const Mesh& mesh, std::size_t count, std::uint64_t seed) {
  if (count == 0) return {};
  const std::vector<Vec3> candidates = sample_uniform(mesh, 6 * count, seed);
  const double area = surface_area(mesh);
  // Hexagonal packing of `count` disks of diameter r covers the area at r = sqrt(2A / (sqrt3 n));
  // random dart throwing jams at about 55% of that density, and 6 n candidates reach less: start
  // at 0.6 r (36 %); when the candidates run out first, shrink r by the shortfall (a disk count
  // grows as 1 / r^2), at least by 10 %.
  double r = 0.6 * std::sqrt(2.0 * area / (std::sqrt(3.0) * double(count)));
  for (int attempt = 0; attempt < 40; ++attempt) {
    PointGrid grid(r);
    std::vector<Vec3> accepted;
    accepted.reserve(count);
    for (const Vec3& p : candidates) {
      if (grid.any_within(p, r)) continue;
      grid.insert(p);
      accepted.push_back(p);
      if (accepted.size() == count) return accepted;
    }
    r *= std::min(0.9, 0.97 * std::sqrt(double(accepted.size()) / double(count)));
  }
  return std::vector<Vec3>(candidates.begin(), candidates.begin() + count);
}

}  // namespace supple
