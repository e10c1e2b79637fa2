#include "geometry/mirror_plane.h"

#include <open3d/geometry/KDTreeFlann.h>
#include <open3d/geometry/PointCloud.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/surface_sampling.h"

namespace supple {

namespace {

class NearestSample {
 public:
  explicit NearestSample(const std::vector<Vec3>& points) : points_(points), cloud_(points), tree_(cloud_) {}
  /// Index of the sample nearest p.
  int operator()(const Vec3& p) const {
    tree_.SearchKNN(p, 1, idx_, d2_);
    return idx_.empty() ? 0 : idx_[0];
  }
  const Vec3& operator[](int i) const { return points_[std::size_t(i)]; }

 private:
  const std::vector<Vec3>& points_;
  open3d::geometry::PointCloud cloud_;
  open3d::geometry::KDTreeFlann tree_;
  mutable std::vector<int> idx_;
  mutable std::vector<double> d2_;
};

/// The q-quantile (0..1, nearest rank below) of v.
double quantile(std::vector<double> v, double q) {
  const auto k = v.begin() + std::ptrdiff_t(q * double(v.size() - 1));
  std::nth_element(v.begin(), k, v.end());
  return *k;
}

/// The probes' distances to their mirror images' nearest target samples.
std::vector<double> mirrored_distances(const std::vector<Vec3>& probes, const NearestSample& target,
                                       const MirrorPlane& plane) {
  std::vector<double> d;
  d.reserve(probes.size());
  for (const Vec3& p : probes) {
    const Vec3 m = plane.reflect(p);
    d.push_back((target[target(m)] - m).norm());
  }
  return d;
}

/// Refines `plane`: each probe p and the target sample q nearest its mirror image are taken as
/// mirror partners, and the plane becomes the one that bisects the partners best (normal along
/// the sum of their offsets, each signed to the current normal; origin at their midpoints' mean).
MirrorPlane refine(const std::vector<Vec3>& probes, const NearestSample& target, MirrorPlane plane, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    Vec3 normal = Vec3::Zero(), origin = Vec3::Zero();
    for (const Vec3& p : probes) {
      const Vec3 q = target[target(plane.reflect(p))];
      const Vec3 d = p - q;
      normal += d.dot(plane.normal) >= 0 ? d : Vec3(-d);
      origin += 0.5 * (p + q);
    }
    if (!(normal.norm() > 0)) break;
    const MirrorPlane next{origin / double(probes.size()), normal.normalized()};
    const bool settled = next.normal == plane.normal && next.origin == plane.origin;  // the matches stopped changing
    plane = next;
    if (settled) break;
  }
  return plane;
}

}  // namespace

MirrorFit fit_mirror_plane(const Mesh& mesh, const MirrorPlaneOptions& o) {
  const std::vector<Vec3> target_points = sample_uniform(mesh, std::max<std::size_t>(o.target_samples, 4), o.seed);
  const std::vector<Vec3> probes = sample_uniform(mesh, std::max<std::size_t>(o.probe_samples, 4), o.seed ^ 0x70726f6265ull);
  const NearestSample target(target_points);
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : target_points) centroid += p;
  centroid /= double(target_points.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& p : target_points) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);

  std::vector<double> own;
  own.reserve(probes.size());
  for (const Vec3& p : probes) own.push_back((target[target(p)] - p).norm());
  const double floor = quantile(own, 0.75), outlier = o.outlier_factor * quantile(own, 0.95);

  // a symmetric surface's mirror plane is normal to one of its principal axes: refine the
  // principal plane whose mirror image fits best on a few probes
  const std::vector<Vec3> scouts(probes.begin(), probes.begin() + std::ptrdiff_t(std::min<std::size_t>(probes.size(), 500)));
  MirrorPlane start;
  double start_spread = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const MirrorPlane plane{centroid, eig.eigenvectors().col(axis).normalized()};
    if (const double spread = quantile(mirrored_distances(scouts, target, plane), 0.75); spread < start_spread)
      start = plane, start_spread = spread;
  }
  MirrorFit fit;
  fit.plane = refine(probes, target, start, o.iterations);
  const std::vector<double> d = mirrored_distances(probes, target, fit.plane);
  const double spread = quantile(d, 0.75);
  fit.ratio = floor > 0 ? spread / floor : (spread > 0 ? std::numeric_limits<double>::infinity() : 1.0);
  fit.outlier_share = double(std::count_if(d.begin(), d.end(), [&](double x) { return x > outlier; })) / double(d.size());
  return fit;
}

std::optional<MirrorPlane> symmetry_plane(const Mesh& mesh, const MirrorPlaneOptions& options) {
  const MirrorFit fit = fit_mirror_plane(mesh, options);
  if (!(fit.outlier_share <= options.max_outlier_share)) return std::nullopt;
  return fit.plane;
}

}  // namespace supple
