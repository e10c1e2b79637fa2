#include "geometry/point_surface.h"

#include <open3d/geometry/KDTreeFlann.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

#include "core/errors.h"

namespace supple {

double mean_point_spacing(const std::vector<Vec3>& points) {
  SUPPLE_CHECK(points.size() >= 2, "mean_point_spacing: need at least 2 points");
  open3d::geometry::PointCloud cloud(points);
  open3d::geometry::KDTreeFlann tree(cloud);
  double sum = 0;
  std::vector<int> idx;
  std::vector<double> d2;
  for (const Vec3& p : points) {
    tree.SearchKNN(p, 2, idx, d2);
    sum += d2.size() > 1 ? std::sqrt(d2[1]) : 0;
  }
  return sum / double(points.size());
}

Mesh reconstruct_ball_pivoting(const PointCloud& in, const BallPivotOptions& o) {
  SUPPLE_CHECK(in.points.size() >= 4, "reconstruct_ball_pivoting: need at least 4 points");
  SUPPLE_CHECK(!o.radius_factors.empty(), "reconstruct_ball_pivoting: no radii");
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  auto cloud = std::make_shared<open3d::geometry::PointCloud>(in.points);
  if (in.normals.size() == in.points.size()) {
    cloud->normals_ = in.normals;
  } else {
    cloud->EstimateNormals(open3d::geometry::KDTreeSearchParamKNN(o.normal_neighbours));
    cloud->OrientNormalsConsistentTangentPlane(std::min<int>(o.normal_neighbours, int(in.points.size()) - 1));
  }
  const double spacing = mean_point_spacing(in.points);
  std::vector<double> radii;
  for (double f : o.radius_factors) radii.push_back(f * spacing);
  const auto tm = open3d::geometry::TriangleMesh::CreateFromPointCloudBallPivoting(*cloud, radii);
  Mesh m;
  m.vertices.assign(tm->vertices_.begin(), tm->vertices_.end());
  for (const Eigen::Vector3i& t : tm->triangles_) m.faces.push_back({t[0], t[1], t[2]});
  if (m.faces.empty()) throw InvalidArgument("reconstruct_ball_pivoting: no triangle could be formed");
  return m;
}

}  // namespace supple
