#pragma once
// Surface reconstruction from a point cloud by ball pivoting (Bernardini et al. 1999, as in
// paper 5.4), with Open3D: normals are estimated (and oriented consistently) when the cloud
// has none; the ball radii are multiples of the mean nearest-neighbour spacing. Partial clouds
// give open meshes, which the SUPPLE conversion accepts.
#include <vector>

#include "core/mesh.h"
#include "core/point_cloud.h"

namespace supple {

struct BallPivotOptions {
  std::vector<double> radius_factors = {1.5, 3.0, 6.0};  ///< radii = factor * mean spacing
  int normal_neighbours = 20;                            ///< k for normal estimation
};

/// Throws InvalidArgument for fewer than 4 points or when no triangle could be formed.
Mesh reconstruct_ball_pivoting(const PointCloud& cloud, const BallPivotOptions& options = {});

/// Mean distance from each point to its nearest other point (exact, k-d tree).
double mean_point_spacing(const std::vector<Vec3>& points);

}  // namespace supple
