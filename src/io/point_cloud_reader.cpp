#include "io/point_cloud_reader.h"

#include <open3d/geometry/PointCloud.h>
#include <open3d/io/PointCloudIO.h>
#include <open3d/utility/Logging.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/errors.h"
#include "io/file_access.h"
#include "io/declared_counts.h"

namespace supple {

namespace {

/// Whether a PLY header declares a face element with a non-zero count (false when the header
/// is malformed: the mesh reader then reports it).
bool ply_has_faces(const std::filesystem::path& path) {
  try {
    return read_ply_header(path).count("face") > 0;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

bool is_point_cloud_file(const std::filesystem::path& path) {
  const std::string e = lower_extension(path);
  if (e == ".xyz" || e == ".xyzn" || e == ".pts" || e == ".pcd") return true;
  return e == ".ply" && std::filesystem::is_regular_file(path) && !ply_has_faces(path);
}

PointCloud read_point_cloud(const std::filesystem::path& path, const PointReadLimits& limits) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name, "file not found");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(name, "cannot read the file size");
  if (bytes == 0) throw InputError(name, "file is empty");
  if (bytes > limits.max_file_bytes) throw InputError(name, "file is larger than the limit of " + std::to_string(limits.max_file_bytes) + " bytes");
  check_declared_counts(path, {limits.max_points, ~std::uint64_t(0)});
  // Open3D reports parse problems on its own log; the reason reaches the user through the error below
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  open3d::geometry::PointCloud cloud;
  open3d::io::ReadPointCloudOption option;
  option.remove_nan_points = false;
  option.remove_infinite_points = false;
  std::string format = lower_extension(path).substr(1);
  if (!open3d::io::ReadPointCloud(name, cloud, option) ) throw InputError(name, "cannot parse the " + format + " point cloud");
  if (cloud.points_.empty()) throw InputError(name, "no points");
  if (cloud.points_.size() > limits.max_points)
    throw InputError(name, std::to_string(cloud.points_.size()) + " points, more than the limit of " + std::to_string(limits.max_points));
  PointCloud out;
  out.points.reserve(cloud.points_.size());
  for (std::size_t k = 0; k < cloud.points_.size(); ++k) {
    const Eigen::Vector3d& p = cloud.points_[k];
    if (!p.allFinite()) throw InputError(name, "point " + std::to_string(k) + " has a non-finite coordinate");
    out.points.push_back(p);
  }
  if (cloud.normals_.size() == cloud.points_.size()) {
    out.normals.reserve(cloud.normals_.size());
    for (const Eigen::Vector3d& n : cloud.normals_) {
      const double len = n.norm();
      out.normals.push_back(std::isfinite(len) && len > 0 ? Vec3(n / len) : Vec3::Zero());
    }
  }
  return out;
}

}  // namespace supple
