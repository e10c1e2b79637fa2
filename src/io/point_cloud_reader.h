#pragma once
// Point-cloud input: PLY without faces (ASCII or binary), XYZ / XYZN / PTS text, PCD (read with
// Open3D). Normals are kept when the file has them. Coordinates are the file's own.
// Throws InputError naming the file and the reason for: a missing or unreadable file, a format
// Open3D cannot parse, no points, non-finite coordinates, a file or point count over the limits.
#include <cstdint>
#include <filesystem>

#include "core/point_cloud.h"

namespace supple {

struct PointReadLimits {
  std::uintmax_t max_file_bytes = std::uintmax_t(4) << 30;  ///< 4 GiB
  std::size_t max_points = 50'000'000;
};

/// Whether a path names a point-cloud file: .xyz, .xyzn, .pts, .pcd always; .ply when its
/// header declares no faces.
bool is_point_cloud_file(const std::filesystem::path& path);

PointCloud read_point_cloud(const std::filesystem::path& path, const PointReadLimits& limits = {});

}  // namespace supple
